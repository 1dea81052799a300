#pragma once
/** @file
 * Drawing volumes of a model's bodies (pictures only: no mechanical meaning, no effect on any simulation or
 * export). Each body gets one shape in its own frame, sized from the model description: its proximal joint (the
 * mobilizer frame M on the body), its children's joints (their mobilizer frames F on it), its contact spheres,
 * its COM and its mass at a drawing density of 1 000 kg/m³. The rules, in the body frame (docs/rendering.md,
 * "Segment volumes"):
 *
 *  - a body with contact points (a foot, the toes): a **box**, the axis-aligned bounding box of its proximal
 *    joint, its children's joints and its contact spheres; a half-size below a quarter of the largest one is
 *    raised to it (the box grows upwards, +y, so that its sole stays on the contact points);
 *  - a body with two or more children's joints at least 1 cm from its proximal joint (a branching body: the
 *    pelvis of a 3D model, the trunk): an **ellipsoid** along the body axes around the bounding box of these
 *    joints (semi-axes: half the box, plus 3 cm along its longest axis); its smallest semi-axis is then set from the mass
 *    (V = 4/3·π·a·b·c = m/ρ), at least the box's value and at most the next larger semi-axis;
 *  - a body with one child joint at least 1 cm away (thigh, shank, upper arm, forearm): a **capsule** from the
 *    proximal joint to that joint, radius from the mass (π·r²·L + 4/3·π·r³ = m/ρ), between 1 cm and L/4;
 *  - the root of a planar model without one (the HAT, whose hips are at its origin): the same capsule from the
 *    hip to twice its COM offset (the segment polyline's end);
 *  - any other body without one (head, hand): an **ellipsoid**
 *    of revolution centred at the COM with its axis towards the proximal joint (semi-axis a = the distance, so
 *    that it reaches the joint), equatorial semi-axis b from the mass (V = 4/3·π·a·b²), at most a; a COM within
 *    1 cm of the joint gives a sphere of the mass's volume.
 */
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/model/ModelDescription.h"

namespace bioloco {

/** Density (kg/m³) that turns a body's mass into its drawing volume (water; body segments are 1.0–1.2 g/cm³). */
constexpr double kDrawingDensity_kg_per_m3 = 1000.0;

struct SegmentShape {
  enum class Kind { Capsule, Ellipsoid, Box };
  Kind kind = Kind::Capsule;
  /** The shape's own frame S: its centre and axes. A capsule's axis is S's y axis. Expressed in the body frame
   *  (segmentShapes) or in Ground (a pose, GaitPoser). */
  SimTK::Transform frame;
  /** Half-sizes along S's x, y, z (m): capsule (radius, half the cylinder length between the cap centres,
   *  radius); ellipsoid: semi-axes; box: half edges. */
  SimTK::Vec3 half_size_m{0};
  /** Enclosed volume (m³). */
  double volume_m3() const;
  /** Length along S's y axis including caps (m). */
  double length_m() const;
};

/** Kind name ("capsule", "ellipsoid", "box"). */
const char* segmentShapeKindName(SegmentShape::Kind k);

/** One shape per body of `model` (model body order), in that body's frame, by the rules above. */
std::vector<SegmentShape> segmentShapes(const ModelDescription& model);

}  // namespace bioloco
