// Metabolic rates against hand-computed values (paper §5.1 with Bhargava 2004 forms; docs/muscle_model.md).
#include <gtest/gtest.h>

#include <cmath>

#include "bioloco/muscle/MetabolicEnergyModel.h"

namespace bioloco {
namespace {

TEST(MetabolicEnergy, BhargavaFunctionAnchors) {
  const MetabolicEnergyModel m;
  EXPECT_NEAR(m.activationHeatPerKg(1.0, 0.5), 0.5 * 40 + 0.5 * 133, 1e-12);  // 86.5 W/kg
  EXPECT_NEAR(m.maintenanceHeatPerKg(1.0, 0.5), 0.5 * 74 + 0.5 * 111, 1e-12);  // 92.5 W/kg
  // f_A(0.01) = 20 sin(0.005π) + 66.5 (1 − cos(0.005π)) = 0.31416 + 0.00820 = 0.3224 W/kg.
  EXPECT_NEAR(m.activationHeatPerKg(0.01, 0.5), 0.3224, 1e-4);
  EXPECT_DOUBLE_EQ(MetabolicEnergyModel::lengthFactor(1.0), 1.0);
  EXPECT_DOUBLE_EQ(MetabolicEnergyModel::lengthFactor(0.75), 0.75);
  EXPECT_DOUBLE_EQ(MetabolicEnergyModel::lengthFactor(0.3), 0.5);
  EXPECT_DOUBLE_EQ(MetabolicEnergyModel::lengthFactor(1.25), 0.5);
  EXPECT_DOUBLE_EQ(MetabolicEnergyModel::lengthFactor(1.7), 0.0);
  // SOL mass: 4000 N / 0.25 MPa × 1059.7 kg/m³ × 0.04 m = 0.678208 kg.
  EXPECT_NEAR(m.muscleMass(4000, 0.04), 0.678208, 1e-9);
  EXPECT_NEAR(m.basalRate(70), 1.51 * 70, 1e-12);
}

TEST(MetabolicEnergy, PaperRatesForAShorteningMuscle) {
  const MetabolicEnergyModel m;  // paper defaults
  MetabolicInputs in;
  in.excitation = 0.6;
  in.activation = 0.4;
  in.normalized_fiber_length = 0.9;
  in.fiber_velocity_mps = -0.2;
  in.active_fiber_force_N = 900;
  in.passive_fiber_force_N = 50;
  in.mtu_force_N = 1000;
  const double mass = 0.5, lambda = 0.5;
  const MetabolicRates r = m.rates(in, mass, lambda);
  const double A = mass * (40 * 0.5 * std::sin(0.3 * M_PI) + 133 * 0.5 * (1 - std::cos(0.3 * M_PI)));
  const double M = mass * 0.9 * (74 * 0.5 * std::sin(0.2 * M_PI) + 111 * 0.5 * (1 - std::cos(0.2 * M_PI)));  // a drives
  EXPECT_NEAR(r.activation_heat_W, A, 1e-12);
  EXPECT_NEAR(r.maintenance_heat_W, M, 1e-12);
  EXPECT_NEAR(r.shortening_heat_W, 0.25 * 1000 * 0.2, 1e-12);  // total MTU force
  EXPECT_NEAR(r.work_rate_W, 900 * 0.2, 1e-12);                 // active force only
  EXPECT_NEAR(r.total_W, A + M + 50 + 180, 1e-12);
  // Hand numbers: A = 0.5(20·0.809017 + 66.5·0.412215) = 21.797, M = 0.5·0.9(37·0.587785 + 55.5·0.190983) = 14.556.
  EXPECT_NEAR(r.activation_heat_W, 21.797, 1e-3);
  EXPECT_NEAR(r.maintenance_heat_W, 14.556, 1e-3);
}

TEST(MetabolicEnergy, LengtheningMusclePaysNoShorteningHeatOrWork) {
  const MetabolicEnergyModel paper;
  MetabolicInputs in;
  in.excitation = in.activation = 0.5;
  in.fiber_velocity_mps = +0.3;
  in.active_fiber_force_N = in.mtu_force_N = 800;
  const MetabolicRates r = paper.rates(in, 0.3, 0.5);
  EXPECT_EQ(r.shortening_heat_W, 0.0);
  EXPECT_EQ(r.work_rate_W, 0.0);
  // OpenSim's defaults count negative work and clamp the total at zero.
  const MetabolicEnergyModel osim(MetabolicEnergyModelOptions::opensimBhargava2004());
  const MetabolicRates o = osim.rates(in, 0.3, 0.5);
  EXPECT_LT(o.work_rate_W, 0.0);
  EXPECT_NEAR(o.work_rate_W, -800 * 0.3, 1e-12);
  EXPECT_GE(o.total_W, 0.0);
}

TEST(MetabolicEnergy, MaintenanceDriverOption) {
  MetabolicEnergyModelOptions opt;
  MetabolicInputs in;
  in.excitation = 1.0;
  in.activation = 0.01;
  const double byA = MetabolicEnergyModel(opt).rates(in, 1.0, 0.5).maintenance_heat_W;
  opt.maintenance_uses_excitation = true;
  const double byU = MetabolicEnergyModel(opt).rates(in, 1.0, 0.5).maintenance_heat_W;
  EXPECT_NEAR(byU, 92.5, 1e-12);
  EXPECT_LT(byA, 1.0);
}

TEST(MetabolicEnergy, Umberger2010IsPositiveAndGrowsWithExcitation) {
  const MetabolicEnergyModel m(MetabolicEnergyModelOptions::umberger2010());
  MetabolicInputs in;
  in.normalized_fiber_length = 1.0;
  in.force_length = 1.0;
  in.optimal_fiber_length_m = 0.1;
  in.max_contraction_velocity_lopt_per_s = 12;
  in.fiber_velocity_mps = -0.1;
  in.active_fiber_force_N = 500;
  double previous = 0;
  for (double u : {0.1, 0.4, 0.8}) {
    in.excitation = in.activation = u;
    const double total = m.rates(in, 1.0, 0.5).total_W;
    EXPECT_GT(total, previous);
    previous = total;
  }
}

}  // namespace
}  // namespace bioloco
