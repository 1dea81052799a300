#include "bioloco/control/ReflexController.h"
#include "bioloco/core/StateValue.h"

#include <algorithm>
#include <cmath>

#include "bioloco/control/DelayLine.h"
#include "bioloco/control/ReflexLaws.h"
#include "bioloco/io/InputError.h"
#include "bioloco/core/MassCenter.h"

namespace bioloco {

using SimTK::State;

namespace {

// Signals are kept in one delay line per delay group, each just long enough for its delay, because the
// controller state is copied at every realization (docs/benchmarks.md). Slots per group:
enum Group { kHipGroup = 0, kKneeGroup, kAnkleGroup, kContactGroup, kNumGroups };
// hip (5 ms): per leg F_HAM, F_GLU, l_HFL, l_HAM, hip flexion, its rate, d̃; then Θ, Θ̇, COM velocity
constexpr int kHamF = 0, kGluF = 1, kHflL = 2, kHamL = 3, kHipFlex = 4, kHipFlexRate = 5, kDtilde = 6, kHipPerLeg = 7;
constexpr int kTrunk = 2 * kHipPerLeg, kTrunkRate = kTrunk + 1, kComVelocity = kTrunk + 2, kHipSignals = kTrunk + 3;
// knee (10 ms): per leg F_VAS, knee flexion, its rate
constexpr int kVasF = 0, kKneeFlex = 1, kKneeFlexRate = 2, kKneePerLeg = 3;
// ankle (20 ms): per leg F_SOL, F_GAS, l_TA
constexpr int kSolF = 0, kGasF = 1, kTaL = 2, kAnklePerLeg = 3;
// contact (10 ms): per leg 0/1
constexpr int kGroupSize[kNumGroups] = {kHipSignals, 2 * kKneePerLeg, 2 * kAnklePerLeg, 2};

}  // namespace

/** Controller state in the Simbody State. */
struct ReflexControllerState {
  std::array<DelayLine, kNumGroups> delays;
  std::array<ReflexLegState, 2> legs;
};

class ReflexController::Impl : public SimTK::Force::Custom::Implementation, public ExcitationSource {
 public:
  Impl(const SimTK::GeneralForceSubsystem& f, const SimTK::SimbodyMatterSubsystem& m, const ReflexControllerWiring& w,
       const ReflexControllerParameters& p)
      : forces_(f), matter_(m), com_(m), w_(w), p_(p) {
    // Files are checked when loaded; this catches parameters set otherwise (an optimizer sample).
    if (const std::string problem = neuralDelayProblem(p_); !problem.empty()) throw InputError(problem);
    for (int leg = 0; leg < 2; ++leg) {
      const ReflexLegWiring& L = w_.legs[leg];
      const int n = static_cast<int>(L.mtus.size());
      if (n > kMaxReflexMtusPerLeg || static_cast<int>(L.channels.size()) != n || static_cast<int>(L.types.size()) != n)
        throw std::invalid_argument("ReflexController: a leg's mtus, channels and types differ in size or exceed "
                                    "kMaxReflexMtusPerLeg");
      numMtus_[leg] = n;
      for (int k = 0; k < n; ++k) {
        if (!L.mtus[k]) throw std::invalid_argument("ReflexController: a leg's MTU is missing");
        const int ch = L.channels[k];
        if (ch < 0) throw std::invalid_argument("ReflexController: negative excitation channel");
        if (static_cast<int>(channelMap_.size()) <= ch) channelMap_.resize(ch + 1, -1);
        if (channelMap_[ch] >= 0) throw std::invalid_argument("ReflexController: two MTUs share a channel");
        channelMap_[ch] = leg * kMaxReflexMtusPerLeg + k;
        // The per-muscle parameters, resolved once by the MTU's type.
        prestim_[leg].stance[k] = p_.p.require(L.types[k], "stance pre-stimulation of every MTU the controller drives");
        prestim_[leg].swing[k] = p_.q.require(L.types[k], "swing pre-stimulation of every MTU the controller drives");
      }
      for (ReflexRole r : kReflexRoles) {
        const int k = L.role_mtus[static_cast<int>(r)];
        if (k < 0 || k >= n || L.types[k] != toString(r))
          throw std::invalid_argument(std::string("ReflexController: role ") + toString(r) + " is not wired");
        at(prestim_[leg].stance_roles, r) = prestim_[leg].stance[k];
        at(prestim_[leg].swing_roles, r) = prestim_[leg].swing[k];
        const double* s = p_.s.find(toString(r));
        at(prestim_[leg].swing_initiation, r) = s ? *s : 0.0;
      }
      for (ReflexRole r : {ReflexRole::VAS, ReflexRole::RF, ReflexRole::GLU, ReflexRole::HFL})
        p_.s.require(toString(r), "the swing-initiation offsets of VAS, RF, GLU, HFL");
    }
    delay_ = {p_.delay_hip_s, p_.delay_knee_s, p_.delay_ankle_s, p_.delay_contact_s};
    for (int g = 0; g < kNumGroups; ++g) proto_.delays[g] = DelayLine(kGroupSize[g], 1.0 / p_.sample_rate_Hz, delay_[g]);
  }

  // ---- Simbody hooks ----
  void realizeTopology(State& s) const override {
    // Explicit changes (initialize) invalidate Position, and with it the excitation cache below.
    dv_ = forces_.allocateAutoUpdateDiscreteVariable(s, SimTK::Stage::Position,
                                                     new SimTK::Value<ReflexControllerState>(proto_),
                                                     SimTK::Stage::Velocity);
    uCache_ = forces_.allocateLazyCacheEntry(s, SimTK::Stage::Position,
                                             new SimTK::Value<ReflexExcitations>(ReflexExcitations{}));
  }
  void calcForce(const State&, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {}
  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

  /** Computes the update of the discrete state from this (possibly accepted) state. */
  void realizeAcceleration(const State& s) const override {
    const ReflexControllerState& cur = current(s);
    if (s.getTime() < cur.delays[kHipGroup].lastTime()) return;  // an interpolated state inside the last step
    auto& upd = updStateValue<ReflexControllerState>(forces_.updDiscreteVarUpdateValue(s, dv_));
    upd = cur;
    Signals x;
    sense(s, x);
    const long long before = upd.delays[kHipGroup].lastTick();
    for (int g = 0; g < kNumGroups; ++g) upd.delays[g].append(s.getTime(), x[g].data());
    const double dt = upd.delays[kHipGroup].sampleInterval();
    for (long long k = before + 1; k <= upd.delays[kHipGroup].lastTick(); ++k) step(upd, k * dt);
    forces_.markDiscreteVarUpdateValueRealized(s, dv_);
  }

  // ---- Sensors ----
  /** Θ in the heading frame's sagittal plane (forward axis f, up y); `f` = ground x for a planar walker. */
  double trunkLean(const State& s, const SimTK::Vec3& f, double* rate) const {
    const auto& trunk = matter_.getMobilizedBody(w_.trunk_body);
    const auto& base = matter_.getMobilizedBody(w_.trunk_base_body);
    const SimTK::Vec3 D = HeadingFrame::express(f, trunk.findStationLocationInGround(s, w_.trunk_com_station) -
                                                       base.findStationLocationInGround(s, w_.trunk_base_station));
    if (rate) {
      const SimTK::Vec3 Dd = HeadingFrame::express(f, trunk.findStationVelocityInGround(s, w_.trunk_com_station) -
                                                          base.findStationVelocityInGround(s, w_.trunk_base_station));
      *rate = (D[1] * Dd[0] - D[0] * Dd[1]) / (D[0] * D[0] + D[1] * D[1]);
    }
    return std::atan2(D[0], D[1]);
  }
  double trunkLean(const State& s, double* rate) const { return trunkLean(s, w_.heading.forward(matter_, s), rate); }
  double dTilde(const State& s, int leg) const {
    return dTilde(s, leg, com_.location(s), w_.heading.forward(matter_, s));
  }
  double dTilde(const State& s, int leg, const SimTK::Vec3& com, const SimTK::Vec3& f) const {
    const SimTK::Vec3 ankle =
        matter_.getMobilizedBody(w_.legs[leg].ankle_body).findStationLocationInGround(s, w_.legs[leg].ankle_station);
    return HeadingFrame::express(f, com - ankle)[0] / w_.leg_length_m;
  }
  bool contact(const State& s, int leg) const {
    for (const ReflexContactStation& c : w_.legs[leg].contact_stations)
      if (matter_.getMobilizedBody(c.body).findStationLocationInGround(s, c.station_m)[1] <=
          w_.ground_height_m + c.radius_m)
        return true;
    return false;
  }
  using Signals = std::array<std::array<double, kHipSignals>, kNumGroups>;
  void sense(const State& s, Signals& x) const {
    using M = ReflexRole;
    const SimTK::Vec3 com = com_.location(s);
    const SimTK::Vec3 f = w_.heading.forward(matter_, s);
    for (int leg = 0; leg < 2; ++leg) {
      const ReflexLegWiring& L = w_.legs[leg];
      auto mtu = [&](M m) { return L.mtus[L.role_mtus[static_cast<int>(m)]]; };
      auto F = [&](M m) {
        return mtu(m)->getOutputs(s).kin.tendon_force_N / mtu(m)->getParameters().max_isometric_force_N;
      };
      auto l = [&](M m) { return mtu(m)->getOutputs(s).kin.normalized_fiber_length; };
      double* h = &x[kHipGroup][leg * kHipPerLeg];
      h[kHamF] = F(M::HAM);
      h[kGluF] = F(M::GLU);
      h[kHflL] = l(M::HFL);
      h[kHamL] = l(M::HAM);
      // Clinical flexion angles from GH2010 inner angles: θ = π − φ.
      h[kHipFlex] = SimTK::Pi - L.hip.angle(matter_, s);
      h[kHipFlexRate] = -L.hip.angularVelocity(matter_, s);
      h[kDtilde] = dTilde(s, leg, com, f);
      double* k = &x[kKneeGroup][leg * kKneePerLeg];
      k[kVasF] = F(M::VAS);
      k[kKneeFlex] = SimTK::Pi - L.knee.angle(matter_, s);
      k[kKneeFlexRate] = -L.knee.angularVelocity(matter_, s);
      double* a = &x[kAnkleGroup][leg * kAnklePerLeg];
      a[kSolF] = F(M::SOL);
      a[kGasF] = F(M::GAS);
      a[kTaL] = l(M::TA);
      x[kContactGroup][leg] = contact(s, leg) ? 1.0 : 0.0;
    }
    x[kHipGroup][kTrunk] = trunkLean(s, f, &x[kHipGroup][kTrunkRate]);
    x[kHipGroup][kComVelocity] = HeadingFrame::express(f, com_.velocity(s))[0];
  }
  /** Value of a slot of a group at time t − that group's delay. */
  double delayed(const ReflexControllerState& cs, int group, int slot, double t) const {
    return cs.delays[group].sample(slot, t - delay_[group]);
  }

  // ---- Phase machine, one tick at time t (ReflexLaws.h: advanceLegPhase) ----
  void step(ReflexControllerState& cs, double t) const {
    for (int leg = 0; leg < 2; ++leg) {
      const bool c = delayed(cs, kContactGroup, leg, t) > 0.5;
      const double dt = cs.delays[kHipGroup].sample(leg * kHipPerLeg + kDtilde, t);  // undelayed, at the tick
      advanceLegPhase(p_, cs.legs[leg], cs.legs[1 - leg], c, dt, delayed(cs, kHipGroup, kTrunk, t), t);
    }
  }

  // ---- Excitations ----
  const ReflexControllerState& current(const State& s) const {
    return stateValue<ReflexControllerState>(forces_.getDiscreteVariable(s, dv_));
  }
  const ReflexExcitations& excitations(const State& s) const {
    if (forces_.isCacheValueRealized(s, uCache_)) return stateValue<ReflexExcitations>(forces_.getCacheEntry(s, uCache_));
    ReflexExcitations& u = updStateValue<ReflexExcitations>(forces_.updCacheEntry(s, uCache_));
    const ReflexControllerState& cs = current(s);
    const double t = s.getTime();
    for (int leg = 0; leg < 2; ++leg) legExcitations(cs, leg, t, &u[leg * kMaxReflexMtusPerLeg]);
    forces_.markCacheValueRealized(s, uCache_);
    return u;
  }

  /** The delayed signals the leg's laws read at time t in its phase (the others stay 0): excitations are
   *  computed at every realization, so only what the phase's laws need is interpolated from the delay lines. */
  ReflexLegSignals signals(const ReflexControllerState& cs, int leg, double t, GaitPhase phase) const {
    const int h = leg * kHipPerLeg, k = leg * kKneePerLeg, an = leg * kAnklePerLeg;
    ReflexLegSignals x;
    x.l_TA = delayed(cs, kAnkleGroup, an + kTaL, t);
    const bool stancePreparation = phase == GaitPhase::StancePreparation;
    if (isStance(phase)) {
      x.F_SOL = delayed(cs, kAnkleGroup, an + kSolF, t);
      x.F_GAS = delayed(cs, kAnkleGroup, an + kGasF, t);
      x.F_VAS = delayed(cs, kKneeGroup, k + kVasF, t);
    } else {
      x.F_HAM = delayed(cs, kHipGroup, h + kHamF, t);
      x.F_GLU = delayed(cs, kHipGroup, h + kGluF, t);
      x.l_HFL = delayed(cs, kHipGroup, h + kHflL, t);
      x.l_HAM = delayed(cs, kHipGroup, h + kHamL, t);
    }
    if (isStance(phase) || stancePreparation) {
      x.knee_flexion_rad = delayed(cs, kKneeGroup, k + kKneeFlex, t);
      x.knee_flexion_rate_rad_per_s = delayed(cs, kKneeGroup, k + kKneeFlexRate, t);
      x.Theta_rad = delayed(cs, kHipGroup, kTrunk, t);
      x.Theta_rate_rad_per_s = delayed(cs, kHipGroup, kTrunkRate, t);
    }
    if (stancePreparation) {
      x.hip_flexion_rad = delayed(cs, kHipGroup, h + kHipFlex, t);
      x.hip_flexion_rate_rad_per_s = delayed(cs, kHipGroup, h + kHipFlexRate, t);
      // SIMBICON d: the other (stance) leg's d̃, back in metres.
      x.stance_ankle_com_distance_m = delayed(cs, kHipGroup, (1 - leg) * kHipPerLeg + kDtilde, t) * w_.leg_length_m;
      x.com_velocity_mps = delayed(cs, kHipGroup, kComVelocity, t);
    }
    return x;
  }

  /** Every MTU of the leg gets its pre-stimulation (p in stance, q in swing); the eight role MTUs then get
   *  their laws (ReflexLaws.h). */
  void legExcitations(const ReflexControllerState& cs, int leg, double t, double* u) const {
    const ReflexLegState& me = cs.legs[leg];
    const ReflexLegState& other = cs.legs[1 - leg];
    const LegPrestimulation& pre = prestim_[leg];
    const ReflexLegSignals x = signals(cs, leg, t, me.phase);
    const bool stance = isStance(me.phase);
    const std::array<double, kMaxReflexMtusPerLeg>& base = stance ? pre.stance : pre.swing;
    for (int k = 0; k < numMtus_[leg]; ++k) u[k] = base[k];
    const ReflexRoleValues roles =
        stance ? stanceExcitations(p_, pre.stance_roles, pre.swing_initiation, x, isLeadLeg(me, other),
                                   me.phase == GaitPhase::SwingInitiation)
               : swingExcitations(p_, pre.swing_roles, x, me.theta_lto_rad, me.phase == GaitPhase::StancePreparation);
    const ReflexLegWiring& L = w_.legs[leg];
    for (int r = 0; r < kNumReflexRoles; ++r) u[L.role_mtus[r]] = roles[r];
  }

  double getExcitation(const State& s, int channel) const override {
    if (channel < 0 || channel >= static_cast<int>(channelMap_.size()) || channelMap_[channel] < 0) return 0.0;
    return excitations(s)[channelMap_[channel]];
  }

  void initialize(State& s) const {
    const SimTK::System& sys = forces_.getSystem();
    sys.realize(s, SimTK::Stage::Velocity);
    ReflexControllerState cs = proto_;
    Signals x;
    sense(s, x);
    for (int g = 0; g < kNumGroups; ++g) cs.delays[g].reset(s.getTime(), x[g].data());
    const double Theta = x[kHipGroup][kTrunk];
    for (int leg = 0; leg < 2; ++leg) {
      const bool c = x[kContactGroup][leg] > 0.5;
      cs.legs[leg].phase = c ? GaitPhase::Stance : GaitPhase::Swing;
      cs.legs[leg].phase_start_time_s = s.getTime() - (leg == 0 ? 0.0 : 1e-3);  // a definite lead leg
      cs.legs[leg].theta_lto_rad = Theta;
    }
    updStateValue<ReflexControllerState>(forces_.updDiscreteVariable(s, dv_)) = cs;
  }

  const SimTK::GeneralForceSubsystem& forces_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  MassCenter com_;  // whole-body COM from the default mass properties (cheaper than Simbody's per-call look-ups)
  ReflexControllerWiring w_;
  ReflexControllerParameters p_;
  ReflexControllerState proto_;
  std::array<double, kNumGroups> delay_{};
  std::vector<int> channelMap_;  // model channel → controller index
  /** The per-muscle parameters of one leg, resolved once: by MTU position, and by role. */
  struct LegPrestimulation {
    std::array<double, kMaxReflexMtusPerLeg> stance{}, swing{};   // p_m, q_m
    ReflexRoleValues stance_roles{}, swing_roles{}, swing_initiation{};  // p, q, s by role
  };
  std::array<LegPrestimulation, 2> prestim_{};
  std::array<int, 2> numMtus_{};
  mutable SimTK::DiscreteVariableIndex dv_;
  mutable SimTK::CacheEntryIndex uCache_;
};

ReflexController::ReflexController(SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                                   const ReflexControllerWiring& wiring, const ReflexControllerParameters& parameters)
    : CustomForceHandle(forces, new Impl(forces, matter, wiring, parameters)) {}

const ReflexController::Impl& ReflexController::impl() const { return implementationAs<Impl>(); }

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
const ReflexExcitations& ReflexController::getExcitations(const State& s) const { return impl().excitations(s); }
const ReflexControllerParameters& ReflexController::getParameters() const { return impl().p_; }
const ReflexControllerWiring& ReflexController::getWiring() const { return impl().w_; }
int ReflexController::excitationIndex(int leg, ReflexRole role) const {
  return leg * kMaxReflexMtusPerLeg + impl().w_.legs.at(leg).role_mtus[static_cast<int>(role)];
}

}  // namespace bioloco
