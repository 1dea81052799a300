#include "bioloco/simulation/GaitStatistics.h"

namespace bioloco {

namespace {
const char* const kJoints[3] = {"hip", "knee", "ankle"};
}

GaitStatistics::GaitStatistics(const MusculoskeletalModel& model, const ControllerComposition& controllers,
                               const SimTK::State& s0)
    : model_(model), controllers_(controllers) {
  const ModelDescription& desc = model.getDescription();
  if (!desc.legs.empty() && desc.legs[0].joints.count("hip")) {
    trunk_ = &model.getMatter()
                  .getMobilizedBody(model.getCoordinate(desc.legs[0].joints.at("hip")).mobilizedBodyIndex())
                  .getParentMobilizedBody();
    headStation_ = 2.0 * trunk_->getBodyMassCenterStation(s0);
  }
  const auto& muscles = model.getMuscles();
  for (const LegDescription& L : desc.legs) {
    std::array<std::vector<std::pair<int, int>>, 3> legTerms;
    for (std::size_t m = 0; m < muscles.size(); ++m) {
      const auto& p = muscles[m].getParameters();
      const bool onLeg = p.name.size() >= L.suffix.size() &&
                         p.name.compare(p.name.size() - L.suffix.size(), L.suffix.size(), L.suffix) == 0;
      if (!onLeg) continue;
      for (int j = 0; j < 3; ++j)
        for (std::size_t k = 0; k < p.joints.size(); ++k)
          if (p.joints[k].joint == kJoints[j]) legTerms[j].emplace_back(static_cast<int>(m), static_cast<int>(k));
    }
    torqueTerms_.push_back(legTerms);
  }
}

double GaitStatistics::muscleTorque(const SimTK::State& s, int leg, int joint) const {
  double tau = 0;
  for (const auto& [m, k] : torqueTerms_[leg][joint]) tau += model_.getMuscles()[m].getOutputs(s).joint_torques_Nm[k];
  return tau;
}

void GaitStatistics::sample(const SimTK::State& s) {
  model_.getSystem().realize(s, SimTK::Stage::Acceleration);
  const GaitPhaseSource* phases = controllers_.gaitPhases();
  const double lean = phases ? phases->trunkLean(s) : 0.0;
  sumLean_ += lean;
  sumLean2_ += lean * lean;
  if (trunk_) sumHead2_ += trunk_->findStationAccelerationInGround(s, headStation_).normSqr();
  for (std::size_t leg = 0; leg < torqueTerms_.size(); ++leg)
    for (int j = 0; j < 3; ++j) {
      const double tau = muscleTorque(s, static_cast<int>(leg), j);
      sumTau2_ += tau * tau;
    }
  for (const auto& m : model_.getMuscles()) sumA2_ += m.getActivation(s) * m.getActivation(s);
  sumServo2_ += controllers_.jointTorqueSquared(s);
  ++samples_;
}

void GaitStatistics::writeTo(SimulationSummary* sum) const {
  if (samples_ == 0) return;
  sum->trunk_lean_mean_rad = sumLean_ / samples_;
  sum->trunk_lean_squared_mean_rad2 = sumLean2_ / samples_;
  sum->head_acceleration_squared_mean = sumHead2_ / samples_;
  sum->muscle_torque_squared_mean = sumTau2_ / samples_;
  sum->activation_squared_mean = sumA2_ / samples_;
  sum->servo_torque_squared_mean = sumServo2_ / samples_;
}

}  // namespace bioloco
