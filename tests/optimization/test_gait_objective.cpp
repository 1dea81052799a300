// The optimizer's objective terms (docs/optimizer.md; GaitObjective.h) on hand-made summaries.
#include <gtest/gtest.h>

#include <cmath>

#include "bioloco/optimization/GaitObjective.h"

namespace bioloco {
namespace {

SimulationSummary walked() {
  SimulationSummary s;
  s.status = "ok";
  s.simulated_time_s = 10;
  s.mean_speed_mps = 1.35;
  s.metabolic_energy_J = 2000;
  s.basal_energy_J = 1208;
  s.limit_torque_squared_mean = 55;           // every soft limit
  s.sagittal_limit_torque_squared_mean = 40;  // the paper's J_L: the legs' sagittal hip, knee and ankle
  s.trunk_lean_mean_rad = 0.10;
  s.trunk_lean_squared_mean_rad2 = 0.0125;  // SD 0.05 rad around 0.10
  s.head_acceleration_squared_mean = 9.0;
  s.muscle_torque_squared_mean = 5000;
  s.activation_squared_mean = 0.8;
  return s;
}

TEST(GaitObjective, PaperTermsByHand) {
  GaitObjectiveWeights w;
  w.w_upright = 2;
  w.upright_target_rad = 0.05;
  w.w_head = 0.1;
  const GaitObjective obj(w, 80, 10);
  const GaitObjectiveTerms t = obj.evaluate(walked());
  EXPECT_NEAR(t.speed, 100 * 0.1 * 0.1 * 10, 1e-12);                     // w_speed (v − v*)² T
  EXPECT_EQ(t.fall, 0);
  EXPECT_NEAR(t.J_M_W, (2000 + 1208) / 10.0, 1e-12);                    // J_M = Ḃ + E/T
  EXPECT_NEAR(t.effort, 0.004 / 80 * (100 * 320.8 + 0.5 * 40), 1e-12);  // w_e (w_M J_M + w_L J_L)
  // mean (Θ − Θ*)² = E[Θ²] − 2Θ*E[Θ] + Θ*² = 0.0125 − 0.01 + 0.0025 = 0.005.
  EXPECT_NEAR(t.upright, 2 * 0.005 * 10, 1e-12);
  EXPECT_NEAR(t.head, 0.1 * 9.0 * 10, 1e-12);
  EXPECT_NEAR(t.cost, t.speed + t.effort + t.upright + t.head, 1e-12);
}

TEST(GaitObjective, TheThreeDTermsAreZeroWithinTheirTolerances) {
  GaitObjectiveWeights w;
  w.w_heading = 100;
  w.heading_tolerance_rad = 0.1;
  w.w_lateral = 50;
  w.lateral_tolerance_m = 0.25;
  const GaitObjective obj(w, 70, 10);
  SimulationSummary s = walked();
  s.heading_squared_mean_rad2 = 0.005;  // RMS 0.07 rad: within 0.1
  s.lateral_drift_max_m = 0.2;
  GaitObjectiveTerms t = obj.evaluate(s);
  EXPECT_EQ(t.heading, 0.0);
  EXPECT_EQ(t.lateral, 0.0);
  s.heading_squared_mean_rad2 = 0.04;   // RMS 0.2 rad
  s.lateral_drift_max_m = 0.75;
  t = obj.evaluate(s);
  EXPECT_NEAR(t.heading, 100 * (0.04 - 0.01) * 10, 1e-12);  // w (mean ψ² − ψ_tol²) T
  EXPECT_NEAR(t.lateral, 50 * 0.5 * 0.5, 1e-12);            // w (Δz − z_tol)²
  EXPECT_NEAR(t.cost, t.speed + t.effort + t.heading + t.lateral, 1e-12);
}

TEST(GaitObjective, ServoTorquesEnterTheEffortAsThePapersJR) {
  SimulationSummary s = walked();
  const GaitObjective obj(GaitObjectiveWeights{}, 80, 10);
  const double without = obj.evaluate(s).effort;
  s.servo_torque_squared_mean = 250;  // N²·m²
  const GaitObjectiveTerms t = obj.evaluate(s);
  EXPECT_EQ(t.J_R_N2m2, 250);
  // w_e (w_M J_M + w_R J_R + w_L J_L) with w_R = 1: the servo term adds 0.004/80 · 250 = 0.0125.
  EXPECT_NEAR(t.effort - without, 0.004 / 80 * 250, 1e-12);
  EXPECT_NEAR(t.effort, 0.004 / 80 * (100 * 320.8 + 250 + 0.5 * 40), 1e-12);
}

TEST(GaitObjective, FallChargesTheLostTime) {
  SimulationSummary s = walked();
  s.status = "fell";
  s.fell = true;
  s.fall_time_s = 3;
  s.simulated_time_s = 3;
  const GaitObjective obj(GaitObjectiveWeights{}, 80, 10);
  EXPECT_NEAR(obj.evaluate(s).fall, 200 * 7, 1e-12);
}

TEST(GaitObjective, EffortAlternativesOfThePaper) {
  GaitObjectiveWeights w;
  w.effort_model = GaitObjectiveWeights::EffortModel::SquaredTorque;
  w.w_M = 5;
  EXPECT_NEAR(GaitObjective(w, 80, 10).evaluate(walked()).effort, 0.004 / 80 * (5 * 5000 + 0.5 * 40), 1e-12);
  w.effort_model = GaitObjectiveWeights::EffortModel::SquaredActivation;
  w.w_M = 60000;
  EXPECT_NEAR(GaitObjective(w, 80, 10).evaluate(walked()).effort, 0.004 / 80 * (60000 * 0.8 + 0.5 * 40), 1e-12);
}

TEST(GaitObjective, UnstableRunGetsTheFailureCost) {
  SimulationSummary s = walked();
  s.status = "unstable";
  GaitObjectiveWeights w;
  w.failure_cost = 1e6;
  const auto t = GaitObjective(w, 80, 10).evaluate(s);
  EXPECT_TRUE(t.failed);
  EXPECT_EQ(t.cost, 1e6);
}

}  // namespace
}  // namespace bioloco
