#include "bioloco/simulation/LegMuscleTorques.h"

namespace bioloco {

LegMuscleTorques::LegMuscleTorques(const MusculoskeletalModel& model) : model_(model) {
  static const char* const kJoints[3] = {"hip", "knee", "ankle"};
  const auto& muscles = model.getMuscles();
  for (const LegDescription& L : model.getDescription().legs) {
    std::array<std::vector<std::pair<int, int>>, 3> legTerms;
    for (std::size_t m = 0; m < muscles.size(); ++m) {
      const auto& p = muscles[m].getParameters();
      const bool onLeg = p.name.size() >= L.suffix.size() &&
                         p.name.compare(p.name.size() - L.suffix.size(), L.suffix.size(), L.suffix) == 0;
      if (!onLeg) continue;
      for (std::size_t k = 0; k < p.joints.size(); ++k)
        for (int j = 0; j < 3; ++j)
          if (p.joints[k].joint == kJoints[j]) legTerms[j].emplace_back(static_cast<int>(m), static_cast<int>(k));
    }
    terms_.push_back(legTerms);
  }
}

double LegMuscleTorques::torque(const SimTK::State& s, int leg, int joint) const {
  double tau = 0;
  for (const auto& [m, k] : terms_[leg][joint]) tau += model_.getMuscles()[m].getOutputs(s).joint_torques_Nm[k];
  return tau;
}

}  // namespace bioloco
