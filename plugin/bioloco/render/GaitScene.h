#pragma once
/** @file
 * A VTK scene of walker poses (BodyPose, export/GaitPoser.h), rendered offscreen to images:
 *   every body as its own actor, its drawing volume (capsule, ellipsoid or box: export/SegmentShapes.h),
 *   translucent so that the MTUs inside show (colours: segmentColor), dark spheres at the joints, contact points
 *   as red spheres, MTUs as thin tubes colored by activation (blue-grey 0 → red 1) with a color bar, a ground grid
 *   (0.5 m cells), optional GRF arrows (green, 1 m per body weight, one per foot) and COM (yellow sphere) with its
 *   trail, and a time label. Several poses may be shown at once (filmstrips); one or two viewports side by side
 *   (e.g. side and front views of the same poses). Cameras: CameraPlacement.h.
 * Requires an X display (DisplayGuard.h): the constructor calls requireDisplay(). The header does not expose VTK.
 */
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/export/GaitPoser.h"
#include "bioloco/render/CameraPlacement.h"

class vtkImageData;

namespace bioloco {

/** Colour of a segment (RGB in [0, 1]): the root (pelvis, HAT) grey 0.55; other central bodies with children (the
 *  trunk) lighter grey; central bodies without (the head) skin; sided bodies (legs, arms) light tan on the first
 *  leg's side (right, `_r`) and dark tan on the second (left). */
SimTK::Vec3 segmentColor(const PoseSegment& segment);

/** What the scene draws for one body of one pose (tests, checks). */
struct SceneSegment {
  std::string body;
  SegmentShape::Kind kind = SegmentShape::Kind::Capsule;
  int side = -1;
  double bounds[6] = {0, 0, 0, 0, 0, 0};   ///< axis-aligned bounds in Ground (x0, x1, y0, y1, z0, z1; m)
  SimTK::Vec3 rgb{0};
  double opacity = 1;
};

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
  int viewports = 1;                 ///< 1, or 2 side by side (the same poses seen by two cameras)
  double segment_opacity = 0.55;     ///< of the segment volumes (MTUs, joints and contacts are opaque)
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
  /** Places viewport `viewport`'s camera (placeCamera): `focus` is the point followed (COM) for follow/front, and
   *  gives every camera its z; side frames [lo, hi] of x, a front filmstrip [lo, hi] of z; `parallel`: an
   *  orthographic projection (filmstrips). */
  void setCamera(CameraMode mode, const SimTK::Vec3& focus, double lo, double hi, int viewport = 0,
                 bool parallel = false);
  /** The camera of a viewport as VTK holds it. */
  CameraPlacement camera(int viewport = 0) const;
  /** A title in the top left corner of a viewport ("side", "front"); empty hides it. */
  void setViewTitle(int viewport, const std::string& text);
  /** The body actors shown now, one per body and pose, in the order added. */
  std::vector<SceneSegment> segments() const;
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
