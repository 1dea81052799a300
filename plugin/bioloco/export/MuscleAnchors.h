#pragma once
/** @file
 * Where to draw each GH2010 MTU type. The GH2010 MTUs have no anatomical path (their length is a function of
 * joint angles, Geyer & Herr 2010), so for pictures and exports each MTU is a straight line between an
 * origin on its proximal segment and an insertion on its distal segment. The points are body-frame coordinates
 * (x forward, y up in the segment frame, origin at the segment's proximal joint; on the pelvis/HAT from the hip) chosen by
 * eye for the GH2010 segment geometry (thigh and shank 0.5 m, foot heel −0.04 m and ball +0.16 m from the ankle):
 * they are drawing aids with no mechanical meaning. Table: docs/rendering.md "MTU anchors".
 */
#include <string>

namespace bioloco {

/** A segment of one leg, found through the leg's joint map (hip → thigh, knee → shank, ankle → foot; pelvis is
 *  the thigh's parent). */
enum class LegSegment { Pelvis, Thigh, Shank, Foot };

/** GH2010's thigh and shank length (m), for which the thigh and shank anchors were chosen: a model with other
 *  lengths gets their y scaled by its segment length over this one (GaitPoser); pelvis anchors are taken from the
 *  leg's hip joint, foot anchors from the ankle, unscaled. */
constexpr double kAnchorSegmentLength_m = 0.5;

struct MuscleAnchor {
  const char* type;          ///< MTU type of the muscle set ("SOL"); MTU names are type + leg suffix
  LegSegment origin_segment;
  double origin_m[2];        ///< (x, y) in the origin segment's frame
  LegSegment insertion_segment;
  double insertion_m[2];     ///< (x, y) in the insertion segment's frame
};

/** Anchors of an MTU type; null when the type has none (it is then not drawn). */
const MuscleAnchor* findMuscleAnchor(const std::string& type);

}  // namespace bioloco
