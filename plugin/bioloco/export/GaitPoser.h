#pragma once
/** @file
 * Poses of a recorded gait: the model of a GaitResult is rebuilt, each coordinate is set from the time series
 * (NAME_deg as a GH2010 inner angle, NAME_m as a position; ResultColumns.h), the state is realized to Position
 * and Simbody's body transforms give the 3-D points (Ground, m) of segments, joints, contact points and MTU
 * lines (MuscleAnchors.h), with the MTU activation, force and fiber length and the per-leg ground reaction force
 * of that time (grf_r_x_N, grf_r_y_N and, when recorded, grf_r_z_N). Nothing is flattened: a model whose legs
 * are apart in z is posed where Simbody puts it; a planar model (every point at z = 0) stays at z = 0.
 *
 * Segments: a polyline per body in Ground: its proximal joint (the mobilizer frame on the body; the body origin
 * in every model but the 3D humanoid's trunk) to the farthest of its children's joints; a body without a distal
 * joint (the HAT) ends at twice its COM offset (0.70 m for GH2010); a body with contact points (a foot) runs
 * through them and its origin, ordered along the body x axis. Each segment also carries its drawing volume
 * (SegmentShape, export/SegmentShapes.h) posed in Ground, and its side (right/left) for colours.
 */
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/simulation/GaitResult.h"
#include "bioloco/export/MuscleAnchors.h"
#include "bioloco/export/SegmentShapes.h"
#include "bioloco/model/MusculoskeletalModel.h"

namespace bioloco {

struct PoseSegment {
  std::string body;
  int leg = -1;                        ///< index into ModelDescription::legs, −1 for the trunk
  /** Body side for drawing: the index of the leg whose suffix ends the body's name (upper_arm_r → the `_r`
   *  leg, 0) or of the leg it belongs to; −1 for a central body (pelvis, trunk, head, HAT). */
  int side = -1;
  bool root = false;                   ///< the body joined to ground (pelvis, HAT)
  bool has_children = false;           ///< another body is joined to it
  std::vector<SimTK::Vec3> points;     ///< polyline in Ground (m)
  SegmentShape shape;                  ///< drawing volume, its frame in Ground (m)
};
struct PoseMtu {
  std::string name;                    ///< e.g. "SOL_r"
  int leg = -1;
  SimTK::Vec3 origin, insertion;       ///< Ground (m)
  double activation = 0, force_N = 0, fiber_length_norm = 0;
};
struct PosePoint {
  std::string name;
  int leg = -1;
  SimTK::Vec3 position;
};
struct PoseGrf {
  int leg = -1;
  SimTK::Vec3 point;                   ///< mean of the foot's contact points on the ground (or of all of them)
  SimTK::Vec3 force_N;
};
struct BodyPose {
  double time_s = 0;
  std::vector<PoseSegment> segments;
  std::vector<PosePoint> joints;       ///< proximal joint of every non-root body (hip, knee, ankle, back, ...)
  std::vector<PosePoint> contacts;
  std::vector<PoseMtu> mtus;           ///< only MTU types with anchors
  std::vector<PoseGrf> grfs;           ///< one per leg (zero force when the columns are absent)
  SimTK::Vec3 com;                     ///< whole-body COM (from com_x_m/com_y_m/com_z_m, else computed)
  SimTK::Vec3 pelvis;                  ///< origin of the root body (the hip point)
};

struct PoserOptions {
  /** Rendering aid for a model whose legs share one plane (a planar model: both hips at the same z): leg k is
   *  drawn at z = +s/2 (first leg) or −s/2 (second) from the model's z. 0, or a model whose hips are apart in z
   *  (a 3-D model), keeps the model's z. */
  double leg_separation_m = 0.0;
  /** Rendering aid for the same planar models: MTU lines are moved this far towards +z beyond their leg (so they
   *  are seen over bones). A model whose hips are apart in z keeps its MTU lines at its own z. */
  double mtu_z_offset_m = 0.0;
};

class GaitPoser {
 public:
  /** Throws InputError when a model coordinate has no NAME_deg / NAME_m column. */
  explicit GaitPoser(const GaitResult& result, PoserOptions options = {});
  ~GaitPoser();
  /** The pose at time t (time series linearly interpolated; clamped to its range). */
  BodyPose poseAt(double t);
  /** The pose of recorded row `row` (no interpolation). */
  BodyPose poseOfRow(std::size_t row);
  const MusculoskeletalModel& model() const { return *model_; }
  /** True when the legs share one plane in z and PoserOptions::leg_separation_m moves them apart. */
  bool separatesLegs() const { return separate_legs_; }

 private:
  BodyPose pose(const std::vector<double>& row, double t);
  double legZ(int leg) const;
  /** An MTU anchor (x, y) of MuscleAnchors.h in its segment's body frame: on the pelvis from the leg's hip joint;
   *  on the thigh and shank y scaled by the segment's length over GH2010's 0.5 m; on the foot as given. */
  SimTK::Vec3 anchorPoint(LegSegment segment, int leg, const double xy[2]) const;

  const GaitResult& result_;
  PoserOptions options_;
  std::unique_ptr<MusculoskeletalModel> model_;
  SimTK::State state_;
  struct Coord { std::string name; std::size_t column; double scale; };
  std::vector<Coord> coords_;
  bool quaternion_root_ = false;
  long root_q_[4] = {-1, -1, -1, -1}, root_p_[3] = {-1, -1, -1};   // columns of a free/ball root's pose
  struct Mtu { std::string name; int leg; const MuscleAnchor* anchor; long a, f, l; };
  std::vector<Mtu> mtus_;
  std::vector<std::array<long, 3>> grf_columns_;   // per leg (x, y, z), −1 when absent
  std::array<long, 3> com_columns_ = {-1, -1, -1};
  std::vector<SimTK::Vec3> hip_;                   // per leg: the hip joint in the pelvis frame (m)
  std::vector<std::array<double, 4>> segment_length_;   // per leg, per LegSegment: proximal-distal joint (m)
  std::vector<SegmentShape> shapes_;               // per body (model order), in the body frame
  std::vector<int> body_side_;                     // per body: PoseSegment::side
  bool separate_legs_ = false;
  std::map<std::string, int> body_leg_;
  std::vector<std::map<int, std::string>> leg_bodies_;   // per leg: LegSegment → body name
};

}  // namespace bioloco
