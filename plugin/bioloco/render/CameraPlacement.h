#pragma once
/** @file
 * Where the cameras of a gait picture stand (no VTK: plain geometry, testable without a display). The walking
 * direction is Ground +x, up is +y and the walker's right is +z (every bioloco model's convention).
 *
 *  - `side` and `follow` look at the walker's right side along −z (the sagittal view: the view direction is the
 *    normal of the walking direction, in the horizontal plane);
 *  - `front` stands ahead of the walker (+x) and looks back along −x, the walking direction reversed (the frontal
 *    view: the walker's right appears on the image's left, as a clinician facing the subject sees it).
 *
 * Vertical framing: the focal point is 0.8–0.85 m above the ground, the camera 0.2–0.4 m above that.
 */
#include <string>

#include <Simbody.h>

namespace bioloco {

/** side: fixed camera on the walker's right (+z), framing [range_min, range_max] of x; follow: the same side view
 *  moving with the focus point (about 3.5 m of ground wide); front: ahead of the walker looking back at it along
 *  −x, moving with the focus point's x and framing [range_min, range_max] of z when that range is wider than
 *  1.6 m (filmstrips), else 2.1 m of height. Every camera looks at the z of its focus point. */
enum class CameraMode { Side, Follow, Front };
bool parseCameraMode(const std::string& text, CameraMode* out);
const char* cameraModeName(CameraMode m);

struct CameraPlacement {
  SimTK::Vec3 position{0}, focal_point{0};   ///< Ground (m)
  SimTK::Vec3 view_up{0, 1, 0};
  double view_angle_deg = 30;                ///< vertical field of view (perspective)
  /** > 0: a parallel (orthographic) projection showing this half-height (m) — filmstrips, so that poses side
   *  by side are seen from the same direction; 0: perspective. */
  double parallel_half_height_m = 0;
  /** Unit vector from the camera towards the focal point. */
  SimTK::Vec3 direction() const { return (focal_point - position).normalize(); }
};

/** The camera of `mode` for `focus` (Ground, m), a framed range (m; see CameraMode) and the image's width/height.
 *  `parallel`: an orthographic projection framing the same range (filmstrips). */
CameraPlacement placeCamera(CameraMode mode, const SimTK::Vec3& focus, double range_min, double range_max,
                            double aspect, bool parallel = false);

}  // namespace bioloco
