#include "bioloco/control/ArmSwing.h"

#include "bioloco/core/CustomForceHandle.h"
#include "bioloco/core/Units.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

ArmSwingParameters parseArmSwingParameters(const YamlNode& entry) {
  entry.expectKeys({"type", "alpha_arm", "theta_de_deg", "beta", "gamma", "arms"},
                   {"name", "kp_Nm_per_rad", "kd_Nms_per_rad"});
  ArmSwingParameters p;
  p.name = entry.getString("name", "arm_swing");
  p.alpha_arm = entry.getDouble("alpha_arm", Range::closed(-5, 5));
  p.theta_de_rad = entry.getDouble("theta_de_deg", Range::closed(-180, 180)) * kRadPerDeg;
  p.beta = entry.getDouble("beta", Range::closed(-5, 5));
  p.gamma = entry.getDouble("gamma", Range::closed(-5, 5));
  p.kp_Nm_per_rad = entry.getDouble("kp_Nm_per_rad", 30.0, Range::closed(0, 1e5));
  p.kd_Nms_per_rad = entry.getDouble("kd_Nms_per_rad", 3.0, Range::closed(0, 1e4));
  const YamlNode arms = entry["arms"];
  if (!arms.isSequence() || arms.size() == 0) throw arms.error("expected a list of arms");
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const YamlNode a = arms[i];
    a.expectKeys({"shoulder_flexion", "shoulder_rotation", "elbow", "hip", "other_hip"});
    p.arms.push_back({a.getString("shoulder_flexion"), a.getString("shoulder_rotation"), a.getString("elbow"),
                      a.getString("hip"), a.getString("other_hip"), a.location() + ": key '" + a.path() + "'"});
  }
  return p;
}

ArmSwingTargets armSwingTargets(const ArmSwingParameters& p, double same, double other) {
  ArmSwingTargets t;
  t.shoulder_flexion_rad = p.alpha_arm * (same - other) + p.beta * p.theta_de_rad;
  t.shoulder_rotation_rad = p.gamma * p.theta_de_rad;
  t.elbow_rad = p.theta_de_rad;
  return t;
}

class ArmSwing::Impl : public SimTK::Force::Custom::Implementation {
 public:
  Impl(const SimTK::SimbodyMatterSubsystem& matter, const ArmSwing& owner) : matter_(matter), owner_(owner) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobilityForces) const override {
    for (std::size_t a = 0; a < owner_.arms_.size(); ++a) {
      const std::array<double, 3> tau = owner_.torques(s, static_cast<int>(a));
      for (int k = 0; k < 3; ++k) owner_.arms_[a].driven[k].applyTorque(matter_, s, tau[k], mobilityForces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  const ArmSwing& owner_;
};

ArmSwing::ArmSwing(MusculoskeletalModel& model, const ArmSwingParameters& parameters)
    : parameters_(parameters), matter_(&model.getMatter()) {
  const ModelDescription& desc = model.getDescription();
  for (const ArmSwingArm& a : parameters_.arms) {
    for (const std::string* c : {&a.shoulder_flexion, &a.shoulder_rotation, &a.elbow, &a.hip, &a.other_hip})
      if (!desc.findCoordinate(*c))
        throw InputError(a.where + ": component '" + parameters_.name + "': coordinate '" + *c + "' is not in model " +
                         desc.file);
    arms_.push_back({{model.getCoordinate(a.shoulder_flexion), model.getCoordinate(a.shoulder_rotation),
                      model.getCoordinate(a.elbow)},
                     model.getCoordinate(a.hip),
                     model.getCoordinate(a.other_hip)});
  }
  AnonymousForceHandle(model.updForces(), new Impl(model.getMatter(), *this));
}

ArmSwing::~ArmSwing() = default;

std::vector<std::string> ArmSwing::drivenCoordinates() const {
  std::vector<std::string> out;
  for (const ArmSwingArm& a : parameters_.arms) {
    out.push_back(a.shoulder_flexion);
    out.push_back(a.shoulder_rotation);
    out.push_back(a.elbow);
  }
  return out;
}

std::vector<std::string> ArmSwing::sensedSignals() const {
  std::vector<std::string> out;
  for (const ArmSwingArm& a : parameters_.arms)
    out.push_back(a.hip + ", " + a.other_hip + " (hip flexion = 180 deg - inner angle) and the arm's own angles, "
                  "undelayed");
  return out;
}

std::vector<ComponentParameter> ArmSwing::parameterTable() const {
  const ArmSwingParameters& p = parameters_;
  return {{"alpha_arm", p.alpha_arm, "rad/rad", -5, 5},
          {"theta_de_deg", p.theta_de_rad / kRadPerDeg, "deg", -180, 180},
          {"beta", p.beta, "rad/rad", -5, 5},
          {"gamma", p.gamma, "rad/rad", -5, 5},
          {"kp_Nm_per_rad", p.kp_Nm_per_rad, "N·m/rad", 0, 1e5},
          {"kd_Nms_per_rad", p.kd_Nms_per_rad, "N·m·s/rad", 0, 1e4}};
}

std::array<double, 3> ArmSwing::torques(const SimTK::State& s, int arm) const {
  const Wired& w = arms_[arm];
  const ArmSwingTargets t = armSwingTargets(parameters_, SimTK::Pi - w.hip.angle(*matter_, s),
                                            SimTK::Pi - w.other_hip.angle(*matter_, s));
  const double targets[3] = {t.shoulder_flexion_rad, t.shoulder_rotation_rad, t.elbow_rad};
  std::array<double, 3> tau{};
  for (int k = 0; k < 3; ++k)
    tau[k] = parameters_.kp_Nm_per_rad * (targets[k] - w.driven[k].angle(*matter_, s)) -
             parameters_.kd_Nms_per_rad * w.driven[k].angularVelocity(*matter_, s);
  return tau;
}

double ArmSwing::jointTorqueSquared(const SimTK::State& s) const {
  double sum = 0;
  for (std::size_t a = 0; a < arms_.size(); ++a)
    for (double t : torques(s, static_cast<int>(a))) sum += t * t;
  return sum;
}

}  // namespace bioloco
