#include "bioloco/control/JointPdServo.h"

#include <cmath>

#include "bioloco/io/NameList.h"
#include "bioloco/core/CustomForceHandle.h"
#include "bioloco/core/Units.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

namespace {
/** The joint servos' declared ranges (docs/reliability.md, "Declared ranges"). */
const Range kKp_Nm_per_rad = Range::closed(0, 1e5);
const Range kKd_Nms_per_rad = Range::closed(0, 1e4);
const Range kMaxTorque_Nm = {0, 1e4, true};
const Range kKp_N_per_m = Range::closed(0, 1e7);
const Range kKd_Ns_per_m = Range::closed(0, 1e5);
const Range kMaxForce_N = {0, 1e6, true};

PdServoMeasure parseMeasure(const YamlNode& g) {
  g.expectKeys({"body", "axis"}, {"sign", "frame"});
  PdServoMeasure m;
  m.body = g.getString("body");
  const std::string axis = g.getChoice("axis", {"x", "y", "z"});
  m.axis = axis[0] - 'x';
  m.sign = g.getDouble("sign", 1.0, Range::closed(-1, 1));
  if (m.sign != 1 && m.sign != -1) throw g["sign"].error("expected 1 or -1");
  if (g.has("frame")) m.heading = g.getChoice("frame", {"ground", "heading"}) == "heading";
  return m;
}

}  // namespace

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
                   {"max_torque_Nm", "global", "leg", "stance", "swing_balance"});
      sp.kp = s.getDouble("kp_Nm_per_rad", kKp_Nm_per_rad);
      sp.kd = s.getDouble("kd_Nms_per_rad", kKd_Nms_per_rad);
      sp.target = s.getDouble("target_deg", Range::closed(-360, 360)) * kRadPerDeg;
      sp.target_is_angle = true;
      if (s.has("max_torque_Nm")) sp.max_torque = s.getDouble("max_torque_Nm", kMaxTorque_Nm);
      if (s.has("global")) sp.global = parseMeasure(s["global"]);
      if (s.has("stance") != s.has("leg"))
        throw s.error(s.has("leg") ? "a servo with 'leg:' needs its 'stance:' gains" : "'stance:' gains need a 'leg:'");
      if (s.has("leg")) {
        sp.leg = s.getString("leg");
        const YamlNode st = s["stance"];
        st.expectKeys({"kp_Nm_per_rad", "kd_Nms_per_rad", "target_deg"}, {"global", "local"});
        sp.stance_kp = st.getDouble("kp_Nm_per_rad", kKp_Nm_per_rad);
        sp.stance_kd = st.getDouble("kd_Nms_per_rad", kKd_Nms_per_rad);
        sp.stance_target = st.getDouble("target_deg", Range::closed(-360, 360)) * kRadPerDeg;
        if (st.has("global") && st.has("local"))
          throw st["local"].error("give either 'global:' or 'local: true' for the stance measure, not both");
        if (st.has("global")) {
          sp.has_stance_global = true;
          sp.stance_global = parseMeasure(st["global"]);
        }
        if (st.has("local") && st.getBool("local")) sp.has_stance_global = true;  // the coordinate itself
      }
      if (s.has("swing_balance")) {
        const YamlNode b = s["swing_balance"];
        b.expectKeys({"c_d_rad_per_m", "c_v_rad_s_per_m"});
        if (!s.has("leg")) throw b.error("swing balance needs a 'leg:' (the swing leg) and its 'stance:' gains");
        if (sp.global.body.empty() || sp.global.axis == 1)
          throw b.error("swing balance needs a 'global:' roll (axis x) or pitch (axis z) measure");
        sp.has_swing_balance = true;
        sp.c_d_rad_per_m = b.getDouble("c_d_rad_per_m", Range::closed(-100, 100));
        sp.c_v_rad_s_per_m = b.getDouble("c_v_rad_s_per_m", Range::closed(-100, 100));
      }
    } else {  // translational
      s.expectKeys({"coordinate", "kp_N_per_m", "kd_Ns_per_m", "target_m"}, {"max_force_N"});
      sp.kp = s.getDouble("kp_N_per_m", kKp_N_per_m);
      sp.kd = s.getDouble("kd_Ns_per_m", kKd_Ns_per_m);
      sp.target = s.getDouble("target_m", Range::closed(-1e3, 1e3));
      sp.target_is_angle = false;
      if (s.has("max_force_N")) sp.max_torque = s.getDouble("max_force_N", kMaxForce_N);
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
    const JointPdServo::Context c = owner_.context(s);
    for (std::size_t i = 0; i < owner_.coordinates_.size(); ++i)
      owner_.coordinates_[i].applyTorque(matter_, s, owner_.torque(s, c, static_cast<int>(i)), mobilityForces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  const JointPdServo& owner_;
};

JointPdServo::Measure JointPdServo::resolve(MusculoskeletalModel& model, const PdServoMeasure& m,
                                            const std::string& where) const {
  Measure r;
  if (m.body.empty()) return r;
  if (!model.getDescription().findBody(m.body))
    throw InputError(where + "component '" + parameters_.name + "': global body '" + m.body + "' is not in model " +
                     model.getDescription().file);
  r.body = model.getBody(m.body).getMobilizedBodyIndex();
  r.axis = m.axis;
  r.sign = m.sign;
  r.heading = m.heading;
  return r;
}

JointPdServo::JointPdServo(MusculoskeletalModel& model, const JointPdServoParameters& parameters,
                           const std::string& source)
    : parameters_(parameters), matter_(&model.getMatter()) {
  const ModelDescription& desc = model.getDescription();
  if (desc.gait && !desc.gait->heading_body.empty())
    heading_ = HeadingFrame(model.getBody(desc.gait->heading_body).getMobilizedBodyIndex());
  for (const PdServoParameters& s : parameters_.servos) {
    const std::string where = !s.where.empty() ? s.where + ": " : (source.empty() ? std::string() : source + ": ");
    if (!desc.findCoordinate(s.coordinate))
      throw InputError(where + "component '" + parameters_.name + "': coordinate '" + s.coordinate +
                       "' is not in model " + desc.file + "; known: " + joinNames(model.getCoordinateNames()));
    coordinates_.push_back(model.getCoordinate(s.coordinate));
    swingMeasures_.push_back(resolve(model, s.global, where));
    stanceMeasures_.push_back(s.has_stance_global ? resolve(model, s.stance_global, where) : swingMeasures_.back());
    int leg = -1;
    const auto& legs = desc.legs;
    for (std::size_t k = 0; k < legs.size(); ++k)
      if (!s.leg.empty() && legs[k].suffix == s.leg) leg = static_cast<int>(k);
    if (!s.leg.empty() && leg < 0)
      throw InputError(where + "component '" + parameters_.name + "': leg '" + s.leg + "' is not a leg suffix of model " +
                       desc.file);
    legs_.push_back(leg);
    SimTK::MobilizedBodyIndex ankleBody;
    SimTK::Vec3 ankleStation(0);
    if (s.has_swing_balance) {
      if (legs.size() != 2)
        throw InputError(where + "component '" + parameters_.name + "': swing balance needs a model with two legs; " +
                         desc.file + " has " + std::to_string(legs.size()));
      const LegDescription& other = legs[1 - leg];
      const auto a = other.joints.find("ankle");
      if (a == other.joints.end())
        throw InputError(where + "component '" + parameters_.name + "': swing balance needs leg '" + other.suffix +
                         "' of " + desc.file + " to name its 'ankle' joint");
      const JointCoordinate& ankle = model.getCoordinate(a->second);
      ankleBody = ankle.mobilizedBodyIndex();
      ankleStation = model.getMatter().getMobilizedBody(ankleBody).getDefaultOutboardFrame().p();  // joint centre
      needsCom_ = true;
    }
    stanceAnkleBodies_.push_back(ankleBody);
    stanceAnkleStations_.push_back(ankleStation);
  }
  if (needsCom_) com_ = MassCenter(model.getMatter());
  for (std::size_t i = 0; i < swingMeasures_.size(); ++i)
    needsHeading_ = needsHeading_ || swingMeasures_[i].heading || stanceMeasures_[i].heading;
  needsHeading_ = (needsHeading_ || needsCom_) && heading_.turnsWithBody();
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
    if (s.has_swing_balance) {
      out.push_back({k + "swing_balance.c_d_rad_per_m", s.c_d_rad_per_m, "rad/m", -100.0, 100.0});
      out.push_back({k + "swing_balance.c_v_rad_s_per_m", s.c_v_rad_s_per_m, "rad·s/m", -100.0, 100.0});
    }
  }
  return out;
}

JointPdServo::Context JointPdServo::context(const SimTK::State& s) const {
  Context c;  // ground axes unless a servo measures in the heading frame or balances
  if (needsHeading_) {
    c.forward = heading_.forward(*matter_, s);
    c.R_GH = heading_.rotation(*matter_, s);
  }
  if (needsCom_) {
    c.com = com_.location(s);
    c.com_velocity = com_.velocity(s);
  }
  return c;
}

bool JointPdServo::inStance(const SimTK::State& s, int i) const {
  return legs_[i] >= 0 && phases_ && legs_[i] < phases_->numLegs() && isStance(phases_->phase(s, legs_[i]));
}

double JointPdServo::measured(const SimTK::State& s, const Context& c, int i, bool stance, double* rate) const {
  const Measure& m = stance ? stanceMeasures_[i] : swingMeasures_[i];
  if (!m.body.isValid()) {
    const JointCoordinate& q = coordinates_[i];
    if (rate) *rate = q.angularVelocity(*matter_, s);
    return q.angle(*matter_, s);
  }
  const SimTK::MobilizedBody& b = matter_->getMobilizedBody(m.body);
  const bool inHeading = m.heading && m.axis != 1;  // heading itself is measured in ground
  const SimTK::Rotation R = inHeading ? SimTK::Rotation(~c.R_GH * b.getBodyRotation(s)) : b.getBodyRotation(s);
  const SimTK::Vec3 x = R.x(), y = R.y();
  if (rate) {
    const SimTK::Vec3 w = inHeading ? SimTK::Vec3(~c.R_GH * b.getBodyAngularVelocity(s)) : b.getBodyAngularVelocity(s);
    *rate = w[m.axis];
  }
  return m.axis == 0 ? std::atan2(y[2], y[1])     // roll: y about +x
         : m.axis == 2 ? std::atan2(-y[0], y[1])  // pitch: y about +z
                       : std::atan2(-x[2], x[0]); // heading: x about +y
}

double JointPdServo::target(const SimTK::State& s, const Context& c, int i, bool stance) const {
  const PdServoParameters& p = parameters_.servos[i];
  if (stance) return p.stance_target;
  if (!p.has_swing_balance) return p.target;
  // SIMBICON (Yin et al. 2007): d and v of the COM from the stance ankle, along the heading frame's forward axis
  // (pitch servos) or lateral axis (roll servos); the roll sign makes positive gains place the foot outward.
  const SimTK::Vec3 ankle =
      matter_->getMobilizedBody(stanceAnkleBodies_[i]).findStationLocationInGround(s, stanceAnkleStations_[i]);
  const SimTK::Vec3 d = HeadingFrame::express(c.forward, c.com - ankle);
  const SimTK::Vec3 v = HeadingFrame::express(c.forward, c.com_velocity);
  const int axis = swingMeasures_[i].axis;
  const double feedback = axis == 2 ? p.c_d_rad_per_m * d[0] + p.c_v_rad_s_per_m * v[0]
                                    : -(p.c_d_rad_per_m * d[2] + p.c_v_rad_s_per_m * v[2]);
  return p.target + feedback;
}

double JointPdServo::torque(const SimTK::State& s, const Context& c, int i) const {
  const PdServoParameters& p = parameters_.servos[i];
  const bool stance = inStance(s, i);
  const double kp = stance ? p.stance_kp : p.kp, kd = stance ? p.stance_kd : p.kd;
  double rate = 0;
  const double angle = measured(s, c, i, stance, &rate);
  const double sign = (stance ? stanceMeasures_[i] : swingMeasures_[i]).sign;
  const double tau = sign * (kp * (target(s, c, i, stance) - angle) - kd * rate);
  return std::max(-p.max_torque, std::min(p.max_torque, tau));
}

double JointPdServo::torque(const SimTK::State& s, int i) const { return torque(s, context(s), i); }
double JointPdServo::target(const SimTK::State& s, int i) const { return target(s, context(s), i, inStance(s, i)); }
double JointPdServo::measured(const SimTK::State& s, int i, double* rate) const {
  return measured(s, context(s), i, inStance(s, i), rate);
}

double JointPdServo::jointTorqueSquared(const SimTK::State& s) const {
  double sum = 0;
  const Context c = context(s);
  for (std::size_t i = 0; i < coordinates_.size(); ++i) {
    const double tau = torque(s, c, static_cast<int>(i));
    sum += tau * tau;
  }
  return sum;
}

}  // namespace bioloco
