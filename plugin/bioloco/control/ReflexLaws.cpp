#include "bioloco/control/ReflexLaws.h"

namespace bioloco {

using R = ReflexRole;

double forceFeedback(double G, double F) { return G * F; }
double lengthFeedback(double G, double l, double H) { return G * positivePart(l - H); }
double pdSignal(double K, double D, double theta, double target, double rate) { return K * (theta - target) + D * rate; }

// ---- §4.2 stance ----

double solStanceExcitation(const ReflexControllerParameters& P, double p_SOL, const ReflexLegSignals& x) {
  return p_SOL + forceFeedback(P.G_SOL, x.F_SOL);
}

double taStanceExcitation(const ReflexControllerParameters& P, double p_TA, const ReflexLegSignals& x) {
  return p_TA + (lengthFeedback(P.G_TA, x.l_TA, P.H_TA) - forceFeedback(P.G_SOL_TA, x.F_SOL));
}

double gasStanceExcitation(const ReflexControllerParameters& P, double p_GAS, const ReflexLegSignals& x) {
  return p_GAS + forceFeedback(P.G_GAS, x.F_GAS);
}

double vasStanceExcitation(const ReflexControllerParameters& P, double p_VAS, const ReflexLegSignals& x) {
  double u = p_VAS + forceFeedback(P.G_VAS, x.F_VAS);
  if (x.knee_flexion_rate_rad_per_s < 0) u += P.k_theta * negativePart(x.knee_flexion_rad - P.theta_k_off_rad);
  return u;
}

TrunkPdExcitations trunkPdExcitations(const ReflexControllerParameters& P, double Theta, double ThetaRate) {
  auto pd = [&](const PdLaw& l) { return pdSignal(l.K_per_rad, l.D_s_per_rad, Theta, l.target_rad, ThetaRate); };
  TrunkPdExcitations t;
  t.HAM = positivePart(pd(P.trunk_HAM));
  t.GLU = positivePart(pd(P.trunk_GLU));
  t.HFL = -negativePart(pd(P.trunk_HFL));
  return t;
}

void applySwingInitiationOffsets(const ReflexRoleValues& s, ReflexRoleValues& u) {
  at(u, R::VAS) -= at(s, R::VAS);
  at(u, R::RF) += at(s, R::RF);
  at(u, R::GLU) -= at(s, R::GLU);
  at(u, R::HFL) += at(s, R::HFL);
}

bool isLeadLeg(const ReflexLegState& me, const ReflexLegState& other) {
  return !isStance(other.phase) || me.phase_start_time_s >= other.phase_start_time_s;
}

ReflexRoleValues stanceExcitations(const ReflexControllerParameters& P, const ReflexRoleValues& p,
                                   const ReflexRoleValues& s, const ReflexLegSignals& x, bool lead,
                                   bool swing_initiation) {
  ReflexRoleValues u = p;
  at(u, R::SOL) = solStanceExcitation(P, at(p, R::SOL), x);
  at(u, R::TA) = taStanceExcitation(P, at(p, R::TA), x);
  at(u, R::GAS) = gasStanceExcitation(P, at(p, R::GAS), x);
  at(u, R::VAS) = vasStanceExcitation(P, at(p, R::VAS), x);
  if (lead) {
    const TrunkPdExcitations t = trunkPdExcitations(P, x.Theta_rad, x.Theta_rate_rad_per_s);
    at(u, R::HAM) += t.HAM;
    at(u, R::GLU) += t.GLU;
    at(u, R::HFL) += t.HFL;
  }
  if (swing_initiation) applySwingInitiationOffsets(s, u);
  return u;
}

// ---- §4.3 swing ----

double taSwingExcitation(const ReflexControllerParameters& P, double q_TA, const ReflexLegSignals& x) {
  return q_TA + lengthFeedback(P.G_TA_swing, x.l_TA, P.H_TA_swing);
}

double hamSwingExcitation(const ReflexControllerParameters& P, double q_HAM, const ReflexLegSignals& x) {
  return q_HAM + forceFeedback(P.G_HAM, x.F_HAM);
}

double gluSwingFeedback(const ReflexControllerParameters& P, const ReflexLegSignals& x) {
  return forceFeedback(P.G_GLU, x.F_GLU);
}

double hflSwingFeedback(const ReflexControllerParameters& P, const ReflexLegSignals& x, double Theta_lto) {
  return lengthFeedback(P.G_HFL, x.l_HFL, P.H_HFL) - lengthFeedback(P.G_HAM_HFL, x.l_HAM, P.H_HAM) +
         P.k_Theta * (Theta_lto - P.trunk_HFL.target_rad);
}

double simbiconHipTarget(const ReflexControllerParameters& P, double d, double v) {
  return P.theta_h0_rad + P.c_d * d + P.c_v * v;
}

StancePreparationExcitations stancePreparationExcitations(const ReflexControllerParameters& P,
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

ReflexRoleValues swingExcitations(const ReflexControllerParameters& P, const ReflexRoleValues& q,
                                  const ReflexLegSignals& x, double Theta_lto, bool stance_preparation) {
  ReflexRoleValues u = q;
  at(u, R::TA) = taSwingExcitation(P, at(q, R::TA), x);
  at(u, R::HAM) = hamSwingExcitation(P, at(q, R::HAM), x);
  const double glu = gluSwingFeedback(P, x);
  const double hfl = hflSwingFeedback(P, x, Theta_lto);
  if (!stance_preparation) {
    at(u, R::GLU) += glu;
    at(u, R::HFL) += hfl;
    return u;
  }
  const StancePreparationExcitations sp = stancePreparationExcitations(P, x);
  at(u, R::GLU) += sp.GLU + (P.sp_replaces ? 0.0 : glu);
  at(u, R::HFL) += sp.HFL + (P.sp_replaces ? 0.0 : hfl);
  at(u, R::VAS) += sp.VAS;
  return u;
}

// ---- §4, Figure 4: phase machine ----

bool entersSwingInitiation(const ReflexControllerParameters& P, double d_tilde, const ReflexLegState& me,
                           const ReflexLegState& other) {
  return d_tilde > P.d_SI || (isStance(other.phase) && other.phase_start_time_s > me.phase_start_time_s);
}

bool entersStancePreparation(const ReflexControllerParameters& P, double d_tilde) { return d_tilde < P.d_SP; }

void advanceLegPhase(const ReflexControllerParameters& P, ReflexLegState& me, const ReflexLegState& other,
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
