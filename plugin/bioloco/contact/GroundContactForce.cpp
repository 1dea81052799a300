#include "bioloco/contact/GroundContactForce.h"
#include "bioloco/io/NameList.h"
#include "bioloco/core/StateValue.h"

#include <stdexcept>

namespace bioloco {

using SimTK::State;
using SimTK::Value;
using SimTK::Vec2;
using SimTK::Vec3;

class GroundContactForce::Impl : public SimTK::Force::Custom::Implementation {
 public:
  Impl(const SimTK::GeneralForceSubsystem& f, const SimTK::SimbodyMatterSubsystem& m,
       const std::vector<GroundContactPoint>& points, const GroundContactParameters& p)
      : forces_(f), matter_(m), points_(points), p_(p) {
    if (!(p_.vertical_max_velocity_mps > 0 && p_.horizontal_max_velocity_mps > 0))
      throw std::invalid_argument("GroundContactForce: the max velocities must be > 0");
  }

  void realizeTopology(State& s) const override {
    GroundContactState init;
    init.mode.assign(points_.size(), ContactMode::Airborne);
    init.anchor_m.assign(points_.size(), Vec2(0));
    dv_ = forces_.allocateAutoUpdateDiscreteVariable(s, SimTK::Stage::Velocity, new Value<GroundContactState>(init),
                                                     SimTK::Stage::Velocity);
    cache_ = forces_.allocateLazyCacheEntry(s, SimTK::Stage::Velocity,
                                            new Value<std::vector<GroundContactPointOutputs>>());
  }

  /** Lowest point of sphere i, in its body frame. */
  Vec3 lowestStation(const State& s, std::size_t i) const {
    const GroundContactPoint& pt = points_[i];
    if (pt.radius_m == 0) return pt.station_m;
    const SimTK::Rotation& R_GB = matter_.getMobilizedBody(pt.body).getBodyRotation(s);
    return pt.station_m + ~R_GB * Vec3(0, -pt.radius_m, 0);
  }

  const GroundContactState& contactState(const State& s) const {
    return stateValue<GroundContactState>(forces_.getDiscreteVariable(s, dv_));
  }

  /** The law at this state, starting from the stored modes; also fills the update value. */
  const std::vector<GroundContactPointOutputs>& outputs(const State& s) const {
    if (forces_.isCacheValueRealized(s, cache_)) {
      writeUpdate(s);
      return stateValue<std::vector<GroundContactPointOutputs>>(forces_.getCacheEntry(s, cache_));
    }
    auto& out = updStateValue<std::vector<GroundContactPointOutputs>>(forces_.updCacheEntry(s, cache_));
    const GroundContactState& m0 = contactState(s);
    out.resize(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const SimTK::MobilizedBody& body = matter_.getMobilizedBody(points_[i].body);
      const Vec3 station = lowestStation(s, i);
      const Vec3 pos = body.findStationLocationInGround(s, station);
      const Vec3 vel = body.findStationVelocityInGround(s, station);
      GroundContactPointOutputs& o = out[i];
      o = GroundContactPointOutputs();
      o.location_m = pos;
      o.anchor_m = m0.anchor_m[i];
      const double d = p_.ground_height_m - pos[1];
      if (!(d > 0)) continue;  // airborne: no force, anchor forgotten at the next touchdown
      o.in_contact = true;
      o.penetration_m = d;
      const double ydot = vel[1];
      o.normal_force_N =
          ydot < p_.vertical_max_velocity_mps ? p_.vertical_stiffness_N_per_m * d * (1 - ydot / p_.vertical_max_velocity_mps) : 0.0;
      const Vec2 pt(pos[0], pos[2]), vt(vel[0], vel[2]);
      const double speed = vt.norm();
      ContactMode mode = m0.mode[i];
      if (mode == ContactMode::Airborne || (mode == ContactMode::Slide && speed < p_.stick_velocity_mps)) {
        mode = ContactMode::Stick;  // touchdown or stop: new anchor here
        o.anchor_m = pt;
      }
      if (mode == ContactMode::Stick) {
        const Vec2 delta = pt - o.anchor_m;
        const double stretch = delta.norm();
        if (o.normal_force_N > 0 && stretch > 0)
          o.tangential_force_N = -p_.horizontal_stiffness_N_per_m * delta *
                                 (1 + SimTK::dot(delta / stretch, vt) / p_.horizontal_max_velocity_mps);
        if (o.tangential_force_N.norm() > p_.stick_friction_coefficient * o.normal_force_N) mode = ContactMode::Slide;
      }
      if (mode == ContactMode::Slide)
        o.tangential_force_N = speed > 0 ? Vec2(-vt / speed * (p_.slide_friction_coefficient * o.normal_force_N)) : Vec2(0);
      o.mode = mode;
    }
    forces_.markCacheValueRealized(s, cache_);
    writeUpdate(s);
    return out;
  }

  /** Update value = the modes after this state's transitions (swapped in at the next step's start). */
  void writeUpdate(const State& s) const {
    if (forces_.isDiscreteVarUpdateValueRealized(s, dv_)) return;
    const auto& out = stateValue<std::vector<GroundContactPointOutputs>>(forces_.getCacheEntry(s, cache_));
    GroundContactState& u = updStateValue<GroundContactState>(forces_.updDiscreteVarUpdateValue(s, dv_));
    u.mode.resize(out.size());
    u.anchor_m.resize(out.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      u.mode[i] = out[i].mode;
      u.anchor_m[i] = out[i].anchor_m;
    }
    forces_.markDiscreteVarUpdateValueRealized(s, dv_);
  }

  void calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<Vec3>&,
                 SimTK::Vector&) const override {
    const auto& out = outputs(s);
    for (std::size_t i = 0; i < points_.size(); ++i) {
      if (!out[i].in_contact) continue;
      matter_.getMobilizedBody(points_[i].body).applyForceToBodyPoint(s, lowestStation(s, i), out[i].force(), bodyForces);
    }
  }
  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

  const SimTK::GeneralForceSubsystem& forces_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<GroundContactPoint> points_;
  GroundContactParameters p_;
  mutable SimTK::DiscreteVariableIndex dv_;
  mutable SimTK::CacheEntryIndex cache_;
};

GroundContactForce::GroundContactForce(SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                                       const std::vector<GroundContactPoint>& points, const GroundContactParameters& p)
    : CustomForceHandle(forces, new Impl(forces, matter, points, p)) {}

const GroundContactForce::Impl& GroundContactForce::impl() const { return implementationAs<Impl>(); }

int GroundContactForce::getNumPoints() const { return static_cast<int>(impl().points_.size()); }
const GroundContactPoint& GroundContactForce::getPoint(int i) const { return impl().points_.at(i); }
int GroundContactForce::getPointIndex(const std::string& name) const {
  for (std::size_t i = 0; i < impl().points_.size(); ++i)
    if (impl().points_[i].name == name) return static_cast<int>(i);
  throw std::out_of_range("no contact point '" + name + "'; known: " +
                          joinNames(impl().points_, [](const auto& p) { return p.name; }));
}
const GroundContactParameters& GroundContactForce::getParameters() const { return impl().p_; }
const std::vector<GroundContactPointOutputs>& GroundContactForce::getOutputs(const State& s) const {
  return impl().outputs(s);
}
Vec3 GroundContactForce::getBodyForce(const State& s, SimTK::MobilizedBodyIndex body) const {
  const auto& out = getOutputs(s);
  Vec3 f(0);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (impl().points_[i].body == body) f += out[i].force();
  return f;
}
bool GroundContactForce::isBodyInContact(const State& s, SimTK::MobilizedBodyIndex body) const {
  const auto& out = getOutputs(s);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (impl().points_[i].body == body && out[i].in_contact) return true;
  return false;
}
const GroundContactState& GroundContactForce::getContactState(const State& s) const { return impl().contactState(s); }
void GroundContactForce::setContactState(State& s, const GroundContactState& v) const {
  if (v.mode.size() != impl().points_.size() || v.anchor_m.size() != impl().points_.size())
    throw std::invalid_argument("GroundContactForce::setContactState: expected " +
                                std::to_string(impl().points_.size()) + " points");
  updStateValue<GroundContactState>(impl().forces_.updDiscreteVariable(s, impl().dv_)) = v;
}
void GroundContactForce::resetContactState(State& s) const {
  GroundContactState v;
  for (std::size_t i = 0; i < impl().points_.size(); ++i) {
    const Vec3 pos = impl().matter_.getMobilizedBody(impl().points_[i].body)
                         .findStationLocationInGround(s, impl().lowestStation(s, i));
    const bool down = impl().p_.ground_height_m - pos[1] > 0;
    v.mode.push_back(down ? ContactMode::Stick : ContactMode::Airborne);
    v.anchor_m.push_back(Vec2(pos[0], pos[2]));
  }
  setContactState(s, v);
}

}  // namespace bioloco
