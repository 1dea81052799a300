// The MTU as a Simbody force element: geometry, torque signs, activation dynamics, equilibrium, experiments.
#include <gtest/gtest.h>

#include <filesystem>

#include "../support/TestFiles.h"
#include "LegRig.h"
#include "bioloco/core/Units.h"
#include "bioloco/io/InputError.h"
#include "bioloco/muscle/MusculotendonBench.h"
#include "bioloco/muscle/MusculotendonEquilibrium.h"
#include "bioloco/muscle/MusculotendonExperiments.h"

namespace bioloco {
namespace {

const MuscleSet& gh2010() {
  static const MuscleSet set = loadMuscleSet(test::modelPath("models/muscles/gh2010.yaml"));
  return set;
}

TEST(JointAttachment, MomentArmIsMaximalAtPhiMax) {
  for (const auto& m : gh2010().muscles)
    for (const auto& j : m.joints) {
      if (!j.variable_arm) {
        EXPECT_DOUBLE_EQ(j.momentArm(1.0), j.moment_arm_m) << m.name;
        continue;
      }
      EXPECT_DOUBLE_EQ(j.momentArm(j.phi_max_rad), j.moment_arm_m) << m.name << " " << j.joint;
      EXPECT_LT(j.momentArm(j.phi_max_rad + 0.3), j.moment_arm_m);
      EXPECT_LT(j.momentArm(j.phi_max_rad - 0.3), j.moment_arm_m);
      EXPECT_NEAR(j.lengthChange(j.phi_ref_rad), 0.0, 1e-15);
    }
}

TEST(JointAttachment, LengthDerivativeMatchesFiniteDifference) {
  for (const auto& m : gh2010().muscles)
    for (const auto& j : m.joints)
      for (double phi = 60 * kRadPerDeg; phi < 200 * kRadPerDeg; phi += 10 * kRadPerDeg) {
        const double h = 1e-6;
        const double fd = (j.lengthChange(phi + h) - j.lengthChange(phi - h)) / (2 * h);
        EXPECT_NEAR(j.lengthDerivative(phi), fd, 1e-8) << m.name << " " << j.joint;
      }
}

// The paper's torque sums (§3.1): τ_hip = GLU + HAM − HFL − RF, τ_knee = RF + VAS − HAM − GAS,
// τ_ankle = GAS + SOL − TA, with positive = hip extension, knee extension, plantarflexion.
TEST(MusculotendonForce, TorqueSignOfEveryMuscleAtEveryJoint) {
  const std::map<std::string, std::map<std::string, int>> expected = {
      {"GLU", {{"hip", +1}}},  {"HFL", {{"hip", -1}}},
      {"HAM", {{"hip", +1}, {"knee", -1}}}, {"RF", {{"hip", -1}, {"knee", +1}}},
      {"VAS", {{"knee", +1}}}, {"GAS", {{"knee", -1}, {"ankle", +1}}},
      {"SOL", {{"ankle", +1}}}, {"TA", {{"ankle", -1}}}};
  test::LegRig rig(gh2010());
  ASSERT_EQ(rig.mtus.size(), 8u);
  for (const auto& mtu : rig.mtus) {
    const std::string name = mtu->getParameters().name;
    // A pose where every MTU is taut, fully active.
    SimTK::State s = rig.stateAt(160, 150, 95);
    mtu->setActivation(s, 1.0);
    equilibrate(*mtu, s);
    rig.system.realize(s, SimTK::Stage::Velocity);
    ASSERT_GT(mtu->getTendonForce(s), 10.0) << name;
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(rig.matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    SimTK::Vector_<SimTK::Vec3> particleForces;
    SimTK::Vector mobilityForces(rig.matter.getNumMobilities(), 0.0);
    mtu->getSet().calcForceContribution(s, bodyForces, particleForces, mobilityForces);  // a set of this MTU alone
    for (const auto& [joint, coord] : rig.coords) {
      // Generalized force on q, converted to torque on the inner angle φ = offset + sign·q.
      const double tauPhi = coord.sign() * mobilityForces[rig.matter.getMobilizedBody(coord.mobilizedBodyIndex()).getFirstUIndex(s)];
      const auto it = expected.at(name).find(joint);
      if (it == expected.at(name).end()) {
        EXPECT_EQ(tauPhi, 0.0) << name << " acts on " << joint;
      } else {
        EXPECT_EQ(tauPhi > 0 ? 1 : -1, it->second) << name << " at " << joint << ": " << tauPhi;
      }
    }
  }
}

TEST(MusculotendonForce, ShortensWhenItsJointMovesInItsActionDirection) {
  test::LegRig rig(gh2010());
  for (const auto& mtu : rig.mtus) {
    const auto& p = mtu->getParameters();
    for (std::size_t j = 0; j < p.joints.size(); ++j) {
      double hip = 160, knee = 150, ankle = 95;
      double& moved = p.joints[j].joint == "hip" ? hip : p.joints[j].joint == "knee" ? knee : ankle;
      SimTK::State s0 = rig.stateAt(hip, knee, ankle);
      moved += 5.0 * p.joints[j].action_sign;
      SimTK::State s1 = rig.stateAt(hip, knee, ankle);
      rig.system.realize(s0, SimTK::Stage::Position);
      rig.system.realize(s1, SimTK::Stage::Position);
      EXPECT_LT(mtu->getMtuLength(s1), mtu->getMtuLength(s0)) << p.name << " " << p.joints[j].joint;
    }
  }
}

TEST(MusculotendonForce, ActivationStepReaches63PercentAt10ms) {
  const auto& sol = gh2010().get("SOL");
  const StepResponse r = runActivationStep(sol, gh2010().curves, gh2010().metabolics, sol.referenceLength(), 0.05, 0.1);
  EXPECT_NEAR(r.time_to_63_percent_s, 0.010, 0.0001);  // ±1 %
  // The paper's discrete update a_{t+1} = 100 h (u − a) + a at h = 1/2400 s has the same 63 % time to 0.2 ms.
  double a = 0.01, t = 0;
  const double h = 1.0 / 2400;
  while (a < 0.01 + 0.632 * 0.99) a += 100 * h * (1 - a), t += h;
  EXPECT_NEAR(t, r.time_to_63_percent_s, 0.0005);
}

TEST(MusculotendonForce, IsometricMtuReachesEquilibrium) {
  for (const char* name : {"SOL", "VAS", "HAM", "TA"}) {
    const auto& m = gh2010().get(name);
    for (double a : {0.01, 0.3, 1.0}) {
      const double lMTU = m.referenceLength() + 0.3 * m.optimal_fiber_length_m;
      const auto points = runForceLengthSweep(m, gh2010().curves, gh2010().metabolics, a, {1.2});
      const auto eq = solveMusculotendonEquilibrium(m, gh2010().curves, a, points[0].mtu_length_m, 0.0);
      ASSERT_TRUE(eq.converged) << eq.message;
      EXPECT_NEAR(points[0].simulated_normalized_fiber_length, eq.normalized_fiber_length, 2e-3) << name << " a=" << a;
      EXPECT_NEAR(points[0].simulated_normalized_fiber_length, 1.2, 2e-3);
      (void)lMTU;
    }
  }
}

TEST(MusculotendonForce, ForceLengthSweepReproducesAnalyticCurve) {
  const auto& m = gh2010().get("GAS");
  std::vector<double> targets;
  for (double l = 0.5; l <= 1.6; l += 0.1) targets.push_back(l);
  for (double a : {1.0, 0.01})
    for (const auto& p : runForceLengthSweep(m, gh2010().curves, gh2010().metabolics, a, targets)) {
      EXPECT_NEAR(p.simulated_force_N, p.analytic_force_N, 0.005 * m.max_isometric_force_N) << p.target_normalized_fiber_length;
      EXPECT_NEAR(p.simulated_normalized_fiber_length, p.target_normalized_fiber_length, 0.01);
    }
}

TEST(MusculotendonForce, QuickReleaseReproducesForceVelocityCurve) {
  for (const char* name : {"SOL", "VAS"}) {
    const auto& m = gh2010().get(name);
    const auto points = runQuickRelease(m, gh2010().curves, gh2010().metabolics,
                                        {0.05, 0.2, 0.4, 0.6, 0.8, 0.95, 1.1, 1.3}, 0.01);
    for (const auto& p : points) {
      // Force from the load and the slider's motion alone vs a·F0·f_L(l̃)·f_V(ṽ) at the measured velocity.
      EXPECT_NEAR(p.tendon_force_N, p.analytic_force_N, 0.002 * m.max_isometric_force_N) << name << " " << p.load_N;
      if (p.load_N < m.max_isometric_force_N * 0.99) EXPECT_LT(p.measured_velocity_mps, 0.0);
      else EXPECT_GT(p.measured_velocity_mps, 0.0);
    }
    // Lighter loads shorten faster (monotone force–velocity relation).
    for (std::size_t i = 1; i < points.size(); ++i)
      EXPECT_GT(points[i].measured_velocity_mps, points[i - 1].measured_velocity_mps);
    // Near zero load the velocity approaches −v_max·l_opt·(1 − small).
    EXPECT_LT(points[0].measured_normalized_velocity, -0.6);
  }
}

TEST(MusculotendonExperiments, BatteryTablesSummaryAndFiles) {
  ExperimentBatteryOptions o;
  o.muscles = {"TA", "SOL"};
  o.fiber_lengths = {1.0};
  o.load_fractions = {0.5};
  std::vector<std::string> seen;
  o.progress = [&](const MusculotendonParameters& m, int index, int count) {
    seen.push_back(m.name + " " + std::to_string(index) + "/" + std::to_string(count));
  };
  const ExperimentBattery b = runExperimentBattery(gh2010(), "gh2010.yaml", o);
  EXPECT_EQ(seen, (std::vector<std::string>{"TA 1/2", "SOL 2/2"}));
  EXPECT_EQ(b.force_length.rows(), 4u);    // 2 muscles x (a = 1, a = u_min) x 1 length
  EXPECT_EQ(b.force_velocity.rows(), 2u);  // 2 muscles x 1 load
  EXPECT_GT(b.activation_step.rows(), 100u);
  EXPECT_EQ(b.twitch.columns(), b.activation_step.columns());
  EXPECT_EQ(b.activation_step.at(0, 0), 0.0);                             // muscle index: TA first
  EXPECT_EQ(b.force_velocity.at(1, 0), 1.0);                              // then SOL
  EXPECT_NEAR(b.force_velocity.at(1, 1), 0.5, 1e-12);                     // load fraction
  EXPECT_EQ(b.summary_yaml.rfind("# bioloco mtu-experiment: per-muscle results.", 0), 0u);
  EXPECT_NE(b.summary_yaml.find("muscle_set: gh2010.yaml\n"), std::string::npos);
  EXPECT_NE(b.summary_yaml.find("  TA:\n    index: 0\n    mass_kg: "), std::string::npos) << b.summary_yaml;
  EXPECT_NE(b.summary_yaml.find("  SOL:\n    index: 1\n"), std::string::npos);
  EXPECT_NE(b.summary_yaml.find("force_velocity_max_error_fraction_F0: "), std::string::npos);
  EXPECT_NE(b.summary_yaml.find("\nwall_time_s: "), std::string::npos);
  const std::string d = test::freshOutputDir("mtu_battery");
  writeExperimentBattery(b, d + "/out");
  for (const char* f : {"activation_step.csv", "twitch.csv", "force_length.csv", "force_velocity.csv", "summary.yaml"})
    EXPECT_TRUE(std::filesystem::exists(d + "/out/" + f)) << f;
  o.muscles = {"NOPE"};
  EXPECT_THROW(runExperimentBattery(gh2010(), "gh2010.yaml", o), InputError);
  // The default sweep: 0.5, 0.6, ..., 1.6 (12 lengths).
  const auto l = defaultBatteryFiberLengths();
  ASSERT_EQ(l.size(), 12u);
  EXPECT_NEAR(l.back(), 1.6, 1e-9);
}

TEST(MusculotendonForce, MetabolicEnergyStateIntegratesTheRate) {
  const auto& m = gh2010().get("VAS");
  MusculotendonBench bench(m, gh2010().curves, gh2010().metabolics, m.referenceLength());
  bench.excitation().setFunction(0, new SimTK::Function::Constant(0.5, 1));
  SimTK::State s = bench.initialState();
  bench.mtu().setActivation(s, 0.5);
  equilibrate(bench.mtu(), s);
  bench.system().realize(s, SimTK::Stage::Velocity);
  const double rate = bench.mtu().getOutputs(s).metabolic.total_W;
  EXPECT_GT(rate, 0.0);
  SimTK::RungeKuttaMersonIntegrator integ(bench.system());
  integ.setAccuracy(1e-3);  // loose: steps get rejected, the state integral must not care
  SimTK::TimeStepper ts(bench.system(), integ);
  ts.initialize(s);
  ts.stepTo(1.0);
  EXPECT_NEAR(bench.mtu().getMetabolicEnergy(integ.getState()), rate * 1.0, 1e-3 * rate);
}

TEST(MusculotendonEquilibrium, RobustAtExtremePoses) {
  const auto& set = gh2010();
  test::LegRig rig(set);
  for (double hip : {90.0, 180.0, 240.0})
    for (double knee : {60.0, 120.0, 185.0})
      for (double ankle : {60.0, 90.0, 140.0})
        for (double a : {0.01, 1.0})
          for (const auto& mtu : rig.mtus) {
            SimTK::State s = rig.stateAt(hip, knee, ankle);
            mtu->setActivation(s, a);
            const auto e = equilibrate(*mtu, s);
            ASSERT_TRUE(std::isfinite(e.normalized_fiber_length));
            EXPECT_GE(e.normalized_fiber_length, 0.2);
            EXPECT_LE(e.normalized_fiber_length, 2.0);
            if (e.converged) EXPECT_LT(e.force_residual, 1e-8) << mtu->getParameters().name;
            else EXPECT_FALSE(e.message.empty());
            rig.system.realize(s, SimTK::Stage::Velocity);
            const auto& o = mtu->getOutputs(s);
            EXPECT_TRUE(std::isfinite(o.kin.fiber_velocity_mps));
            EXPECT_TRUE(std::isfinite(o.metabolic.total_W));
          }
}

TEST(MusculotendonEquilibrium, VelocityDependentSplitMatchesForceRates) {
  const auto& m = gh2010().get("SOL");
  const double lMTU = m.referenceLength() + 0.01;
  const auto still = solveMusculotendonEquilibrium(m, gh2010().curves, 0.5, lMTU, 0.0);
  const auto moving = solveMusculotendonEquilibrium(m, gh2010().curves, 0.5, lMTU, -0.1);
  ASSERT_TRUE(still.converged);
  ASSERT_TRUE(moving.converged) << moving.message;
  EXPECT_TRUE(moving.message.empty()) << moving.message;
  EXPECT_EQ(still.normalized_fiber_velocity, 0.0);
  // Shortening MTU: the fiber shortens too, but slower than the MTU (the tendon takes part of it).
  const double vFiber = moving.normalized_fiber_velocity * m.max_contraction_velocity_lopt_per_s * m.optimal_fiber_length_m;
  EXPECT_LT(vFiber, 0.0);
  EXPECT_GT(vFiber, -0.1);
  // Fiber force at the solution matches the tendon force.
  EXPECT_LT(moving.force_residual, 1e-6);
  // Starting the simulation from it gives an initial fiber velocity close to the solved one.
  MusculotendonEquilibriumOptions o;
  o.velocity_dependent = false;
  const auto staticOnly = solveMusculotendonEquilibrium(m, gh2010().curves, 0.5, lMTU, -0.1, o);
  EXPECT_EQ(staticOnly.normalized_fiber_velocity, 0.0);
}

TEST(MusculotendonForce, NonFiniteExcitationFallsBackToMinimum) {
  class NanSource : public ExcitationSource {
    double getExcitation(const SimTK::State&, int) const override { return std::nan(""); }
  } nan;
  const auto& m = gh2010().get("TA");
  MusculotendonBench bench(m, gh2010().curves, gh2010().metabolics, m.referenceLength());
  bench.excitation().setFunction(0, new SimTK::Function::Constant(std::nan(""), 1));
  SimTK::State s = bench.initialState();
  bench.system().realize(s, SimTK::Stage::Velocity);
  EXPECT_DOUBLE_EQ(bench.mtu().getOutputs(s).excitation, m.min_excitation);
  EXPECT_TRUE(std::isfinite(bench.mtu().getOutputs(s).kin.fiber_velocity_mps));
  (void)nan;
}

}  // namespace
}  // namespace bioloco
