#pragma once
/** @file
 * The reflex laws of Wang et al. 2012 §4 (extending Geyer & Herr 2010, "GH2010"), each in one named place:
 * the feedback mappings of §4.1, the stance laws of §4.2, the swing and stance-preparation laws of §4.3 with the
 * SIMBICON hip target (Yin et al. 2007), and the decisions of the per-leg phase machine (§4, Figure 4).
 *
 * They are pure functions of parameters and of signals that the caller has already delayed (§4.1: hip group
 * 5 ms, knee 10 ms, ankle 20 ms, contact 10 ms). ReflexController gathers the signals, calls these and hands the
 * results to the MTUs, which clamp u to [u_min, 1]. Excitations are dimensionless, forces F̃ = F/F0, lengths
 * l̃ = l_CE/l_opt, angles in rad (flexion +; the trunk Θ forward lean +), rates in rad/s.
 *
 * The order of the floating-point operations in each law is part of its definition (the pinned results of
 * tests/simulation/test_pinned_results.cpp depend on it bit for bit): each function documents its expression
 * with the parentheses it evaluates.
 */
#include <array>

#include "bioloco/control/ReflexLegState.h"
#include "bioloco/control/ReflexControllerParameters.h"
#include "bioloco/control/ReflexRole.h"

namespace bioloco {

// ---- §4.1 building blocks ----

/** {x}₊: x where x > 0, else 0 (§4.1). */
inline double positivePart(double x) { return x > 0 ? x : 0; }
/** {x}₋: x where x < 0, else 0 (§4.1). */
inline double negativePart(double x) { return x < 0 ? x : 0; }
/** Force feedback u^F = G·F̃ (§4.1; GH2010 positive force feedback). */
double forceFeedback(double G, double F_normalized);
/** Length feedback u^L = G·{l̃ − H}₊ (§4.1 writes {G·(l̃ − H)}₊, the same for G ≥ 0; GH2010 [l̃ − l_off]⁺). */
double lengthFeedback(double G, double l_normalized, double H);
/** The PD signal K·(θ − θ_target) + D·θ̇ of §4.1's u^θ; the law then keeps its positive part ("+", a muscle whose
 *  torque opposes increasing θ) or its negated negative part ("−"). */
double pdSignal(double K_per_rad, double D_s_per_rad, double theta_rad, double target_rad, double rate_rad_per_s);

/** Values by role (index: ReflexRole), e.g. a leg's pre-stimulations or excitations. */
using ReflexRoleValues = std::array<double, kNumReflexRoles>;
inline double& at(ReflexRoleValues& v, ReflexRole r) { return v[static_cast<int>(r)]; }
inline double at(const ReflexRoleValues& v, ReflexRole r) { return v[static_cast<int>(r)]; }

/** What one leg's laws read, each delayed by its group's delay (§4.1). */
struct ReflexLegSignals {
  // Ankle group (Δt_ankle, 20 ms).
  double F_SOL = 0, F_GAS = 0;  ///< F/F0
  double l_TA = 0;              ///< l_CE/l_opt
  // Knee group (Δt_VAS, 10 ms).
  double F_VAS = 0;
  double knee_flexion_rad = 0, knee_flexion_rate_rad_per_s = 0;  ///< θ_k, θ̇_k
  // Hip group (Δt_hip, 5 ms).
  double F_HAM = 0, F_GLU = 0;
  double l_HFL = 0, l_HAM = 0;
  double hip_flexion_rad = 0, hip_flexion_rate_rad_per_s = 0;    ///< θ_h, θ̇_h (local hip flexion)
  double Theta_rad = 0, Theta_rate_rad_per_s = 0;                ///< Θ, Θ̇: upper-body lean, forward +
  double stance_ankle_com_distance_m = 0;  ///< SIMBICON d: x_COM − x_ankle of the other (stance) leg (m)
  double com_velocity_mps = 0;             ///< SIMBICON v: forward COM velocity (m/s)
};

// ---- §4.2 stance laws: u_m = p_m + feedback ----

/** SOL: u = p_SOL + G_SOL·F̃_SOL (§4.2; GH2010 SOL stance law). */
double solStanceExcitation(const ReflexControllerParameters& P, double p_SOL, const ReflexLegSignals& x);
/** TA: u = p_TA + (G_TA·{l̃_TA − H_TA}₊ − G_SOL,TA·F̃_SOL): length feedback with SOL force inhibition (§4.2;
 *  GH2010 TA stance law). */
double taStanceExcitation(const ReflexControllerParameters& P, double p_TA, const ReflexLegSignals& x);
/** GAS: u = p_GAS + G_GAS·F̃_GAS (§4.2; GH2010). */
double gasStanceExcitation(const ReflexControllerParameters& P, double p_GAS, const ReflexLegSignals& x);
/** VAS: u = (p_VAS + G_VAS·F̃_VAS) + k_θ·{θ_k − θ_k^off}₋, the inhibition only while the knee extends (θ̇_k < 0)
 *  (§4.2; GH2010's over-extension term, without its contralateral-load inhibition). */
double vasStanceExcitation(const ReflexControllerParameters& P, double p_VAS, const ReflexLegSignals& x);

/** The upper-body PD of the lead stance leg (§4.2 {u^Θ}_lead; GH2010 without its load scaling), added to
 *  HAM and GLU as the positive part {K·(Θ − Θ_m) + D·Θ̇}₊ (hip extensors right a forward lean) and to HFL as the
 *  negated negative part −{…}₋ (a backward lean). */
struct TrunkPdExcitations {
  double HAM = 0, GLU = 0, HFL = 0;
};
TrunkPdExcitations trunkPdExcitations(const ReflexControllerParameters& P, double Theta_rad, double Theta_rate);

/** The swing-initiation offsets (§4.2, last column): VAS −s_VAS, RF +s_RF, GLU −s_GLU, HFL +s_HFL (GH2010 ΔS on
 *  GLU and HFL), applied to stance excitations `u` in that order. */
void applySwingInitiationOffsets(const ReflexRoleValues& s, ReflexRoleValues& u);

/** The lead leg (§4.2): a stance leg leads when the other leg is in swing, or (double stance) when it touched
 *  down last, i.e. its stance began at or after the other's. Only the lead leg runs the trunk PD (GH2010 instead
 *  scales the hip PD by leg load, and marks the trailing leg with its DSup_trail flip-flop). */
bool isLeadLeg(const ReflexLegState& me, const ReflexLegState& other);

/** All stance excitations of one leg's role MTUs (§4.2): u = p, then SOL, TA, GAS and VAS by their laws, then,
 *  for the lead leg, the trunk PD on HAM, GLU, HFL, then, in swing initiation, the offsets. */
ReflexRoleValues stanceExcitations(const ReflexControllerParameters& P, const ReflexRoleValues& p,
                                   const ReflexRoleValues& s, const ReflexLegSignals& x, bool lead,
                                   bool swing_initiation);

// ---- §4.3 swing laws: u_m = q_m + feedback ----

/** TA: u = q_TA + G_TA·{l̃_TA − H_TA}₊ with the swing gains (§4.3; GH2010, no SOL inhibition). */
double taSwingExcitation(const ReflexControllerParameters& P, double q_TA, const ReflexLegSignals& x);
/** HAM: u = q_HAM + G_HAM·F̃_HAM (§4.3; GH2010). */
double hamSwingExcitation(const ReflexControllerParameters& P, double q_HAM, const ReflexLegSignals& x);
/** GLU swing feedback u^F_GLU = G_GLU·F̃_GLU (§4.3; GH2010), added to q_GLU. */
double gluSwingFeedback(const ReflexControllerParameters& P, const ReflexLegSignals& x);
/** HFL swing feedback (G_HFL·{l̃_HFL − H_HFL}₊ − G_HAM,HFL·{l̃_HAM − H_HAM}₊) + k_Θ·(Θ_lto − Θ_d), Θ_d the stance
 *  HFL target (§4.3; GH2010 HFL swing law with k_lean), added to q_HFL. */
double hflSwingFeedback(const ReflexControllerParameters& P, const ReflexLegSignals& x, double Theta_lto_rad);

/** The SIMBICON hip target (§4.3; Yin et al. 2007, not in GH2010): θ_h = (θ_h0 + c_d·d) + c_v·v, with d the stance
 *  ankle → COM distance (m) and v the COM velocity (m/s); hip flexion, rad. */
double simbiconHipTarget(const ReflexControllerParameters& P, double d_m, double v_mps);

/** The stance-preparation PD terms (§4.3; not in GH2010): hip GLU {K·(θ_h − θ_target) + D·θ̇_h}₊ and HFL −{…}₋ toward the SIMBICON
 *  target (θ_h local, or global θ_h − Θ with `hip_target_global`), knee VAS {K·(θ_k − θ_k,target) + D·θ̇_k}₊. */
struct StancePreparationExcitations {
  double GLU = 0, HFL = 0, VAS = 0;
};
StancePreparationExcitations stancePreparationExcitations(const ReflexControllerParameters& P,
                                                          const ReflexLegSignals& x);

/** All swing excitations of one leg's role MTUs (§4.3): u = q, then TA and HAM by their laws; GLU and HFL get
 *  their swing feedback, or in stance preparation the PD terms, which replace the swing feedback (the
 *  `sp_replaces` option, the paper's equations) or add to it; VAS gets its knee PD in stance preparation. */
ReflexRoleValues swingExcitations(const ReflexControllerParameters& P, const ReflexRoleValues& q,
                                  const ReflexLegSignals& x, double Theta_lto_rad, bool stance_preparation);

// ---- §4, Figure 4: the per-leg phase machine ----

/** Swing-initiation entry, a sub-state of stance: d̃ > d̃_SI (the paper's addition), or the other leg touched down
 *  after this one (double stance; GH2010's only condition). */
bool entersSwingInitiation(const ReflexControllerParameters& P, double d_tilde, const ReflexLegState& me,
                           const ReflexLegState& other);
/** Stance-preparation entry, a sub-state of swing: d̃ < d̃_SP (the paper's addition; GH2010 has no such state). */
bool entersStancePreparation(const ReflexControllerParameters& P, double d_tilde);
/** One tick at time t of a leg's phase machine: stance ↔ swing follow the (delayed) contact (GH2010: heel or
 *  ball contact, 10 ms); lift-off holds the delayed Θ as Θ_lto (GH2010's θ_TO); in stance, swing initiation; in
 *  swing, stance preparation. `d_tilde` is the leg's undelayed d̃. */
void advanceLegPhase(const ReflexControllerParameters& P, ReflexLegState& me, const ReflexLegState& other,
                     bool contact, double d_tilde, double Theta_rad, double t);

// ---- Definitions: inline, because the laws run in every realization of the controller ----



inline double forceFeedback(double G, double F) { return G * F; }
inline double lengthFeedback(double G, double l, double H) { return G * positivePart(l - H); }
inline double pdSignal(double K, double D, double theta, double target, double rate) { return K * (theta - target) + D * rate; }

// ---- §4.2 stance ----

inline double solStanceExcitation(const ReflexControllerParameters& P, double p_SOL, const ReflexLegSignals& x) {
  return p_SOL + forceFeedback(P.G_SOL, x.F_SOL);
}

inline double taStanceExcitation(const ReflexControllerParameters& P, double p_TA, const ReflexLegSignals& x) {
  return p_TA + (lengthFeedback(P.G_TA, x.l_TA, P.H_TA) - forceFeedback(P.G_SOL_TA, x.F_SOL));
}

inline double gasStanceExcitation(const ReflexControllerParameters& P, double p_GAS, const ReflexLegSignals& x) {
  return p_GAS + forceFeedback(P.G_GAS, x.F_GAS);
}

inline double vasStanceExcitation(const ReflexControllerParameters& P, double p_VAS, const ReflexLegSignals& x) {
  double u = p_VAS + forceFeedback(P.G_VAS, x.F_VAS);
  if (x.knee_flexion_rate_rad_per_s < 0) u += P.k_theta * negativePart(x.knee_flexion_rad - P.theta_k_off_rad);
  return u;
}

inline TrunkPdExcitations trunkPdExcitations(const ReflexControllerParameters& P, double Theta, double ThetaRate) {
  auto pd = [&](const PdLaw& l) { return pdSignal(l.K_per_rad, l.D_s_per_rad, Theta, l.target_rad, ThetaRate); };
  TrunkPdExcitations t;
  t.HAM = positivePart(pd(P.trunk_HAM));
  t.GLU = positivePart(pd(P.trunk_GLU));
  t.HFL = -negativePart(pd(P.trunk_HFL));
  return t;
}

inline void applySwingInitiationOffsets(const ReflexRoleValues& s, ReflexRoleValues& u) {
  at(u, ReflexRole::VAS) -= at(s, ReflexRole::VAS);
  at(u, ReflexRole::RF) += at(s, ReflexRole::RF);
  at(u, ReflexRole::GLU) -= at(s, ReflexRole::GLU);
  at(u, ReflexRole::HFL) += at(s, ReflexRole::HFL);
}

inline bool isLeadLeg(const ReflexLegState& me, const ReflexLegState& other) {
  return !isStance(other.phase) || me.phase_start_time_s >= other.phase_start_time_s;
}

inline ReflexRoleValues stanceExcitations(const ReflexControllerParameters& P, const ReflexRoleValues& p,
                                   const ReflexRoleValues& s, const ReflexLegSignals& x, bool lead,
                                   bool swing_initiation) {
  ReflexRoleValues u = p;
  at(u, ReflexRole::SOL) = solStanceExcitation(P, at(p, ReflexRole::SOL), x);
  at(u, ReflexRole::TA) = taStanceExcitation(P, at(p, ReflexRole::TA), x);
  at(u, ReflexRole::GAS) = gasStanceExcitation(P, at(p, ReflexRole::GAS), x);
  at(u, ReflexRole::VAS) = vasStanceExcitation(P, at(p, ReflexRole::VAS), x);
  if (lead) {
    const TrunkPdExcitations t = trunkPdExcitations(P, x.Theta_rad, x.Theta_rate_rad_per_s);
    at(u, ReflexRole::HAM) += t.HAM;
    at(u, ReflexRole::GLU) += t.GLU;
    at(u, ReflexRole::HFL) += t.HFL;
  }
  if (swing_initiation) applySwingInitiationOffsets(s, u);
  return u;
}

// ---- §4.3 swing ----

inline double taSwingExcitation(const ReflexControllerParameters& P, double q_TA, const ReflexLegSignals& x) {
  return q_TA + lengthFeedback(P.G_TA_swing, x.l_TA, P.H_TA_swing);
}

inline double hamSwingExcitation(const ReflexControllerParameters& P, double q_HAM, const ReflexLegSignals& x) {
  return q_HAM + forceFeedback(P.G_HAM, x.F_HAM);
}

inline double gluSwingFeedback(const ReflexControllerParameters& P, const ReflexLegSignals& x) {
  return forceFeedback(P.G_GLU, x.F_GLU);
}

inline double hflSwingFeedback(const ReflexControllerParameters& P, const ReflexLegSignals& x, double Theta_lto) {
  return lengthFeedback(P.G_HFL, x.l_HFL, P.H_HFL) - lengthFeedback(P.G_HAM_HFL, x.l_HAM, P.H_HAM) +
         P.k_Theta * (Theta_lto - P.trunk_HFL.target_rad);
}

inline double simbiconHipTarget(const ReflexControllerParameters& P, double d, double v) {
  return P.theta_h0_rad + P.c_d * d + P.c_v * v;
}

inline StancePreparationExcitations stancePreparationExcitations(const ReflexControllerParameters& P,
                                                          const ReflexLegSignals& x) {
  double hip = x.hip_flexion_rad;
  double hipRate = x.hip_flexion_rate_rad_per_s;
  if (P.hip_target_global) hip -= x.Theta_rad, hipRate -= x.Theta_rate_rad_per_s;
  const double target = simbiconHipTarget(P, x.stance_ankle_com_distance_m, x.com_velocity_mps);
  StancePreparationExcitations e;
  e.GLU = positivePart(pdSignal(P.sp_GLU.K_per_rad, P.sp_GLU.D_s_per_rad, hip, target, hipRate));
  e.HFL = -negativePart(pdSignal(P.sp_HFL.K_per_rad, P.sp_HFL.D_s_per_rad, hip, target, hipRate));
  e.VAS = positivePart(pdSignal(P.sp_VAS.K_per_rad, P.sp_VAS.D_s_per_rad, x.knee_flexion_rad, P.sp_VAS.target_rad,
                                x.knee_flexion_rate_rad_per_s));
  return e;
}

inline ReflexRoleValues swingExcitations(const ReflexControllerParameters& P, const ReflexRoleValues& q,
                                  const ReflexLegSignals& x, double Theta_lto, bool stance_preparation) {
  ReflexRoleValues u = q;
  at(u, ReflexRole::TA) = taSwingExcitation(P, at(q, ReflexRole::TA), x);
  at(u, ReflexRole::HAM) = hamSwingExcitation(P, at(q, ReflexRole::HAM), x);
  const double glu = gluSwingFeedback(P, x);
  const double hfl = hflSwingFeedback(P, x, Theta_lto);
  if (!stance_preparation) {
    at(u, ReflexRole::GLU) += glu;
    at(u, ReflexRole::HFL) += hfl;
    return u;
  }
  const StancePreparationExcitations sp = stancePreparationExcitations(P, x);
  at(u, ReflexRole::GLU) += sp.GLU + (P.sp_replaces ? 0.0 : glu);
  at(u, ReflexRole::HFL) += sp.HFL + (P.sp_replaces ? 0.0 : hfl);
  at(u, ReflexRole::VAS) += sp.VAS;
  return u;
}

// ---- §4, Figure 4: phase machine ----

inline bool entersSwingInitiation(const ReflexControllerParameters& P, double d_tilde, const ReflexLegState& me,
                           const ReflexLegState& other) {
  return d_tilde > P.d_SI || (isStance(other.phase) && other.phase_start_time_s > me.phase_start_time_s);
}

inline bool entersStancePreparation(const ReflexControllerParameters& P, double d_tilde) { return d_tilde < P.d_SP; }

inline void advanceLegPhase(const ReflexControllerParameters& P, ReflexLegState& me, const ReflexLegState& other,
                     bool contact, double d_tilde, double Theta, double t) {
  if (isStance(me.phase)) {
    if (!contact) {
      me.phase = GaitPhase::Swing;
      me.phase_start_time_s = t;
      me.theta_lto_rad = Theta;
    } else if (me.phase == GaitPhase::Stance && entersSwingInitiation(P, d_tilde, me, other)) {
      me.phase = GaitPhase::SwingInitiation;
    }
  } else {
    if (contact) {
      me.phase = GaitPhase::Stance;
      me.phase_start_time_s = t;
    } else if (me.phase == GaitPhase::Swing && entersStancePreparation(P, d_tilde)) {
      me.phase = GaitPhase::StancePreparation;
    }
  }
}

}  // namespace bioloco
