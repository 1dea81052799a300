#pragma once
/** @file
 * What each entry of a MusculoskeletalModel's State belongs to, by name: q and u entries by the model's
 * coordinates (`coordinate knee_r`; a mobilizer q or u that no coordinate names, e.g. the quaternion of a free
 * root, by its body: `body pelvis, mobilizer q 0`), Z entries by MTU (name and channel: activation a, normalized
 * fiber length l̃ = l_CE/l_opt, metabolic energy E) and by soft joint limit (∫τ² dt).
 * For messages after a failure (e.g. which state went non-finite first): building the names allocates strings,
 * so nothing on the per-step simulation path uses this.
 */
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/model/MusculoskeletalModel.h"

namespace bioloco {

class StateEntryNames {
 public:
  /** Names the entries of `state`, a State of `model` realized to Stage::Model or later. */
  StateEntryNames(const MusculoskeletalModel& model, const SimTK::State& state);

  int numQ() const { return static_cast<int>(q_.size()); }
  int numU() const { return static_cast<int>(u_.size()); }
  int numZ() const { return static_cast<int>(z_.size()); }
  /** Name of entry i of State::getQ() (0 ≤ i < numQ()), e.g. "coordinate hip_r". */
  const std::string& q(int i) const { return q_.at(i); }
  /** Name of entry i of State::getU(), e.g. "speed of coordinate hip_r". */
  const std::string& u(int i) const { return u_.at(i); }
  /** Name of entry i of State::getZ(), e.g. "MTU SOL_r (channel 3): normalized fiber length". */
  const std::string& z(int i) const { return z_.at(i); }

 private:
  std::vector<std::string> q_, u_, z_;
};

}  // namespace bioloco
