#include "bioloco/muscle/MusculotendonForceSet.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "bioloco/core/StateValue.h"

namespace bioloco {

using SimTK::State;

class MusculotendonForceSet::Impl : public SimTK::Force::Custom::Implementation {
 public:
  /** One MTU's constants. */
  struct Unit {
    MusculotendonParameters p;
    std::vector<JointCoordinate> coords;
    int channel = 0;
    double mass_kg = 0;
  };

  Impl(const SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
       const MuscleCurveParameters& c, const MetabolicEnergyModel& met, const ExcitationSource* ex)
      : forces_(forces), matter_(matter), c_(c), met_(met), ex_(ex) {}

  int add(const MusculotendonParameters& p, const std::vector<JointCoordinate>& coords, int channel) {
    if (coords.size() != p.joints.size())
      throw std::invalid_argument("MusculotendonForce '" + p.name + "': " + std::to_string(p.joints.size()) +
                                  " joints but " + std::to_string(coords.size()) + " coordinates");
    Unit u{p, coords, channel, p.mass_kg > 0 ? p.mass_kg : met_.muscleMass(p.max_isometric_force_N, p.optimal_fiber_length_m)};
    units_.push_back(std::move(u));
    return static_cast<int>(units_.size()) - 1;
  }

  void realizeTopology(State& s) const override {
    SimTK::Vector z0(3 * static_cast<int>(units_.size()));
    for (std::size_t i = 0; i < units_.size(); ++i) {
      z0[3 * i] = units_[i].p.min_excitation;
      z0[3 * i + 1] = 1.0;
      z0[3 * i + 2] = 0.0;
    }
    z_ = forces_.allocateZ(s, z0);
    std::vector<MusculotendonOutputs> outputs(units_.size());
    for (std::size_t i = 0; i < units_.size(); ++i) {
      outputs[i].joint_torques_Nm.resize(units_[i].coords.size());
      outputs[i].moment_arms_m.resize(units_[i].coords.size());
    }
    cache_ = forces_.allocateLazyCacheEntry(s, SimTK::Stage::Dynamics,
                                            new SimTK::Value<std::vector<MusculotendonOutputs>>(outputs));
  }

  void calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobilityForces) const override {
    const std::vector<MusculotendonOutputs>& all = outputs(s);
    SimTK::Vector& zdot = forces_.updZDot(s);
    // Element access through Vector::operator[] is not inlined in the packaged Simbody; the subsystem's z
    // block is contiguous, so write through a pointer.
    double* zd = zdot.hasContiguousData() ? zdot.updContiguousScalarData() + z_ : nullptr;
    for (std::size_t i = 0; i < units_.size(); ++i) {
      const Unit& u = units_[i];
      const MusculotendonOutputs& o = all[i];
      for (std::size_t j = 0; j < u.coords.size(); ++j)
        u.coords[j].applyTorque(matter_, s, o.joint_torques_Nm[j], mobilityForces);
      const double rates[3] = {
          c_.activation_dynamics ? (o.excitation - o.activation) / u.p.activation_time_constant_s : 0.0,
          o.kin.fiber_velocity_mps / u.p.optimal_fiber_length_m, o.metabolic.total_W};
      for (int k = 0; k < 3; ++k) {
        if (zd) zd[3 * i + k] = rates[k];
        else zdot[z_ + static_cast<int>(3 * i) + k] = rates[k];
      }
    }
  }

  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

  double mtuLength(const State& s, int i) const {
    const Unit& u = units_[i];
    double l = u.p.referenceLength();
    for (std::size_t j = 0; j < u.coords.size(); ++j) l += u.p.joints[j].lengthChange(u.coords[j].angle(matter_, s));
    return l;
  }

  double mtuVelocity(const State& s, int i) const {
    const Unit& u = units_[i];
    double v = 0;
    for (std::size_t j = 0; j < u.coords.size(); ++j)
      v += u.p.joints[j].lengthDerivative(u.coords[j].angle(matter_, s)) * u.coords[j].angularVelocity(matter_, s);
    return v;
  }

  const std::vector<MusculotendonOutputs>& outputs(const State& s) const {
    if (forces_.isCacheValueRealized(s, cache_))
      return stateValue<std::vector<MusculotendonOutputs>>(forces_.getCacheEntry(s, cache_));
    std::vector<MusculotendonOutputs>& all =
        updStateValue<std::vector<MusculotendonOutputs>>(forces_.updCacheEntry(s, cache_));
    const SimTK::Vector& zv = forces_.getZ(s);
    const double* z = zv.hasContiguousData() ? zv.getContiguousScalarData() + z_ : nullptr;
    for (std::size_t i = 0; i < units_.size(); ++i) {
      const Unit& u = units_[i];
      const MusculotendonParameters& p = u.p;
      MusculotendonOutputs& o = all[i];
      const int zi = static_cast<int>(3 * i);
      const double z0 = z ? z[zi] : zv[z_ + zi];
      const double z1 = z ? z[zi + 1] : zv[z_ + zi + 1];
      const double uRaw = ex_ ? ex_->getExcitation(s, u.channel) : p.min_excitation;
      o.excitation = std::isfinite(uRaw) ? std::clamp(uRaw, p.min_excitation, 1.0) : p.min_excitation;
      o.activation = c_.activation_dynamics ? std::clamp(z0, p.min_excitation, 1.0) : o.excitation;
      double l = p.referenceLength(), v = 0;
      for (std::size_t j = 0; j < u.coords.size(); ++j) {
        const double phi = u.coords[j].angle(matter_, s);
        l += p.joints[j].lengthChange(phi);
        v += p.joints[j].lengthDerivative(phi) * u.coords[j].angularVelocity(matter_, s);
        o.moment_arms_m[j] = p.joints[j].momentArm(phi);
      }
      o.mtu_velocity_mps = v;
      o.kin = computeContraction(p, c_, o.activation, z1, l);
      for (std::size_t j = 0; j < u.coords.size(); ++j)
        o.joint_torques_Nm[j] = p.joints[j].action_sign * o.moment_arms_m[j] * o.kin.tendon_force_N;

      MetabolicInputs in;
      in.excitation = o.excitation;
      in.activation = o.activation;
      in.normalized_fiber_length = o.kin.normalized_fiber_length;
      in.fiber_velocity_mps = o.kin.fiber_velocity_mps;
      in.active_fiber_force_N = o.kin.active_fiber_force_N;
      in.passive_fiber_force_N = o.kin.passive_fiber_force_N;
      in.mtu_force_N = o.kin.tendon_force_N;
      in.force_length = o.kin.force_length;
      in.optimal_fiber_length_m = p.optimal_fiber_length_m;
      in.max_contraction_velocity_lopt_per_s = p.max_contraction_velocity_lopt_per_s;
      o.metabolic = met_.rates(in, u.mass_kg, p.slow_twitch_fraction);
    }
    forces_.markCacheValueRealized(s, cache_);
    return all;
  }

  const SimTK::GeneralForceSubsystem& forces_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  MuscleCurveParameters c_;
  MetabolicEnergyModel met_;
  const ExcitationSource* ex_;
  std::vector<Unit> units_;
  mutable SimTK::ZIndex z_;
  mutable SimTK::CacheEntryIndex cache_;
};

MusculotendonForceSet::MusculotendonForceSet(SimTK::GeneralForceSubsystem& forces,
                                             const SimTK::SimbodyMatterSubsystem& matter,
                                             const MuscleCurveParameters& curves,
                                             const MetabolicEnergyModel& metabolics,
                                             const ExcitationSource* excitation)
    : CustomForceHandle(forces, new Impl(forces, matter, curves, metabolics, excitation)) {}

const MusculotendonForceSet::Impl& MusculotendonForceSet::impl() const { return implementationAs<Impl>(); }

int MusculotendonForceSet::add(const MusculotendonParameters& parameters,
                               const std::vector<JointCoordinate>& coordinates, int channel) {
  return updImplementationAs<Impl>().add(parameters, coordinates, channel);
}
int MusculotendonForceSet::size() const { return static_cast<int>(impl().units_.size()); }
const MusculotendonParameters& MusculotendonForceSet::getParameters(int i) const { return impl().units_[i].p; }
const MuscleCurveParameters& MusculotendonForceSet::getCurves() const { return impl().c_; }
double MusculotendonForceSet::getMass(int i) const { return impl().units_[i].mass_kg; }
double MusculotendonForceSet::getZ(const State& s, int i, int k) const {
  return impl().forces_.getZ(s)[impl().z_ + 3 * i + k];
}
void MusculotendonForceSet::setZ(State& s, int i, int k, double value) const {
  impl().forces_.updZ(s)[impl().z_ + 3 * i + k] = value;
}
int MusculotendonForceSet::getFirstZIndexInState(const State& s, int i) const {
  return s.getZStart(impl().forces_.getMySubsystemIndex()) + impl().z_ + 3 * i;
}
double MusculotendonForceSet::getMtuLength(const State& s, int i) const { return impl().mtuLength(s, i); }
double MusculotendonForceSet::getMtuVelocity(const State& s, int i) const { return impl().mtuVelocity(s, i); }
const MusculotendonOutputs& MusculotendonForceSet::getOutputs(const State& s, int i) const {
  return impl().outputs(s)[i];
}

}  // namespace bioloco
