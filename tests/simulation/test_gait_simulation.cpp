// The walker simulation end to end: model + reflex controller + contact + integrator + summary and CLI.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bioloco/io/InputError.h"
#include "../support/TestFiles.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

std::string src(const std::string& rel) { return test::sourcePath(rel); }
std::string read(const std::string& path) { return test::readFile(path); }
std::string tmpDir(const std::string& name) { return test::freshOutputDir(name); }

TEST(GaitSimulation, ShippedWalkerStartsWalkingWithFiniteEnergetics) {
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), src("models/controllers/gh2010_walk.yaml"));
  SimulationOptions o;
  o.duration_s = 0.6;
  o.integrator = IntegratorKind::SemiExplicitEuler2;
  CsvTable ts(sim.timeSeriesColumns());
  const SimulationSummary s = sim.run(o, &ts);
  EXPECT_EQ(s.status, "ok") << s.reason;
  EXPECT_NEAR(s.simulated_time_s, 0.6, 1e-9);
  EXPECT_GT(s.distance_m, 0.5);            // it starts at 1.3 m/s
  EXPECT_GE(s.steps, 1);                   // the swing leg touches down
  EXPECT_GT(s.metabolic_energy_J, 0.0);
  EXPECT_NEAR(s.basal_energy_J, 1.51 * 80 * 0.6, 1e-9);
  EXPECT_GT(s.cost_of_transport_J_per_kg_m, 1.0);
  EXPECT_LT(s.cost_of_transport_J_per_kg_m, 20.0);
  EXPECT_EQ(ts.rows(), 61u);
  // Sampled statistics for the optimizer's task and effort terms.
  EXPECT_GT(s.trunk_lean_squared_mean_rad2, s.trunk_lean_mean_rad * s.trunk_lean_mean_rad - 1e-15);
  EXPECT_LT(std::abs(s.trunk_lean_mean_rad), 0.5);
  EXPECT_GT(s.head_acceleration_squared_mean, 0.0);
  EXPECT_GT(s.muscle_torque_squared_mean, 100.0);
  EXPECT_GT(s.activation_squared_mean, 16 * 0.01 * 0.01);
  // The planar walker's soft limits are all on the sagittal hip, knee and ankle: J_L is their sum, bit for bit.
  EXPECT_EQ(s.sagittal_limit_torque_squared_mean, s.limit_torque_squared_mean);
  EXPECT_EQ(s.heading_squared_mean_rad2, 0.0);  // no heading body
  // The time series carries the phases and the ground reaction forces: the stance foot bears weight.
  double maxGrf = 0;
  for (std::size_t i = 0; i < ts.rows(); ++i)
    maxGrf = std::max({maxGrf, ts.at(i, ts.column("grf_r_y_N")), ts.at(i, ts.column("grf_l_y_N"))});
  EXPECT_GT(maxGrf, 0.8 * 80 * 9.81);
  // Muscle torques are reported per joint: the stance ankle plantarflexes (positive) at some point.
  double maxAnkle = 0;
  for (std::size_t i = 0; i < ts.rows(); ++i)
    maxAnkle = std::max({maxAnkle, ts.at(i, ts.column("ankle_r_muscle_torque_Nm")), ts.at(i, ts.column("ankle_l_muscle_torque_Nm"))});
  EXPECT_GT(maxAnkle, 20.0);
}

TEST(GaitSimulation, SameRunTwiceGivesTheSameResult) {
  const GaitSimulation a(src("models/gh2010_walker.yaml"), src("models/controllers/gh2010_walk.yaml"));
  const GaitSimulation b(src("models/gh2010_walker.yaml"), src("models/controllers/gh2010_walk.yaml"));
  SimulationOptions o;
  o.duration_s = 0.3;
  o.integrator = IntegratorKind::SemiExplicitEuler2;
  const auto x = a.run(o), y = b.run(o);
  EXPECT_EQ(x.distance_m, y.distance_m);
  EXPECT_EQ(x.metabolic_energy_J, y.metabolic_energy_J);
  EXPECT_EQ(x.integrator_steps, y.integrator_steps);
}

TEST(GaitSimulation, UnknownInitialCoordinateNamesFileAndKey) {
  std::string text = read(src("models/controllers/gh2010_walk.yaml"));
  text.replace(text.find("hip_l: 175"), 5, "hip_x");
  const std::string path = tmpDir("bad_initial") + "/controller.yaml";
  std::ofstream(path) << text;
  try {
    GaitSimulation(src("models/gh2010_walker.yaml"), path);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("controller.yaml:"), std::string::npos) << m;  // with line and column
    EXPECT_NE(m.find("initial_state.joints_deg.hip_x"), std::string::npos) << m;
    EXPECT_NE(m.find("hip_l"), std::string::npos) << m;  // lists the known coordinates
  }
}

TEST(GaitSimulation, ModelWithoutAMuscleTheControllerNeedsIsAnInputError) {
  std::string text = read(src("models/gh2010_walker.yaml"));
  text.replace(text.find("set: muscles/gh2010.yaml"), 24, "set: " + src("models/muscles/gh2010.yaml"));
  const std::string left = "{suffix: _l, joints: {hip: hip_l, knee: knee_l, ankle: ankle_l}, foot: foot_l}";
  const auto pos = text.find(left);
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, left.size(),
               "{suffix: _l, joints: {hip: hip_l, knee: knee_l, ankle: ankle_l}, foot: foot_l, muscles: [SOL, TA]}");
  const std::string path = tmpDir("missing_muscle") + "/model.yaml";
  std::ofstream(path) << text;
  try {
    GaitSimulation(path, src("models/controllers/gh2010_walk.yaml"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("GLU_l"), std::string::npos) << e.what();
  }
}

int runCli(const std::string& args) {
  const std::string cmd = std::string(BIOLOCO_BINARY_DIR) + "/tools/bioloco " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(SimulateCommand, NumbersOutsideTheirFiniteRangeAreBadInputAndWriteNothing) {
  const std::string out = tmpDir("cli_ranges");
  const std::string base = "simulate " + src("models/gh2010_walker.yaml") + " --controller " +
                           src("models/controllers/walk_1.25_default.yaml") + " --out " + out + "/run ";
  // inf and huge durations once overflowed the chunk count; nan slipped through comparisons.
  for (const char* bad : {"--duration inf", "--duration 3e7", "--duration nan", "--record-interval nan",
                          "--record-interval 1e-9", "--fixed-step 1", "--fixed-step 0", "--accuracy -1"}) {
    EXPECT_EQ(runCli(base + bad), 2) << bad;
    EXPECT_FALSE(std::filesystem::exists(out + "/run/summary.yaml")) << bad;
  }
}

TEST(SimulateCommand, WritesTimeSeriesThenSummary) {
  const std::string out = tmpDir("cli_ok");
  ASSERT_EQ(runCli("simulate " + src("models/gh2010_walker.yaml") + " --controller " +
                   src("models/controllers/gh2010_walk.yaml") + " --duration 0.2 --integrator see2 --out " + out),
            0);
  const std::string summary = read(out + "/summary.yaml");
  EXPECT_NE(summary.find("status: ok"), std::string::npos) << summary;
  EXPECT_NE(summary.find("real_time_factor:"), std::string::npos);
  EXPECT_NE(read(out + "/timeseries.csv").find("SOL_r_u"), std::string::npos);
}

TEST(SimulateCommand, WithoutIntegratorUsesTheModelsRecommendationElseTheDefault) {
  const std::string lit = tmpDir("cli_hint_literal"), def = tmpDir("cli_hint_default"), over = tmpDir("cli_hint_over");
  const std::string ctrl = " --controller " + src("models/controllers/gh2010_walk_balance.yaml") + " --duration 0.3";
  ASSERT_EQ(runCli("simulate " + src("models/gh2010_walker_literal.yaml") + ctrl + " --out " + lit), 0);
  EXPECT_NE(read(lit + "/summary.yaml").find("integrator: see2\naccuracy: 0.001\n"), std::string::npos)
      << read(lit + "/summary.yaml");
  ASSERT_EQ(runCli("simulate " + src("models/gh2010_walker.yaml") + ctrl + " --out " + def), 0);
  EXPECT_NE(read(def + "/summary.yaml").find("integrator: fixed_see"), std::string::npos);
  ASSERT_EQ(runCli("simulate " + src("models/gh2010_walker_literal.yaml") + ctrl + " --accuracy 1e-4 --out " + over), 0);
  EXPECT_NE(read(over + "/summary.yaml").find("integrator: see2\naccuracy: 0.0001"), std::string::npos)
      << read(over + "/summary.yaml");
}

TEST(SimulateCommand, BadInputExitsWith2AndWritesNoSummary) {
  const std::string out = tmpDir("cli_bad");
  EXPECT_EQ(runCli("simulate " + src("models/gh2010_walker.yaml") + " --controller /nonexistent.yaml --out " + out), 2);
  EXPECT_EQ(runCli("simulate " + src("models/gh2010_walker.yaml") + " --controller " +
                   src("models/controllers/gh2010_walk.yaml") + " --integrator euler --out " + out),
            2);
  EXPECT_FALSE(std::filesystem::exists(out + "/summary.yaml"));
}

TEST(SimulateCommand, RemovesStaleTemporaryFilesOfKilledWritersAtTheStart) {
  const std::string out = tmpDir("cli_stale_temporaries");
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a PID that no longer runs
  const std::string stale = out + "/timeseries.csv.tmp." + std::to_string(child);
  const std::string live = out + "/timeseries.csv.tmp." + std::to_string(getpid());
  std::ofstream(stale) << "time_s\n0\n";
  std::ofstream(live) << "time_s\n0\n";
  ASSERT_EQ(runCli("simulate " + src("models/gh2010_walker.yaml") + " --controller " +
                   src("models/controllers/walk_1.25_default.yaml") + " --duration 0.05 --out " + out),
            0);
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(live));  // this test process still runs
  std::filesystem::remove(live);
}

TEST(SimulateCommand, UnstableRunSaysSoAndExitsWith1) {
  // The literal GH2010 contact with a 10x softer damping is too stiff for fixed-step semi-explicit Euler at 2400 Hz.
  std::string text = read(src("models/gh2010_walker_literal.yaml"));
  text.replace(text.find("set: muscles/gh2010.yaml"), 24, "set: " + src("models/muscles/gh2010.yaml"));
  text.replace(text.find("vertical_max_velocity_mps: 0.03"), 31, "vertical_max_velocity_mps: 0.3");
  const std::string dir = tmpDir("cli_unstable");
  std::ofstream(dir + "/model.yaml") << text;
  EXPECT_EQ(runCli("simulate " + dir + "/model.yaml --controller " + src("models/controllers/gh2010_walk.yaml") +
                   " --duration 1 --integrator fixed_see --fixed-step 0.000416666666666667 --out " + dir),
            1);
  const std::string summary = read(dir + "/summary.yaml");
  EXPECT_NE(summary.find("status: unstable"), std::string::npos) << summary;
  // Debian's Simbody throws inside the step ("integrator failure"); an optimized (NDEBUG) Simbody steps on and
  // the run's own check finds the state non-finite at the chunk's end. Either way the cause is named.
  EXPECT_TRUE(summary.find("integrator failure") != std::string::npos ||
              summary.find("non-finite state at t = ") != std::string::npos)
      << summary;
  // The state that went non-finite first is named instead of a guess at the cause.
  EXPECT_NE(summary.find("first non-finite: soft joint limit of ankle_"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("stiff model?"), std::string::npos) << summary;
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

// Regression: a shipped controller walks the whole of `o.duration_s`: status ok, no fall, forward faster than
// 0.8 m/s, at least `min_steps` touchdowns.
SimulationSummary expectWalks(const std::string& model, const std::string& controller, const SimulationOptions& o,
                              int min_steps) {
  const GaitSimulation sim(src(model), src(controller));
  const SimulationSummary s = sim.run(o);
  EXPECT_EQ(s.status, "ok") << s.reason;
  EXPECT_FALSE(s.fell);
  EXPECT_NEAR(s.simulated_time_s, o.duration_s, 1e-9);
  EXPECT_GT(s.mean_speed_mps, 0.8);
  EXPECT_GE(s.steps, min_steps);
  return s;
}

// The planar walkers: 5 s, nothing recorded, at least 6 steps.
void expectWalksFiveSeconds(const std::string& model, const std::string& controller, const SimulationOptions& base) {
  SimulationOptions o = base;
  o.duration_s = 5.0;
  o.record_interval_s = 0;
  expectWalks(model, controller, o, 6);
}

// Regression: the 3D humanoid's best walking controller so far (stage 4, docs/walker3d.md) takes 10 s of steps
// with bioloco simulate's default integrator (it falls at 11.4 s there; at 14.9 s with the optimizer's step).
TEST(WalkerRegression, Humanoid3dStage4WalksTenSeconds) {
  SimulationOptions o;
  o.duration_s = 10.0;
  const SimulationSummary s =
      expectWalks("models/humanoid3d.yaml", "models/controllers/humanoid3d_walk_1.25_stage4.yaml", o, 14);
  EXPECT_LT(s.lateral_drift_max_m, 1.5);  // 3D: it drifts sideways, 0.93 m in these 10 s (docs/walker3d.md)
}

// Regression: stage 6 (docs/walker3d.md), the first 3D controller that walks the whole 20 s, with bioloco simulate's
// default integrator (31 steps at 0.836 m/s) and at the paper's 1/2400 s as the scenario writes it (38 steps at
// 1.217 m/s).
TEST(WalkerRegression, Humanoid3dStage6WalksTwentySeconds) {
  SimulationOptions o;
  o.duration_s = 20.0;
  o.record_interval_s = 0;
  const SimulationSummary s =
      expectWalks("models/humanoid3d.yaml", "models/controllers/humanoid3d_walk_1.25_stage6.yaml", o, 28);
  EXPECT_NEAR(s.mean_speed_mps, 0.836, 0.005);
  // The scenario's literal; 1.0 / 2400, one unit in the last place away, falls at 16.1 s (the walker is still
  // chaotic in its step, docs/walker3d.md).
  o.fixed_step_s = 0.000416666666666667;
  const SimulationSummary fine =
      expectWalks("models/humanoid3d.yaml", "models/controllers/humanoid3d_walk_1.25_stage6.yaml", o, 34);
  EXPECT_NEAR(fine.mean_speed_mps, 1.217, 0.005);
}

TEST(WalkerRegression, ShippedControllerWalksFiveSeconds) {
  // The README's main job: the default walker and controller with the default integrator (fixed 1/1200 s).
  expectWalksFiveSeconds("models/gh2010_walker.yaml", "models/controllers/walk_1.25_default.yaml", {});
}

TEST(WalkerRegression, ShippedControllerAlsoWalksWithAnErrorControlledIntegrator) {
  SimulationOptions o;
  o.integrator = IntegratorKind::SemiExplicitEuler2;
  o.accuracy = 1e-3;
  expectWalksFiveSeconds("models/gh2010_walker.yaml", "models/controllers/walk_1.25_default.yaml", o);
}

// The Table 1 controllers on the default walker: 5 s, no fall, at their target speed ±0.1 m/s.
void expectWalksFiveSecondsAt(const std::string& controller, double speed_mps, int min_steps) {
  const GaitSimulation sim(src("models/gh2010_walker.yaml"), src(controller));
  SimulationOptions o;
  o.duration_s = 5.0;
  o.record_interval_s = 0;
  const SimulationSummary s = sim.run(o);
  EXPECT_EQ(s.status, "ok") << s.reason;
  EXPECT_NEAR(s.mean_speed_mps, speed_mps, 0.1);
  EXPECT_GE(s.steps, min_steps);
}

TEST(WalkerRegression, SwalkWalksFiveSecondsNearOneMeterPerSecond) {
  expectWalksFiveSecondsAt("models/controllers/swalk_1.0.yaml", 1.0, 6);
}

TEST(WalkerRegression, FwalkWalksFiveSecondsNearOneAndAHalfMetersPerSecond) {
  expectWalksFiveSecondsAt("models/controllers/fwalk_1.5.yaml", 1.5, 8);
}

TEST(WalkerRegression, VfwalkWalksFiveSecondsNearOneSeventyFiveMetersPerSecond) {
  expectWalksFiveSecondsAt("models/controllers/vfwalk_1.75.yaml", 1.75, 10);
}

TEST(WalkerRegression, HandTunedControllerWalksTheLiteralGh2010Model) {
  SimulationOptions o;  // the literal model is stiff: an error-controlled integrator
  o.integrator = IntegratorKind::SemiExplicitEuler2;
  o.accuracy = 1e-3;
  expectWalksFiveSeconds("models/gh2010_walker_literal.yaml", "models/controllers/gh2010_walk_balance.yaml", o);
}

}  // namespace
}  // namespace bioloco
