#include "bioloco/simulation/GaitStatistics.h"

#include <algorithm>
#include <cmath>

namespace bioloco {

GaitStatistics::GaitStatistics(const MusculoskeletalModel& model, const ControllerComposition& controllers,
                               const SimTK::State& s0)
    : model_(model), controllers_(controllers), muscleTorques_(model) {
  const ModelDescription& desc = model.getDescription();
  if (desc.gait) {  // the model's gait: block names the trunk and the head point on it
    trunk_ = &model.getBody(desc.gait->trunk_body);
    headStation_ = SimTK::Vec3(desc.gait->head_station_m[0], desc.gait->head_station_m[1], desc.gait->head_station_m[2]);
    if (!desc.gait->heading_body.empty()) {
      headingBody_ = &model.getBody(desc.gait->heading_body);
      model.getSystem().realize(s0, SimTK::Stage::Position);
      lateral0_ = model.getCenterOfMass(s0)[2];
    }
  }
}

void GaitStatistics::sample(const SimTK::State& s) {
  model_.getSystem().realize(s, SimTK::Stage::Acceleration);
  const GaitPhaseSource* phases = controllers_.gaitPhases();
  const double lean = phases ? phases->trunkLean(s) : 0.0;
  sumLean_ += lean;
  sumLean2_ += lean * lean;
  if (trunk_) sumHead2_ += trunk_->findStationAccelerationInGround(s, headStation_).normSqr();
  for (int leg = 0; leg < muscleTorques_.numLegs(); ++leg)
    for (int j = 0; j < 3; ++j) {
      const double tau = muscleTorques_.torque(s, leg, j);
      sumTau2_ += tau * tau;
    }
  for (const auto& m : model_.getMuscles()) sumA2_ += m.getActivation(s) * m.getActivation(s);
  sumServo2_ += controllers_.jointTorqueSquared(s);
  if (headingBody_) {
    const SimTK::Vec3 x = headingBody_->getBodyRotation(s).x();
    const double psi = std::atan2(-x[2], x[0]);  // about +y, from +x
    sumHeading2_ += psi * psi;
    maxLateral_ = std::max(maxLateral_, std::abs(model_.getCenterOfMass(s)[2] - lateral0_));
  }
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
  sum->heading_squared_mean_rad2 = sumHeading2_ / samples_;
  sum->lateral_drift_max_m = maxLateral_;
}

}  // namespace bioloco
