#include "bioloco/simulation/FallDetector.h"

namespace bioloco {

FallDetector::FallDetector(const MusculoskeletalModel& model, const SimulationOptions& o, const SimTK::State& s0)
    : model_(model), up_(model.getUpAxis()) {
  minComHeight_m_ = o.fall_com_height_fraction * (~model.getCenterOfMass(s0) * up_);
  minKneeHeight_m_ = o.fall_knee_height_m;
  for (const LegDescription& L : model.getDescription().legs) {
    const auto it = L.joints.find("knee");
    if (it != L.joints.end()) knees_.push_back(model.getCoordinate(it->second).mobilizedBodyIndex());
  }
}

bool FallDetector::hasFallen(const SimTK::State& s) const {
  bool fell = ~model_.getCenterOfMass(s) * up_ < minComHeight_m_;
  for (const auto knee : knees_)
    if (~model_.getMatter().getMobilizedBody(knee).getBodyOriginLocation(s) * up_ < minKneeHeight_m_) fell = true;
  return fell;
}

}  // namespace bioloco
