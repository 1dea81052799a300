// The reflex laws of Wang et al. 2012 §4 (control/ReflexLaws.h), each on its own, against values computed by
// hand (the computation is in each test's comment). Excitations are not clamped here (the MTUs do that).
//   ./build/tests/bioloco_tests --gtest_filter='ReflexLaws.*'
#include "bioloco/control/ReflexLaws.h"
#include "bioloco/core/Units.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bioloco {
namespace {

using R = ReflexRole;
constexpr double kDeg = kRadPerDeg;
constexpr double kTol = 1e-15;  // a few ulp of the hand values (decimal inputs are not exact in binary)

ReflexLegState leg(GaitPhase phase, double start_s) {
  ReflexLegState s;
  s.phase = phase;
  s.phase_start_time_s = start_s;
  return s;
}

ReflexRoleValues all(double v) {
  ReflexRoleValues a;
  a.fill(v);
  return a;
}

// ---- §4.1 mappings ----

TEST(ReflexLaws, FeedbackMappings) {
  // u^F = G·F̃ = 1.2·0.5 = 0.6; u^L = G·{l̃ − H}₊ = 2·(0.8 − 0.7) = 0.2, and 0 below H;
  // PD = K·(θ − θ_t) + D·θ̇ = 2·(0.3 − 0.1) + 0.5·(−0.2) = 0.4 − 0.1 = 0.3.
  EXPECT_NEAR(forceFeedback(1.2, 0.5), 0.6, kTol);
  EXPECT_NEAR(lengthFeedback(2.0, 0.8, 0.7), 0.2, kTol);
  EXPECT_EQ(lengthFeedback(2.0, 0.6, 0.7), 0.0);
  EXPECT_NEAR(pdSignal(2.0, 0.5, 0.3, 0.1, -0.2), 0.3, kTol);
  EXPECT_EQ(positivePart(-0.3), 0.0);
  EXPECT_EQ(positivePart(0.3), 0.3);
  EXPECT_EQ(negativePart(0.3), 0.0);
  EXPECT_EQ(negativePart(-0.3), -0.3);
}

// ---- §4.2 stance laws ----

TEST(ReflexLaws, SolStanceIsPreStimulationPlusForceFeedback) {
  // u = p + G_SOL·F̃_SOL = 0.01 + 1.2·0.5 = 0.61.
  ReflexControllerParameters P;
  P.G_SOL = 1.2;
  ReflexLegSignals x;
  x.F_SOL = 0.5;
  EXPECT_NEAR(solStanceExcitation(P, 0.01, x), 0.61, kTol);
}

TEST(ReflexLaws, TaStanceLengthFeedbackAboveItsOffsetMinusSolInhibition) {
  // G_TA = 1.1, H_TA = 0.72, G_SOL,TA = 0.4, F̃_SOL = 0.1, p = 0.01.
  // l̃ = 0.60 < H: u = 0.01 + (0 − 0.4·0.1) = −0.03 (inhibition only).
  // l̃ = 0.92 > H: u = 0.01 + (1.1·0.20 − 0.04) = 0.01 + 0.18 = 0.19.
  ReflexControllerParameters P;
  P.G_TA = 1.1, P.H_TA = 0.72, P.G_SOL_TA = 0.4;
  ReflexLegSignals x;
  x.F_SOL = 0.1;
  x.l_TA = 0.60;
  EXPECT_NEAR(taStanceExcitation(P, 0.01, x), -0.03, kTol);
  x.l_TA = 0.92;
  EXPECT_NEAR(taStanceExcitation(P, 0.01, x), 0.19, kTol);
}

TEST(ReflexLaws, GasStanceIsPreStimulationPlusForceFeedback) {
  // u = 0.01 + 1.1·0.4 = 0.45.
  ReflexControllerParameters P;
  P.G_GAS = 1.1;
  ReflexLegSignals x;
  x.F_GAS = 0.4;
  EXPECT_NEAR(gasStanceExcitation(P, 0.01, x), 0.45, kTol);
}

TEST(ReflexLaws, VasInhibitionOnlyWhileExtendingAndBelowTheOffset) {
  // p = 0.08, G_VAS = 1.2, F̃ = 0.5: 0.08 + 0.6 = 0.68. k_θ = 2, θ_k^off = 10°.
  // Knee at 5°, extending (θ̇_k = −1): + 2·{5° − 10°}₋ = −2·5·π/180 = −0.17453292519943295 → 0.50546707480056705.
  // Same knee, flexing (θ̇_k = +1): no inhibition, 0.68. Extending at 20° (above the offset): {10°}₋ = 0, 0.68.
  ReflexControllerParameters P;
  P.G_VAS = 1.2, P.k_theta = 2, P.theta_k_off_rad = 10 * kDeg;
  ReflexLegSignals x;
  x.F_VAS = 0.5;
  x.knee_flexion_rad = 5 * kDeg;
  x.knee_flexion_rate_rad_per_s = -1;
  EXPECT_NEAR(vasStanceExcitation(P, 0.08, x), 0.68 - 10 * kDeg, kTol);
  EXPECT_NEAR(vasStanceExcitation(P, 0.08, x), 0.50546707480056705, 1e-15);
  x.knee_flexion_rate_rad_per_s = 1;
  EXPECT_NEAR(vasStanceExcitation(P, 0.08, x), 0.68, kTol);
  x.knee_flexion_rad = 20 * kDeg;
  x.knee_flexion_rate_rad_per_s = -1;
  EXPECT_NEAR(vasStanceExcitation(P, 0.08, x), 0.68, kTol);
}

ReflexControllerParameters trunkPd() {
  // Distinct laws so that each muscle is seen to use its own: K = 1, 2, 3 /rad, D = 0.5 s/rad, targets 0.
  ReflexControllerParameters P;
  P.trunk_HAM = {1, 0.5, 0};
  P.trunk_GLU = {2, 0.5, 0};
  P.trunk_HFL = {3, 0.5, 0};
  return P;
}

TEST(ReflexLaws, TrunkPdForwardLeanDrivesHamAndGluOnly) {
  // Θ = 0.1, Θ̇ = 0.2: PD_HAM = 1·0.1 + 0.5·0.2 = 0.2, PD_GLU = 0.2 + 0.1 = 0.3, PD_HFL = 0.3 + 0.1 = 0.4.
  // HAM, GLU take the positive part (0.2, 0.3); HFL the negated negative part, −{0.4}₋ = 0.
  const TrunkPdExcitations t = trunkPdExcitations(trunkPd(), 0.1, 0.2);
  EXPECT_NEAR(t.HAM, 0.2, kTol);
  EXPECT_NEAR(t.GLU, 0.3, kTol);
  EXPECT_EQ(t.HFL, 0.0);
}

TEST(ReflexLaws, TrunkPdBackwardLeanDrivesHflOnly) {
  // Θ = −0.1, Θ̇ = −0.2: PD = −0.2, −0.3, −0.4 → HAM {−0.2}₊ = 0, GLU 0, HFL −{−0.4}₋ = +0.4.
  const TrunkPdExcitations t = trunkPdExcitations(trunkPd(), -0.1, -0.2);
  EXPECT_EQ(t.HAM, 0.0);
  EXPECT_EQ(t.GLU, 0.0);
  EXPECT_NEAR(t.HFL, 0.4, kTol);
}

TEST(ReflexLaws, TrunkPdTargetIsTheLawsOwn) {
  // GH2010 values: K = 1.91, D = 0.2, target 6°; Θ = 10°, Θ̇ = 0: 1.91·4·π/180 = 0.13334315485236676.
  ReflexControllerParameters P;
  P.trunk_HAM = P.trunk_GLU = P.trunk_HFL = {1.91, 0.2, 6 * kDeg};
  EXPECT_NEAR(trunkPdExcitations(P, 10 * kDeg, 0).HAM, 0.13334315485236676, 1e-15);
}

TEST(ReflexLaws, NonLeadStanceLegHasNoTrunkPd) {
  // With p = 0.05 everywhere and zero signals, only the trunk PD changes HAM, GLU, HFL: lead leg, forward lean
  // (Θ = 0.1, Θ̇ = 0.2) → HAM 0.05 + 0.2, GLU 0.05 + 0.3, HFL 0.05; backward → HFL 0.05 + 0.4;
  // not the lead leg → all three stay at p = 0.05, for either lean.
  const ReflexControllerParameters P = trunkPd();
  ReflexLegSignals x;
  x.Theta_rad = 0.1, x.Theta_rate_rad_per_s = 0.2;
  ReflexRoleValues u = stanceExcitations(P, all(0.05), all(0), x, /*lead=*/true, false);
  EXPECT_NEAR(at(u, R::HAM), 0.25, kTol);
  EXPECT_NEAR(at(u, R::GLU), 0.35, kTol);
  EXPECT_EQ(at(u, R::HFL), 0.05);
  u = stanceExcitations(P, all(0.05), all(0), x, /*lead=*/false, false);
  EXPECT_EQ(at(u, R::HAM), 0.05);
  EXPECT_EQ(at(u, R::GLU), 0.05);
  EXPECT_EQ(at(u, R::HFL), 0.05);
  x.Theta_rad = -0.1, x.Theta_rate_rad_per_s = -0.2;
  u = stanceExcitations(P, all(0.05), all(0), x, true, false);
  EXPECT_NEAR(at(u, R::HFL), 0.45, kTol);
  EXPECT_EQ(at(u, R::HAM), 0.05);
  u = stanceExcitations(P, all(0.05), all(0), x, false, false);
  EXPECT_EQ(at(u, R::HFL), 0.05);
}

TEST(ReflexLaws, SwingInitiationOffsetsSubtractFromVasGluAndAddToRfHfl) {
  // u = 0.5 everywhere; s = VAS 0.1, RF 0.2, GLU 0.25, HFL 0.3 (others 0.9, unused):
  // VAS 0.5 − 0.1 = 0.4, RF 0.5 + 0.2 = 0.7, GLU 0.5 − 0.25 = 0.25, HFL 0.5 + 0.3 = 0.8; SOL, TA, GAS, HAM 0.5.
  ReflexRoleValues s = all(0.9);
  at(s, R::VAS) = 0.1, at(s, R::RF) = 0.2, at(s, R::GLU) = 0.25, at(s, R::HFL) = 0.3;
  ReflexRoleValues u = all(0.5);
  applySwingInitiationOffsets(s, u);
  EXPECT_NEAR(at(u, R::VAS), 0.4, kTol);
  EXPECT_NEAR(at(u, R::RF), 0.7, kTol);
  EXPECT_NEAR(at(u, R::GLU), 0.25, kTol);
  EXPECT_NEAR(at(u, R::HFL), 0.8, kTol);
  for (R r : {R::SOL, R::TA, R::GAS, R::HAM}) EXPECT_EQ(at(u, r), 0.5) << toString(r);
  // Through the stance laws: only in swing initiation.
  ReflexControllerParameters P;
  const ReflexLegSignals x;
  EXPECT_EQ(at(stanceExcitations(P, all(0.5), s, x, false, false), R::GLU), 0.5);
  EXPECT_NEAR(at(stanceExcitations(P, all(0.5), s, x, false, true), R::GLU), 0.25, kTol);
}

TEST(ReflexLaws, StanceExcitationsCombineTheLawsOfEachRole) {
  // Each role by its own law: SOL 0.01 + 1.2·0.5 = 0.61, GAS 0.01 + 1.1·0.4 = 0.45, TA 0.01 + (0 − 0.4·0.5)
  // = −0.19, VAS 0.08 + 1.2·0.5 = 0.68 (knee not extending), RF p_RF = 0.01.
  ReflexControllerParameters P;
  P.G_SOL = 1.2, P.G_GAS = 1.1, P.G_TA = 1.1, P.H_TA = 0.72, P.G_SOL_TA = 0.4, P.G_VAS = 1.2, P.k_theta = 2;
  ReflexRoleValues p = all(0.01);
  at(p, R::VAS) = 0.08;
  ReflexLegSignals x;
  x.F_SOL = 0.5, x.F_GAS = 0.4, x.l_TA = 0.5, x.F_VAS = 0.5;
  const ReflexRoleValues u = stanceExcitations(P, p, all(0), x, false, false);
  EXPECT_NEAR(at(u, R::SOL), 0.61, kTol);
  EXPECT_NEAR(at(u, R::GAS), 0.45, kTol);
  EXPECT_NEAR(at(u, R::TA), -0.19, kTol);
  EXPECT_NEAR(at(u, R::VAS), 0.68, kTol);
  EXPECT_EQ(at(u, R::RF), 0.01);
}

TEST(ReflexLaws, LeadLegChoice) {
  // The other leg in swing: this stance leg leads, whenever it touched down.
  EXPECT_TRUE(isLeadLeg(leg(GaitPhase::Stance, 0.5), leg(GaitPhase::Swing, 0.9)));
  EXPECT_TRUE(isLeadLeg(leg(GaitPhase::SwingInitiation, 0.5), leg(GaitPhase::StancePreparation, 0.9)));
  // Both in stance: the later touchdown leads; the earlier one (now trailing) does not.
  EXPECT_TRUE(isLeadLeg(leg(GaitPhase::Stance, 1.2), leg(GaitPhase::SwingInitiation, 0.7)));
  EXPECT_FALSE(isLeadLeg(leg(GaitPhase::SwingInitiation, 0.7), leg(GaitPhase::Stance, 1.2)));
  // Simultaneous touchdown: both lead (>=).
  EXPECT_TRUE(isLeadLeg(leg(GaitPhase::Stance, 1.0), leg(GaitPhase::Stance, 1.0)));
}

// ---- §4.3 swing laws ----

TEST(ReflexLaws, SwingTaAndHamLaws) {
  // TA: q + G·{l̃ − H}₊ = 0.01 + 1.1·(0.82 − 0.72) = 0.01 + 0.11 = 0.12; at l̃ = 0.7 < H: 0.01 (no SOL term).
  // HAM: q + G_HAM·F̃ = 0.01 + 0.65·0.4 = 0.27.
  ReflexControllerParameters P;
  P.G_TA_swing = 1.1, P.H_TA_swing = 0.72, P.G_HAM = 0.65;
  P.G_TA = 99, P.H_TA = 0, P.G_SOL_TA = 99;  // the stance TA gains play no part in swing
  ReflexLegSignals x;
  x.l_TA = 0.82, x.F_HAM = 0.4, x.F_SOL = 1;
  EXPECT_NEAR(taSwingExcitation(P, 0.01, x), 0.12, kTol);
  x.l_TA = 0.7;
  EXPECT_EQ(taSwingExcitation(P, 0.01, x), 0.01);
  EXPECT_NEAR(hamSwingExcitation(P, 0.01, x), 0.27, kTol);
}

TEST(ReflexLaws, SwingGluForceFeedback) {
  // G_GLU·F̃_GLU = 0.5·0.3 = 0.15.
  ReflexControllerParameters P;
  P.G_GLU = 0.5;
  ReflexLegSignals x;
  x.F_GLU = 0.3;
  EXPECT_NEAR(gluSwingFeedback(P, x), 0.15, kTol);
}

TEST(ReflexLaws, SwingHflLengthFeedbackMinusHamLengthPlusLeanAtLiftOff) {
  // G_HFL·{0.75 − 0.65}₊ = 0.5·0.1 = 0.05; G_HAM,HFL·{0.90 − 0.85}₊ = 4·0.05 = 0.2;
  // k_Θ·(Θ_lto − Θ_d) = 1.146·(0.2 − 0.1) = 0.1146; total 0.05 − 0.2 + 0.1146 = −0.0354.
  // HAM below its offset (0.80): no suppression, 0.05 + 0.1146 = 0.1646.
  ReflexControllerParameters P;
  P.G_HFL = 0.5, P.H_HFL = 0.65, P.G_HAM_HFL = 4, P.H_HAM = 0.85, P.k_Theta = 1.146;
  P.trunk_HFL.target_rad = 0.1;  // Θ_d
  ReflexLegSignals x;
  x.l_HFL = 0.75, x.l_HAM = 0.90;
  EXPECT_NEAR(hflSwingFeedback(P, x, 0.2), -0.0354, 1e-15);
  x.l_HAM = 0.80;
  EXPECT_NEAR(hflSwingFeedback(P, x, 0.2), 0.1646, 1e-15);
}

TEST(ReflexLaws, SimbiconHipTarget) {
  // θ_h = θ_h0 + c_d·d + c_v·v = 25° + 0.5·0.1 + 0.2·1.3 = 0.43633231299858238 + 0.05 + 0.26 = 0.74633231299858238.
  ReflexControllerParameters P;
  P.theta_h0_rad = 25 * kDeg, P.c_d = 0.5, P.c_v = 0.2;
  EXPECT_NEAR(simbiconHipTarget(P, 0.1, 1.3), 0.74633231299858238, 1e-15);
  EXPECT_NEAR(simbiconHipTarget(P, 0, 0), 25 * kDeg, kTol);
}

ReflexControllerParameters stancePreparation() {
  // Hip target θ_h0 = 0.5 (c_d = c_v = 0); GLU K = 2, D = 0.1; HFL K = 3, D = 0.2; VAS K = 1, D = 0, θ_k 0.1.
  ReflexControllerParameters P;
  P.theta_h0_rad = 0.5;
  P.sp_GLU = {2, 0.1, 0};
  P.sp_HFL = {3, 0.2, 0};
  P.sp_VAS = {1, 0, 0.1};
  return P;
}

TEST(ReflexLaws, StancePreparationHipPdTowardTheSimbiconTargetAndKneePd) {
  // Hip 0.6 (past the target): GLU {2·0.1}₊ = 0.2, HFL −{3·0.1}₋ = 0. Hip 0.4: GLU 0, HFL −{3·(−0.1)}₋ = 0.3.
  // Hip 0.5 moving at 1 rad/s: GLU 0.1·1 = 0.1, HFL 0. Knee 0.3: VAS {1·0.2}₊ = 0.2; knee 0.05: 0.
  const ReflexControllerParameters P = stancePreparation();
  ReflexLegSignals x;
  x.hip_flexion_rad = 0.6, x.knee_flexion_rad = 0.3;
  StancePreparationExcitations e = stancePreparationExcitations(P, x);
  EXPECT_NEAR(e.GLU, 0.2, kTol);
  EXPECT_EQ(e.HFL, 0.0);
  EXPECT_NEAR(e.VAS, 0.2, kTol);
  x.hip_flexion_rad = 0.4, x.knee_flexion_rad = 0.05;
  e = stancePreparationExcitations(P, x);
  EXPECT_EQ(e.GLU, 0.0);
  EXPECT_NEAR(e.HFL, 0.3, kTol);
  EXPECT_EQ(e.VAS, 0.0);
  x.hip_flexion_rad = 0.5, x.hip_flexion_rate_rad_per_s = 1;
  EXPECT_NEAR(stancePreparationExcitations(P, x).GLU, 0.1, kTol);
}

TEST(ReflexLaws, StancePreparationGlobalHipTargetSubtractsTheTrunkLean) {
  // Global frame: θ = hip − Θ = 0.6 − 0.1 = 0.5 = target → GLU 0, HFL 0 (local frame: GLU 0.2).
  ReflexControllerParameters P = stancePreparation();
  ReflexLegSignals x;
  x.hip_flexion_rad = 0.6, x.Theta_rad = 0.1;
  EXPECT_NEAR(stancePreparationExcitations(P, x).GLU, 0.2, kTol);
  P.hip_target_global = true;
  EXPECT_EQ(stancePreparationExcitations(P, x).GLU, 0.0);
  EXPECT_EQ(stancePreparationExcitations(P, x).HFL, 0.0);
}

TEST(ReflexLaws, StancePreparationReplacesOrAddsToTheSwingLaws) {
  // q = 0.01; swing GLU feedback 0.5·0.3 = 0.15; SP GLU 0.2 (hip 0.6), VAS 0.2 (knee 0.3).
  // Swing: GLU 0.01 + 0.15 = 0.16, VAS 0.01. SP replacing: GLU 0.01 + 0.2 = 0.21, VAS 0.21.
  // SP adding: GLU 0.01 + (0.2 + 0.15) = 0.36.
  ReflexControllerParameters P = stancePreparation();
  P.G_GLU = 0.5;
  ReflexLegSignals x;
  x.F_GLU = 0.3, x.hip_flexion_rad = 0.6, x.knee_flexion_rad = 0.3;
  EXPECT_NEAR(at(swingExcitations(P, all(0.01), x, 0, false), R::GLU), 0.16, kTol);
  EXPECT_EQ(at(swingExcitations(P, all(0.01), x, 0, false), R::VAS), 0.01);
  P.sp_replaces = true;
  EXPECT_NEAR(at(swingExcitations(P, all(0.01), x, 0, true), R::GLU), 0.21, kTol);
  EXPECT_NEAR(at(swingExcitations(P, all(0.01), x, 0, true), R::VAS), 0.21, kTol);
  P.sp_replaces = false;
  EXPECT_NEAR(at(swingExcitations(P, all(0.01), x, 0, true), R::GLU), 0.36, kTol);
}

// ---- §4, Figure 4: phase machine ----

TEST(ReflexLaws, SwingInitiationEntryByDistanceOrTheOtherLegsTouchdown) {
  // d̃_SI = 0.2. Other leg in swing: d̃ = 0.25 > 0.2 enters, d̃ = 0.15 does not.
  // Double stance (the other leg touched down at 1.2 s, after this leg's 0.5 s): enters even at d̃ = 0.15;
  // the other leg's stance began earlier (0.3 s): it does not.
  ReflexControllerParameters P;
  P.d_SI = 0.2;
  const ReflexLegState me = leg(GaitPhase::Stance, 0.5);
  EXPECT_TRUE(entersSwingInitiation(P, 0.25, me, leg(GaitPhase::Swing, 0.1)));
  EXPECT_FALSE(entersSwingInitiation(P, 0.15, me, leg(GaitPhase::Swing, 0.1)));
  EXPECT_TRUE(entersSwingInitiation(P, 0.15, me, leg(GaitPhase::Stance, 1.2)));
  EXPECT_FALSE(entersSwingInitiation(P, 0.15, me, leg(GaitPhase::Stance, 0.3)));
  // The phase machine: stance with contact → swing initiation; it stays there until lift-off.
  ReflexLegState s = me;
  advanceLegPhase(P, s, leg(GaitPhase::Stance, 1.2), true, 0.0, 0.07, 1.3);
  EXPECT_EQ(s.phase, GaitPhase::SwingInitiation);
  EXPECT_EQ(s.phase_start_time_s, 0.5);  // still the same stance
  advanceLegPhase(P, s, leg(GaitPhase::Swing, 1.4), true, 0.0, 0.07, 1.35);
  EXPECT_EQ(s.phase, GaitPhase::SwingInitiation);
}

TEST(ReflexLaws, LiftOffStartsSwingAndHoldsTheTrunkLean) {
  // Contact lost at t = 1.4 s with Θ = 0.07: swing from 1.4 s, Θ_lto = 0.07.
  ReflexControllerParameters P;
  ReflexLegState s = leg(GaitPhase::SwingInitiation, 0.5);
  advanceLegPhase(P, s, leg(GaitPhase::Stance, 1.2), false, 0.3, 0.07, 1.4);
  EXPECT_EQ(s.phase, GaitPhase::Swing);
  EXPECT_EQ(s.phase_start_time_s, 1.4);
  EXPECT_EQ(s.theta_lto_rad, 0.07);
}

TEST(ReflexLaws, StancePreparationEntryAndTouchdown) {
  // d̃_SP = −0.1: d̃ = −0.2 < −0.1 enters, −0.05 does not; touchdown (contact) starts stance at t.
  ReflexControllerParameters P;
  P.d_SP = -0.1;
  EXPECT_TRUE(entersStancePreparation(P, -0.2));
  EXPECT_FALSE(entersStancePreparation(P, -0.05));
  ReflexLegState s = leg(GaitPhase::Swing, 1.4);
  advanceLegPhase(P, s, leg(GaitPhase::Stance, 1.2), false, -0.05, 0, 1.5);
  EXPECT_EQ(s.phase, GaitPhase::Swing);
  advanceLegPhase(P, s, leg(GaitPhase::Stance, 1.2), false, -0.2, 0, 1.6);
  EXPECT_EQ(s.phase, GaitPhase::StancePreparation);
  EXPECT_EQ(s.phase_start_time_s, 1.4);
  advanceLegPhase(P, s, leg(GaitPhase::Stance, 1.2), true, -0.2, 0, 1.7);
  EXPECT_EQ(s.phase, GaitPhase::Stance);
  EXPECT_EQ(s.phase_start_time_s, 1.7);
}

}  // namespace
}  // namespace bioloco
