#include "bioloco/muscle/ExcitationSource.h"

namespace bioloco {

void TimeFunctionExcitation::setFunction(int channel, SimTK::Function* f) {
  if (channel < 0) throw std::invalid_argument("TimeFunctionExcitation: negative channel");
  if (static_cast<int>(owned_.size()) <= channel) owned_.resize(channel + 1);
  owned_[channel].reset(f);
}

double TimeFunctionExcitation::getExcitation(const SimTK::State& s, int channel) const {
  if (channel < 0 || channel >= static_cast<int>(owned_.size()) || !owned_[channel]) return 0.0;
  return owned_[channel]->calcValue(SimTK::Vector(1, s.getTime()));
}

}  // namespace bioloco
