#include "bioloco/muscle/MusculotendonForce.h"
#include "bioloco/core/StateValue.h"

#include <algorithm>

namespace bioloco {

using SimTK::State;

class MusculotendonForce::Impl : public SimTK::Force::Custom::Implementation {
 public:
  Impl(const SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
       const MusculotendonParameters& p, const MuscleCurveParameters& c, const MetabolicEnergyModel& met,
       const std::vector<JointCoordinate>& coords, const ExcitationSource* ex, int channel)
      : forces_(forces), matter_(matter), p_(p), c_(c), met_(met), coords_(coords), ex_(ex), channel_(channel) {
    if (coords_.size() != p_.joints.size())
      throw std::invalid_argument("MusculotendonForce '" + p_.name + "': " + std::to_string(p_.joints.size()) +
                                  " joints but " + std::to_string(coords_.size()) + " coordinates");
    mass_ = p_.mass_kg > 0 ? p_.mass_kg : met_.muscleMass(p_.max_isometric_force_N, p_.optimal_fiber_length_m);
  }

  void realizeTopology(State& s) const override {
    SimTK::Vector z0(3);
    z0[0] = p_.min_excitation;
    z0[1] = 1.0;
    z0[2] = 0.0;
    z_ = forces_.allocateZ(s, z0);
    cache_ = forces_.allocateLazyCacheEntry(s, SimTK::Stage::Dynamics, new SimTK::Value<MusculotendonOutputs>());
  }

  void calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobilityForces) const override {
    const MusculotendonOutputs& o = outputs(s);
    for (std::size_t j = 0; j < coords_.size(); ++j)
      coords_[j].applyTorque(matter_, s, o.joint_torques_Nm[j], mobilityForces);
    SimTK::Vector& zdot = forces_.updZDot(s);
    // Element access through Vector::operator[] is not inlined in the packaged Simbody; the subsystem's z
    // block is contiguous, so write through a pointer.
    double* zd = zdot.hasContiguousData() ? zdot.updContiguousScalarData() + z_ : nullptr;
    const double rates[3] = {c_.activation_dynamics ? (o.excitation - o.activation) / p_.activation_time_constant_s : 0.0,
                             o.kin.fiber_velocity_mps / p_.optimal_fiber_length_m, o.metabolic.total_W};
    for (int k = 0; k < 3; ++k) {
      if (zd) zd[k] = rates[k];
      else zdot[z_ + k] = rates[k];
    }
  }

  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

  double mtuLength(const State& s) const {
    double l = p_.referenceLength();
    for (std::size_t j = 0; j < coords_.size(); ++j) l += p_.joints[j].lengthChange(coords_[j].angle(matter_, s));
    return l;
  }

  double mtuVelocity(const State& s) const {
    double v = 0;
    for (std::size_t j = 0; j < coords_.size(); ++j)
      v += p_.joints[j].lengthDerivative(coords_[j].angle(matter_, s)) * coords_[j].angularVelocity(matter_, s);
    return v;
  }

  const MusculotendonOutputs& outputs(const State& s) const {
    if (forces_.isCacheValueRealized(s, cache_))
      return stateValue<MusculotendonOutputs>(forces_.getCacheEntry(s, cache_));
    MusculotendonOutputs& o = updStateValue<MusculotendonOutputs>(forces_.updCacheEntry(s, cache_));
    const SimTK::Vector& zv = forces_.getZ(s);
    const double z0 = zv.hasContiguousData() ? zv.getContiguousScalarData()[z_] : zv[z_];
    const double z1 = zv.hasContiguousData() ? zv.getContiguousScalarData()[z_ + 1] : zv[z_ + 1];
    const double uRaw = ex_ ? ex_->getExcitation(s, channel_) : p_.min_excitation;
    o.excitation = std::isfinite(uRaw) ? std::clamp(uRaw, p_.min_excitation, 1.0) : p_.min_excitation;
    o.activation = c_.activation_dynamics ? std::clamp(z0, p_.min_excitation, 1.0) : o.excitation;
    double l = p_.referenceLength(), v = 0;
    o.joint_torques_Nm.resize(coords_.size());
    o.moment_arms_m.resize(coords_.size());
    for (std::size_t j = 0; j < coords_.size(); ++j) {
      const double phi = coords_[j].angle(matter_, s);
      l += p_.joints[j].lengthChange(phi);
      v += p_.joints[j].lengthDerivative(phi) * coords_[j].angularVelocity(matter_, s);
      o.moment_arms_m[j] = p_.joints[j].momentArm(phi);
    }
    o.mtu_velocity_mps = v;
    o.kin = computeContraction(p_, c_, o.activation, z1, l);
    for (std::size_t j = 0; j < coords_.size(); ++j)
      o.joint_torques_Nm[j] = p_.joints[j].action_sign * o.moment_arms_m[j] * o.kin.tendon_force_N;

    MetabolicInputs in;
    in.excitation = o.excitation;
    in.activation = o.activation;
    in.normalized_fiber_length = o.kin.normalized_fiber_length;
    in.fiber_velocity_mps = o.kin.fiber_velocity_mps;
    in.active_fiber_force_N = o.kin.active_fiber_force_N;
    in.passive_fiber_force_N = o.kin.passive_fiber_force_N;
    in.mtu_force_N = o.kin.tendon_force_N;
    in.force_length = o.kin.force_length;
    in.optimal_fiber_length_m = p_.optimal_fiber_length_m;
    in.max_contraction_velocity_lopt_per_s = p_.max_contraction_velocity_lopt_per_s;
    o.metabolic = met_.rates(in, mass_, p_.slow_twitch_fraction);
    forces_.markCacheValueRealized(s, cache_);
    return o;
  }

  const SimTK::GeneralForceSubsystem& forces_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  MusculotendonParameters p_;
  MuscleCurveParameters c_;
  MetabolicEnergyModel met_;
  std::vector<JointCoordinate> coords_;
  const ExcitationSource* ex_;
  int channel_;
  double mass_ = 0;
  mutable SimTK::ZIndex z_;
  mutable SimTK::CacheEntryIndex cache_;
};

MusculotendonForce::MusculotendonForce(SimTK::GeneralForceSubsystem& forces,
                                       const SimTK::SimbodyMatterSubsystem& matter,
                                       const MusculotendonParameters& parameters, const MuscleCurveParameters& curves,
                                       const MetabolicEnergyModel& metabolics,
                                       const std::vector<JointCoordinate>& coordinates,
                                       const ExcitationSource* excitation, int channel)
    : CustomForceHandle(forces,
                        new Impl(forces, matter, parameters, curves, metabolics, coordinates, excitation, channel)) {}

const MusculotendonForce::Impl& MusculotendonForce::impl() const { return implementationAs<Impl>(); }

const MusculotendonParameters& MusculotendonForce::getParameters() const { return impl().p_; }
const MuscleCurveParameters& MusculotendonForce::getCurves() const { return impl().c_; }
double MusculotendonForce::getMass() const { return impl().mass_; }

double MusculotendonForce::getActivation(const State& s) const {
  // Without activation dynamics (the ablation option) a = u, which needs the excitation (Stage::Time and later).
  return impl().c_.activation_dynamics ? impl().forces_.getZ(s)[impl().z_] : impl().outputs(s).activation;
}
void MusculotendonForce::setActivation(State& s, double a) const { impl().forces_.updZ(s)[impl().z_] = a; }
double MusculotendonForce::getNormalizedFiberLength(const State& s) const {
  return impl().forces_.getZ(s)[impl().z_ + 1];
}
void MusculotendonForce::setNormalizedFiberLength(State& s, double l) const {
  impl().forces_.updZ(s)[impl().z_ + 1] = l;
}
double MusculotendonForce::getMetabolicEnergy(const State& s) const { return impl().forces_.getZ(s)[impl().z_ + 2]; }
void MusculotendonForce::setMetabolicEnergy(State& s, double e) const { impl().forces_.updZ(s)[impl().z_ + 2] = e; }
int MusculotendonForce::getFirstZIndexInState(const State& s) const {
  return s.getZStart(impl().forces_.getMySubsystemIndex()) + impl().z_;
}
double MusculotendonForce::getMtuLength(const State& s) const { return impl().mtuLength(s); }
double MusculotendonForce::getMtuVelocity(const State& s) const { return impl().mtuVelocity(s); }
const MusculotendonOutputs& MusculotendonForce::getOutputs(const State& s) const { return impl().outputs(s); }

}  // namespace bioloco
