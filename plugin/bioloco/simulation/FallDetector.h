#pragma once
/** @file
 * When a gait simulation has fallen (SimulationOptions): the whole-body COM height along the up axis below a
 * fraction of its initial value, or a knee — the origin of each leg's knee body — lower than a height above
 * the ground plane's origin. Heights are measured along MusculoskeletalModel::getUpAxis().
 */
#include <vector>

#include <Simbody.h>

#include "bioloco/model/MusculoskeletalModel.h"
#include "bioloco/simulation/SimulationOptions.h"

namespace bioloco {

class FallDetector {
 public:
  /** `initial` gives the reference COM height; Stage::Position. */
  FallDetector(const MusculoskeletalModel& model, const SimulationOptions& options, const SimTK::State& initial);
  /** True when `state` (Stage::Position) is fallen. */
  bool hasFallen(const SimTK::State& state) const;

 private:
  const MusculoskeletalModel& model_;
  SimTK::Vec3 up_;
  double minComHeight_m_ = 0, minKneeHeight_m_ = 0;
  std::vector<SimTK::MobilizedBodyIndex> knees_;
};

}  // namespace bioloco
