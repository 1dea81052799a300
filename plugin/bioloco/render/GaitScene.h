#pragma once
/** @file
 * A VTK scene of walker poses (BodyPose, export/GaitPoser.h), rendered offscreen to images:
 *   segments as tubes with rounded joints (trunk grey, first leg light, second leg dark), contact points as red
 *   spheres, MTUs as thin tubes colored by activation (blue-grey 0 → red 1) with a color bar, a ground grid
 *   (0.5 m cells), optional GRF arrows (green, 1 m per body weight) and COM (yellow sphere) with its trail, and a
 *   time label. Several poses may be shown at once (filmstrips). Cameras: CameraMode.
 * Requires an X display (DisplayGuard.h): the constructor calls requireDisplay(). The header does not expose VTK.
 */
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/export/GaitPoser.h"

class vtkImageData;

namespace bioloco {

/** side: fixed camera on the walker's right (+z), framing [x_min, x_max] of the run; follow: the same side view
 *  moving with the COM (about 3.5 m wide); front: in front of the walker looking back at it, moving with it.
 *  Every camera looks at the z of its focus point (the COM: 0 for a planar model). */
enum class CameraMode { Side, Follow, Front };
bool parseCameraMode(const std::string& text, CameraMode* out);
const char* cameraModeName(CameraMode m);

struct SceneOptions {
  int width = 1280, height = 720;
  bool grf_arrows = true;
  bool com_trail = true;
  bool color_bar = true;
  bool time_label = true;
  double body_weight_N = 784.8;      ///< GRF arrow scale: one body weight = 1 m
  double grid_x_min_m = -2, grid_x_max_m = 12;   ///< ground grid extent along x
  double grid_z_min_m = -1.5, grid_z_max_m = 1.5; ///< ground grid extent along z
  double ground_height_m = 0;
};

class GaitScene {
 public:
  explicit GaitScene(const SceneOptions& options);
  ~GaitScene();
  GaitScene(const GaitScene&) = delete;
  GaitScene& operator=(const GaitScene&) = delete;

  /** Removes all poses (the trail stays until setComTrail). */
  void clearPoses();
  /** Adds a pose drawn shifted by `offset` (m). */
  void addPose(const BodyPose& pose, const SimTK::Vec3& offset = SimTK::Vec3(0));
  /** COM trail polyline (Ground, m); empty hides it. */
  void setComTrail(const std::vector<SimTK::Vec3>& points);
  void setLabel(const std::string& text);
  /** Places the camera: `focus` is the point followed (COM) for follow/front, and gives every camera its z;
   *  side frames [x_min, x_max]. */
  void setCamera(CameraMode mode, const SimTK::Vec3& focus, double x_min, double x_max);
  /** Renders and returns the image (RGB, owned by the scene, valid until the next call). */
  vtkImageData* capture();
  /** Renders and returns the pixels: RGB bytes, rows bottom to top (width()·height()·3). */
  std::vector<unsigned char> captureRgb();
  /** Renders and writes a PNG atomically. */
  void writePng(const std::string& path);
  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bioloco
