#pragma once
/** @file
 * The net MTU torque on each leg's sagittal hip, knee and ankle (N·m on the GH2010 inner angle, paper §3's torque
 * sums r·F), from a table of (MTU, attachment) pairs built once from the model, so that the records and statistics
 * sampled during a run do no string matching.
 */
#include <array>
#include <utility>
#include <vector>

#include <Simbody.h>

#include "bioloco/model/MusculoskeletalModel.h"

namespace bioloco {

class LegMuscleTorques {
 public:
  /** The MTUs of leg k are those whose name ends in the leg's suffix; their attachments to the muscle-set joints
   *  "hip", "knee", "ankle" sum into joint 0, 1, 2. */
  explicit LegMuscleTorques(const MusculoskeletalModel& model);
  int numLegs() const { return static_cast<int>(terms_.size()); }
  /** Σ over the leg's MTUs (in model order) of their torque on `joint` (0 hip, 1 knee, 2 ankle); Stage::Dynamics. */
  double torque(const SimTK::State& state, int leg, int joint) const;

 private:
  const MusculoskeletalModel& model_;
  std::vector<std::array<std::vector<std::pair<int, int>>, 3>> terms_;
};

}  // namespace bioloco
