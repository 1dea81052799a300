#include "bioloco/export/MuscleAnchors.h"

namespace bioloco {

namespace {
using S = LegSegment;
// Body-frame (x, y) in metres; see the header and docs/rendering.md.
const MuscleAnchor kAnchors[] = {
    {"HFL", S::Pelvis, {0.05, 0.10}, S::Thigh, {0.03, -0.08}},     // iliopsoas: pelvis front -> lesser trochanter
    {"GLU", S::Pelvis, {-0.07, 0.08}, S::Thigh, {-0.04, -0.10}},   // gluteus: pelvis back -> gluteal tuberosity
    {"HAM", S::Pelvis, {-0.06, -0.02}, S::Shank, {-0.03, -0.06}},  // hamstrings: ischium -> back of tibia head
    {"RF", S::Pelvis, {0.06, 0.02}, S::Shank, {0.045, -0.05}},     // rectus femoris: AIIS -> tibial tuberosity
    {"VAS", S::Thigh, {0.04, -0.18}, S::Shank, {0.04, -0.05}},     // vasti: front of femur -> tibial tuberosity
    {"GAS", S::Thigh, {-0.03, -0.44}, S::Foot, {-0.055, 0.035}},   // gastrocnemius: femoral condyles -> calcaneus
    {"SOL", S::Shank, {-0.03, -0.12}, S::Foot, {-0.045, 0.02}},    // soleus: back of tibia -> calcaneus
    {"TA", S::Shank, {0.03, -0.10}, S::Foot, {0.10, 0.03}},        // tibialis anterior: front of tibia -> midfoot
};
}  // namespace

const MuscleAnchor* findMuscleAnchor(const std::string& type) {
  for (const auto& a : kAnchors)
    if (type == a.type) return &a;
  return nullptr;
}

}  // namespace bioloco
