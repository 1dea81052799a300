#include "bioloco/control/ReflexController.h"

#include <algorithm>
#include <cmath>

#include "bioloco/control/DelayLine.h"

namespace bioloco {

using SimTK::State;

namespace {

// Signal layout of the delay line: per leg kLegSignals values, then the global ones.
constexpr int kForce = 0;     // + MuscleType: F_MTU/F0
constexpr int kLength = 8;    // + MuscleType: l_CE/l_opt
constexpr int kKneeFlex = 16, kKneeFlexRate = 17, kHipFlex = 18, kHipFlexRate = 19, kContact = 20, kDtilde = 21;
constexpr int kLegSignals = 22;
constexpr int kTrunk = 2 * kLegSignals, kTrunkRate = kTrunk + 1, kComVelocity = kTrunk + 2;
constexpr int kNumSignals = kComVelocity + 1;

inline double pos(double x) { return x > 0 ? x : 0; }
inline double neg(double x) { return x < 0 ? x : 0; }

}  // namespace

/** Controller state in the Simbody State. */
struct ReflexControllerState {
  DelayLine delays;
  std::array<ReflexLegState, 2> legs;
};

class ReflexController::Impl : public SimTK::Force::Custom::Implementation, public ExcitationSource {
 public:
  Impl(const SimTK::GeneralForceSubsystem& f, const SimTK::SimbodyMatterSubsystem& m, const ReflexControllerWiring& w,
       const ReflexControllerParameters& p)
      : forces_(f), matter_(m), w_(w), p_(p) {
    for (int leg = 0; leg < 2; ++leg)
      for (int i = 0; i < kNumMuscleTypes; ++i) {
        if (!w_.legs[leg].mtus[i]) throw std::invalid_argument("ReflexController: a leg is missing one of its 8 MTUs");
        const int ch = w_.legs[leg].channels[i];
        if (ch < 0) throw std::invalid_argument("ReflexController: negative excitation channel");
        if (static_cast<int>(channelMap_.size()) <= ch) channelMap_.resize(ch + 1, -1);
        if (channelMap_[ch] >= 0) throw std::invalid_argument("ReflexController: two MTUs share a channel");
        channelMap_[ch] = leg * kNumMuscleTypes + i;
      }
    const double maxDelay = std::max({p_.delay_hip_s, p_.delay_knee_s, p_.delay_ankle_s, p_.delay_contact_s});
    proto_.delays = DelayLine(kNumSignals, 1.0 / p_.sample_rate_Hz, maxDelay + 0.01);
    for (int i = 0; i < kNumMuscleTypes; ++i) {
      const auto m = static_cast<MuscleType>(i);
      muscleDelay_[i] = (m == MuscleType::VAS) ? p_.delay_knee_s
                        : (m == MuscleType::GAS || m == MuscleType::SOL || m == MuscleType::TA) ? p_.delay_ankle_s
                                                                                               : p_.delay_hip_s;
    }
  }

  // ---- Simbody hooks ----
  void realizeTopology(State& s) const override {
    // Explicit changes (initialize) invalidate Position, and with it the excitation cache below.
    dv_ = forces_.allocateAutoUpdateDiscreteVariable(s, SimTK::Stage::Position,
                                                     new SimTK::Value<ReflexControllerState>(proto_),
                                                     SimTK::Stage::Velocity);
    uCache_ = forces_.allocateLazyCacheEntry(s, SimTK::Stage::Position,
                                             new SimTK::Value<std::array<double, 2 * kNumMuscleTypes>>());
  }
  void calcForce(const State&, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {}
  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

  /** Computes the update of the discrete state from this (possibly accepted) state. */
  void realizeAcceleration(const State& s) const override {
    const ReflexControllerState& cur = current(s);
    if (s.getTime() < cur.delays.lastTime()) return;  // an interpolated state inside the last step
    auto& upd = SimTK::Value<ReflexControllerState>::updDowncast(forces_.updDiscreteVarUpdateValue(s, dv_)).upd();
    upd = cur;
    std::array<double, kNumSignals> x;
    sense(s, x.data());
    const long long before = upd.delays.lastTick();
    upd.delays.append(s.getTime(), x.data());
    for (long long k = before + 1; k <= upd.delays.lastTick(); ++k) step(upd, k * upd.delays.sampleInterval());
    forces_.markDiscreteVarUpdateValueRealized(s, dv_);
  }

  // ---- Sensors ----
  double trunkLean(const State& s, double* rate) const {
    const auto& trunk = matter_.getMobilizedBody(w_.trunk_body);
    const auto& base = matter_.getMobilizedBody(w_.trunk_base_body);
    const SimTK::Vec3 D = trunk.findStationLocationInGround(s, w_.trunk_com_station) -
                          base.findStationLocationInGround(s, w_.trunk_base_station);
    if (rate) {
      const SimTK::Vec3 Dd = trunk.findStationVelocityInGround(s, w_.trunk_com_station) -
                             base.findStationVelocityInGround(s, w_.trunk_base_station);
      *rate = (D[1] * Dd[0] - D[0] * Dd[1]) / (D[0] * D[0] + D[1] * D[1]);
    }
    return std::atan2(D[0], D[1]);
  }
  double dTilde(const State& s, int leg) const {
    const SimTK::Vec3 com = matter_.calcSystemMassCenterLocationInGround(s);
    const SimTK::Vec3 ankle =
        matter_.getMobilizedBody(w_.legs[leg].ankle_body).findStationLocationInGround(s, w_.legs[leg].ankle_station);
    return (com[0] - ankle[0]) / w_.leg_length_m;
  }
  bool contact(const State& s, int leg) const {
    for (const auto& [body, station] : w_.legs[leg].contact_stations)
      if (matter_.getMobilizedBody(body).findStationLocationInGround(s, station)[1] <=
          w_.ground_height_m + w_.legs[leg].contact_radius_m)
        return true;
    return false;
  }
  void sense(const State& s, double* x) const {
    for (int leg = 0; leg < 2; ++leg) {
      const ReflexLegWiring& L = w_.legs[leg];
      double* y = x + leg * kLegSignals;
      for (int i = 0; i < kNumMuscleTypes; ++i) {
        const MusculotendonOutputs& o = L.mtus[i]->getOutputs(s);
        y[kForce + i] = o.kin.tendon_force_N / L.mtus[i]->getParameters().max_isometric_force_N;
        y[kLength + i] = o.kin.normalized_fiber_length;
      }
      // Clinical flexion angles from GH2010 inner angles: θ = π − φ.
      y[kKneeFlex] = SimTK::Pi - L.knee.angle(matter_, s);
      y[kKneeFlexRate] = -L.knee.angularVelocity(matter_, s);
      y[kHipFlex] = SimTK::Pi - L.hip.angle(matter_, s);
      y[kHipFlexRate] = -L.hip.angularVelocity(matter_, s);
      y[kContact] = contact(s, leg) ? 1.0 : 0.0;
      y[kDtilde] = dTilde(s, leg);
    }
    x[kTrunk] = trunkLean(s, &x[kTrunkRate]);
    x[kComVelocity] = matter_.calcSystemMassCenterVelocityInGround(s)[0];
  }

  // ---- Phase machine, one tick at time t ----
  void step(ReflexControllerState& cs, double t) const {
    const DelayLine& d = cs.delays;
    for (int leg = 0; leg < 2; ++leg) {
      ReflexLegState& me = cs.legs[leg];
      const ReflexLegState& other = cs.legs[1 - leg];
      const bool c = d.sample(leg * kLegSignals + kContact, t - p_.delay_contact_s) > 0.5;
      const double dt = d.sample(leg * kLegSignals + kDtilde, t);
      if (isStance(me.phase)) {
        if (!c) {
          me.phase = GaitPhase::Swing;
          me.phase_start_time_s = t;
          me.theta_lto_rad = d.sample(kTrunk, t - p_.delay_hip_s);
        } else if (me.phase == GaitPhase::Stance &&
                   (dt > p_.d_SI || (isStance(other.phase) && other.phase_start_time_s > me.phase_start_time_s))) {
          me.phase = GaitPhase::SwingInitiation;
        }
      } else {
        if (c) {
          me.phase = GaitPhase::Stance;
          me.phase_start_time_s = t;
        } else if (me.phase == GaitPhase::Swing && dt < p_.d_SP) {
          me.phase = GaitPhase::StancePreparation;
        }
      }
    }
  }

  // ---- Excitations ----
  const ReflexControllerState& current(const State& s) const {
    return SimTK::Value<ReflexControllerState>::downcast(forces_.getDiscreteVariable(s, dv_)).get();
  }
  const std::array<double, 2 * kNumMuscleTypes>& excitations(const State& s) const {
    using Arr = std::array<double, 2 * kNumMuscleTypes>;
    if (forces_.isCacheValueRealized(s, uCache_))
      return SimTK::Value<Arr>::downcast(forces_.getCacheEntry(s, uCache_)).get();
    Arr& u = SimTK::Value<Arr>::updDowncast(forces_.updCacheEntry(s, uCache_)).upd();
    const ReflexControllerState& cs = current(s);
    const double t = s.getTime();
    for (int leg = 0; leg < 2; ++leg) legExcitations(cs, leg, t, &u[leg * kNumMuscleTypes]);
    forces_.markCacheValueRealized(s, uCache_);
    return u;
  }

  void legExcitations(const ReflexControllerState& cs, int leg, double t, double* u) const {
    const DelayLine& d = cs.delays;
    const int o = leg * kLegSignals;
    auto F = [&](MuscleType m) { return d.sample(o + kForce + int(m), t - muscleDelay_[int(m)]); };
    auto Lt = [&](MuscleType m) { return d.sample(o + kLength + int(m), t - muscleDelay_[int(m)]); };
    auto at = [&](MuscleType m) -> double& { return u[int(m)]; };
    using M = MuscleType;
    const ReflexLegState& me = cs.legs[leg];
    const ReflexLegState& other = cs.legs[1 - leg];
    const double Theta = d.sample(kTrunk, t - p_.delay_hip_s);
    const double ThetaRate = d.sample(kTrunkRate, t - p_.delay_hip_s);

    if (isStance(me.phase)) {
      for (int i = 0; i < kNumMuscleTypes; ++i) u[i] = p_.p[i];
      const double fSol = F(M::SOL);
      at(M::SOL) += p_.G_SOL * fSol;
      at(M::TA) += p_.G_TA * pos(Lt(M::TA) - p_.H_TA) - p_.G_SOL_TA * fSol;
      at(M::GAS) += p_.G_GAS * F(M::GAS);
      at(M::VAS) += p_.G_VAS * F(M::VAS);
      const double knee = d.sample(o + kKneeFlex, t - p_.delay_knee_s);
      const double kneeRate = d.sample(o + kKneeFlexRate, t - p_.delay_knee_s);
      if (kneeRate < 0) at(M::VAS) += p_.k_theta * neg(knee - p_.theta_k_off_rad);
      const bool lead = !isStance(other.phase) || me.phase_start_time_s >= other.phase_start_time_s;
      if (lead) {
        auto pd = [&](const PdLaw& l) { return l.K_per_rad * (Theta - l.target_rad) + l.D_s_per_rad * ThetaRate; };
        at(M::HAM) += pos(pd(p_.trunk_HAM));
        at(M::GLU) += pos(pd(p_.trunk_GLU));
        at(M::HFL) += -neg(pd(p_.trunk_HFL));
      }
      if (me.phase == GaitPhase::SwingInitiation) {
        at(M::VAS) -= p_.s[int(M::VAS)];
        at(M::RF) += p_.s[int(M::RF)];
        at(M::GLU) -= p_.s[int(M::GLU)];
        at(M::HFL) += p_.s[int(M::HFL)];
      }
      return;
    }
    for (int i = 0; i < kNumMuscleTypes; ++i) u[i] = p_.q[i];
    at(M::TA) += p_.G_TA_swing * pos(Lt(M::TA) - p_.H_TA_swing);
    at(M::HAM) += p_.G_HAM * F(M::HAM);
    const double gluSwing = p_.G_GLU * F(M::GLU);
    const double hflSwing = p_.G_HFL * pos(Lt(M::HFL) - p_.H_HFL) - p_.G_HAM_HFL * pos(Lt(M::HAM) - p_.H_HAM) +
                            p_.k_Theta * (me.theta_lto_rad - p_.trunk_HFL.target_rad);
    if (me.phase != GaitPhase::StancePreparation) {
      at(M::GLU) += gluSwing;
      at(M::HFL) += hflSwing;
      return;
    }
    // Stance preparation: hip PD toward the SIMBICON target, knee PD toward its target.
    double hip = d.sample(o + kHipFlex, t - p_.delay_hip_s);
    double hipRate = d.sample(o + kHipFlexRate, t - p_.delay_hip_s);
    if (p_.hip_target_global) hip -= Theta, hipRate -= ThetaRate;
    const double dist = d.sample((1 - leg) * kLegSignals + kDtilde, t - p_.delay_hip_s) * w_.leg_length_m;
    const double vel = d.sample(kComVelocity, t - p_.delay_hip_s);
    const double target = p_.theta_h0_rad + p_.c_d * dist + p_.c_v * vel;
    const double e = hip - target;
    const double glu = pos(p_.sp_GLU.K_per_rad * e + p_.sp_GLU.D_s_per_rad * hipRate);
    const double hfl = -neg(p_.sp_HFL.K_per_rad * e + p_.sp_HFL.D_s_per_rad * hipRate);
    const double knee = d.sample(o + kKneeFlex, t - p_.delay_knee_s);
    const double kneeRate = d.sample(o + kKneeFlexRate, t - p_.delay_knee_s);
    const double vas = pos(p_.sp_VAS.K_per_rad * (knee - p_.sp_VAS.target_rad) + p_.sp_VAS.D_s_per_rad * kneeRate);
    at(M::GLU) += glu + (p_.sp_replaces ? 0.0 : gluSwing);
    at(M::HFL) += hfl + (p_.sp_replaces ? 0.0 : hflSwing);
    at(M::VAS) += vas;
  }

  double getExcitation(const State& s, int channel) const override {
    if (channel < 0 || channel >= static_cast<int>(channelMap_.size()) || channelMap_[channel] < 0) return 0.0;
    return excitations(s)[channelMap_[channel]];
  }

  void initialize(State& s) const {
    const SimTK::System& sys = forces_.getSystem();
    sys.realize(s, SimTK::Stage::Velocity);
    ReflexControllerState cs = proto_;
    std::array<double, kNumSignals> x;
    sense(s, x.data());
    cs.delays.reset(s.getTime(), x.data());
    const double Theta = x[kTrunk];
    for (int leg = 0; leg < 2; ++leg) {
      const bool c = x[leg * kLegSignals + kContact] > 0.5;
      cs.legs[leg].phase = c ? GaitPhase::Stance : GaitPhase::Swing;
      cs.legs[leg].phase_start_time_s = s.getTime() - (leg == 0 ? 0.0 : 1e-3);  // a definite lead leg
      cs.legs[leg].theta_lto_rad = Theta;
    }
    SimTK::Value<ReflexControllerState>::updDowncast(forces_.updDiscreteVariable(s, dv_)).upd() = cs;
  }

  const SimTK::GeneralForceSubsystem& forces_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  ReflexControllerWiring w_;
  ReflexControllerParameters p_;
  ReflexControllerState proto_;
  std::array<double, kNumMuscleTypes> muscleDelay_{};
  std::vector<int> channelMap_;  // model channel → controller index
  mutable SimTK::DiscreteVariableIndex dv_;
  mutable SimTK::CacheEntryIndex uCache_;
};

ReflexController::ReflexController(SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                                   const ReflexControllerWiring& wiring, const ReflexControllerParameters& parameters)
    : SimTK::Force::Custom(forces, new Impl(forces, matter, wiring, parameters)) {}

const ReflexController::Impl& ReflexController::impl() const { return static_cast<const Impl&>(getImplementation()); }
const ExcitationSource& ReflexController::excitationSource() const { return impl(); }
void ReflexController::initialize(State& s) const { impl().initialize(s); }
double ReflexController::maxStepSize() const {
  const auto& p = impl().p_;
  double minPositive = 1e30;
  for (double d : {p.delay_hip_s, p.delay_knee_s, p.delay_ankle_s, p.delay_contact_s})
    if (d > 0) minPositive = std::min(minPositive, d);
  return minPositive < 1e30 ? minPositive : 1.0 / p.sample_rate_Hz;  // all zero (ablation): one tick
}
const ReflexLegState& ReflexController::getLegState(const State& s, int leg) const {
  return impl().current(s).legs.at(leg);
}
double ReflexController::getTrunkLean(const State& s) const { return impl().trunkLean(s, nullptr); }
double ReflexController::getNormalizedComAnkleDistance(const State& s, int leg) const { return impl().dTilde(s, leg); }
bool ReflexController::isFootInContact(const State& s, int leg) const { return impl().contact(s, leg); }
const std::array<double, 2 * kNumMuscleTypes>& ReflexController::getExcitations(const State& s) const {
  return impl().excitations(s);
}
const ReflexControllerParameters& ReflexController::getParameters() const { return impl().p_; }

}  // namespace bioloco
