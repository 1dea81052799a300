#include "bioloco/control/JointPdServo.h"

#include <cmath>

#include "bioloco/core/CustomForceHandle.h"
#include "bioloco/core/Units.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

JointPdServoParameters parseJointPdServoParameters(const YamlNode& entry) {
  entry.expectKeys({"type", "servos"}, {"name"});
  JointPdServoParameters p;
  p.name = entry.getString("name", "joint_pd");
  const YamlNode servos = entry["servos"];
  if (!servos.isSequence()) throw servos.error("expected a list of servos");
  for (std::size_t i = 0; i < servos.size(); ++i) {
    const YamlNode s = servos[i];
    PdServoParameters sp;
    if (s.has("target_deg")) {  // rotational
      s.expectKeys({"coordinate", "kp_Nm_per_rad", "kd_Nms_per_rad", "target_deg"},
                   {"max_torque_Nm", "global", "leg", "stance"});
      sp.kp = s.getDouble("kp_Nm_per_rad", Range::nonNegative());
      sp.kd = s.getDouble("kd_Nms_per_rad", Range::nonNegative());
      sp.target = s.getDouble("target_deg", Range::closed(-360, 360)) * kRadPerDeg;
      sp.target_is_angle = true;
      if (s.has("max_torque_Nm")) sp.max_torque = s.getDouble("max_torque_Nm", Range::positive());
      if (s.has("global")) {
        const YamlNode g = s["global"];
        g.expectKeys({"body", "axis"}, {"sign"});
        sp.global_body = g.getString("body");
        const std::string axis = g.getChoice("axis", {"x", "y", "z"});
        sp.global_axis = axis[0] - 'x';
        sp.global_sign = g.getDouble("sign", 1.0, Range::closed(-1, 1));
        if (sp.global_sign != 1 && sp.global_sign != -1) throw g["sign"].error("expected 1 or -1");
      }
      if (s.has("stance") != s.has("leg"))
        throw s.error(s.has("leg") ? "a servo with 'leg:' needs its 'stance:' gains" : "'stance:' gains need a 'leg:'");
      if (s.has("leg")) {
        sp.leg = s.getString("leg");
        const YamlNode st = s["stance"];
        st.expectKeys({"kp_Nm_per_rad", "kd_Nms_per_rad", "target_deg"});
        sp.stance_kp = st.getDouble("kp_Nm_per_rad", Range::nonNegative());
        sp.stance_kd = st.getDouble("kd_Nms_per_rad", Range::nonNegative());
        sp.stance_target = st.getDouble("target_deg", Range::closed(-360, 360)) * kRadPerDeg;
      }
    } else {  // translational
      s.expectKeys({"coordinate", "kp_N_per_m", "kd_Ns_per_m", "target_m"}, {"max_force_N"});
      sp.kp = s.getDouble("kp_N_per_m", Range::nonNegative());
      sp.kd = s.getDouble("kd_Ns_per_m", Range::nonNegative());
      sp.target = s.getDouble("target_m", Range::closed(-1e3, 1e3));
      sp.target_is_angle = false;
      if (s.has("max_force_N")) sp.max_torque = s.getDouble("max_force_N", Range::positive());
    }
    sp.coordinate = s.getString("coordinate");
    sp.where = s["coordinate"].location() + ": key '" + s["coordinate"].path() + "'";
    p.servos.push_back(sp);
  }
  return p;
}

/** The force element: mobility forces only, evaluated from (q, u) at every realization. */
class JointPdServo::Impl : public SimTK::Force::Custom::Implementation {
 public:
  Impl(const SimTK::SimbodyMatterSubsystem& matter, const JointPdServo& owner) : matter_(matter), owner_(owner) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobilityForces) const override {
    for (std::size_t i = 0; i < owner_.coordinates_.size(); ++i)
      owner_.coordinates_[i].applyTorque(matter_, s, owner_.torque(s, static_cast<int>(i)), mobilityForces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  const JointPdServo& owner_;
};

JointPdServo::JointPdServo(MusculoskeletalModel& model, const JointPdServoParameters& parameters,
                           const std::string& source)
    : parameters_(parameters), matter_(&model.getMatter()) {
  for (const PdServoParameters& s : parameters_.servos) {
    if (!model.getDescription().findCoordinate(s.coordinate)) {
      std::string known;
      for (const auto& c : model.getCoordinateNames()) known += (known.empty() ? "" : ", ") + c;
      const std::string where = !s.where.empty() ? s.where : source;
      throw InputError((where.empty() ? std::string() : where + ": ") + "component '" + parameters_.name +
                       "': coordinate '" + s.coordinate + "' is not in model " + model.getDescription().file +
                       "; known: " + known);
    }
    coordinates_.push_back(model.getCoordinate(s.coordinate));
    const std::string where = !s.where.empty() ? s.where + ": " : (source.empty() ? std::string() : source + ": ");
    if (s.global_body.empty()) {
      globalBodies_.emplace_back();
    } else if (!model.getDescription().findBody(s.global_body)) {
      throw InputError(where + "component '" + parameters_.name + "': global body '" + s.global_body +
                       "' is not in model " + model.getDescription().file);
    } else {
      globalBodies_.push_back(model.getBody(s.global_body).getMobilizedBodyIndex());
    }
    int leg = -1;
    const auto& legs = model.getDescription().legs;
    for (std::size_t k = 0; k < legs.size(); ++k)
      if (!s.leg.empty() && legs[k].suffix == s.leg) leg = static_cast<int>(k);
    if (!s.leg.empty() && leg < 0)
      throw InputError(where + "component '" + parameters_.name + "': leg '" + s.leg + "' is not a leg suffix of model " +
                       model.getDescription().file);
    legs_.push_back(leg);
  }
  AnonymousForceHandle(model.updForces(), new Impl(model.getMatter(), *this));
}

JointPdServo::~JointPdServo() = default;

std::vector<std::string> JointPdServo::drivenCoordinates() const {
  std::vector<std::string> out;
  for (const auto& s : parameters_.servos) out.push_back(s.coordinate);
  return out;
}

std::vector<std::string> JointPdServo::sensedSignals() const {
  std::vector<std::string> out;
  for (const auto& s : parameters_.servos) out.push_back(s.coordinate + " and its rate, undelayed");
  return out;
}

std::vector<ComponentParameter> JointPdServo::parameterTable() const {
  std::vector<ComponentParameter> out;
  for (std::size_t i = 0; i < parameters_.servos.size(); ++i) {
    const PdServoParameters& s = parameters_.servos[i];
    const std::string k = "servos." + s.coordinate + ".";
    const bool rotational = s.target_is_angle;
    out.push_back({k + (rotational ? "kp_Nm_per_rad" : "kp_N_per_m"), s.kp, rotational ? "N·m/rad" : "N/m", 0});
    out.push_back({k + (rotational ? "kd_Nms_per_rad" : "kd_Ns_per_m"), s.kd, rotational ? "N·m·s/rad" : "N·s/m", 0});
    out.push_back({k + (rotational ? "target_deg" : "target_m"), rotational ? s.target / kRadPerDeg : s.target,
                   rotational ? "deg" : "m", rotational ? -360.0 : -1e3, rotational ? 360.0 : 1e3});
    if (!s.leg.empty()) {
      out.push_back({k + "stance.kp_Nm_per_rad", s.stance_kp, "N·m/rad", 0});
      out.push_back({k + "stance.kd_Nms_per_rad", s.stance_kd, "N·m·s/rad", 0});
      out.push_back({k + "stance.target_deg", s.stance_target / kRadPerDeg, "deg", -360.0, 360.0});
    }
  }
  return out;
}

double JointPdServo::torque(const SimTK::State& s, int i) const {
  const PdServoParameters& p = parameters_.servos[i];
  const bool stance = legs_[i] >= 0 && phases_ && legs_[i] < phases_->numLegs() && isStance(phases_->phase(s, legs_[i]));
  const double kp = stance ? p.stance_kp : p.kp, kd = stance ? p.stance_kd : p.kd;
  const double target = stance ? p.stance_target : p.target;
  double tau;
  if (globalBodies_[i].isValid()) {
    const SimTK::MobilizedBody& b = matter_->getMobilizedBody(globalBodies_[i]);
    const SimTK::Rotation& R = b.getBodyRotation(s);
    const SimTK::Vec3 x = R.x(), y = R.y();
    const double angle = p.global_axis == 0 ? std::atan2(y[2], y[1])     // roll: y about +x
                         : p.global_axis == 2 ? std::atan2(-y[0], y[1])  // pitch: y about +z
                                              : std::atan2(-x[2], x[0]); // heading: x about +y
    const double rate = b.getBodyAngularVelocity(s)[p.global_axis];
    tau = p.global_sign * (kp * (target - angle) - kd * rate);
  } else {
    const JointCoordinate& c = coordinates_[i];
    tau = kp * (target - c.angle(*matter_, s)) - kd * c.angularVelocity(*matter_, s);
  }
  return std::max(-p.max_torque, std::min(p.max_torque, tau));
}

double JointPdServo::jointTorqueSquared(const SimTK::State& s) const {
  double sum = 0;
  for (std::size_t i = 0; i < coordinates_.size(); ++i) {
    const double tau = torque(s, static_cast<int>(i));
    sum += tau * tau;
  }
  return sum;
}

}  // namespace bioloco
