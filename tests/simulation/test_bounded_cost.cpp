// Bounded cost (issue #15): budgets of one run (steps, wall time), progress reports, neural delays and the fixed
// step actually used, absurd integrator settings and population sizes refused at load, oversized files refused
// before they are parsed.
//   ./build/tests/bioloco_tests --gtest_filter='BoundedCost*'
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../support/InputErrors.h"
#include "../support/TestFiles.h"
#include "bioloco/control/ControllerSetup.h"
#include "bioloco/io/CsvTable.h"
#include "bioloco/io/InputError.h"
#include "bioloco/io/InputFile.h"
#include "bioloco/io/YamlNode.h"
#include "bioloco/optimization/ControllerOptimizer.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

using test::readFile;
using test::sourcePath;

const std::string kModel = "models/gh2010_walker.yaml";
const std::string kController = "models/controllers/walk_1.25_default.yaml";


/** The shipped controller with one line replaced, written to DIR/controller.yaml. */
std::string controllerWith(const std::string& dir, const std::string& from, const std::string& to) {
  std::string text = readFile(sourcePath(kController));
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return test::writeFile(dir, "controller.yaml", text);
}

TEST(BoundedCost, AStepBudgetEndsTheRunOverBudgetWithACompleteRecord) {
  const GaitSimulation sim(sourcePath(kModel), sourcePath(kController));
  SimulationOptions o;
  o.duration_s = 1;
  o.max_integrator_steps = 120;  // 1/1200 s steps: 0.1 s
  CsvTable ts(sim.timeSeriesColumns());
  const SimulationSummary s = sim.run(o, &ts);
  EXPECT_EQ(s.status, "over_budget");
  EXPECT_NE(s.reason.find("step budget of 120 integrator steps"), std::string::npos) << s.reason;
  EXPECT_NEAR(s.simulated_time_s, 0.11, 1e-9);  // noticed at the end of the chunk that passed it
  EXPECT_EQ(ts.rows(), 12u);
  EXPECT_GT(s.distance_m, 0.0);
}

TEST(BoundedCost, AWallTimeBudgetEndsALongRunAndProgressIsReported) {
  const GaitSimulation sim(sourcePath(kModel), sourcePath(kController));
  SimulationOptions o;
  o.duration_s = 1000;
  o.max_wall_time_s = 0.2;
  std::vector<double> times;
  o.progress = [&](double t_s, double wall_s) {
    EXPECT_GE(wall_s, 0.0);
    times.push_back(t_s);
  };
  const SimulationSummary s = sim.run(o);
  EXPECT_EQ(s.status, "over_budget");
  EXPECT_NE(s.reason.find("wall-time budget of 0.2 s"), std::string::npos) << s.reason;
  EXPECT_LT(s.wall_time_s, 1.0);
  EXPECT_LT(s.simulated_time_s, 1000.0);
  ASSERT_FALSE(times.empty());
  EXPECT_NEAR(times.front(), 0.01, 1e-12);  // after every chunk
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_GT(times[i], times[i - 1]);
}

TEST(BoundedCost, ADelayShorterThanOneTickIsRefusedWithItsKeyAndTheTick) {
  const std::string dir = test::freshOutputDir("bounded_delay_tick");
  const std::string path = controllerWith(dir, "  hip: 0.005", "  hip: 1.0e-9");
  const std::string m = test::inputErrorOrEmpty([&] { loadControllerSetup(path); });
  EXPECT_NE(m.find(path + ":103:"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'delays_s.hip'"), std::string::npos) << m;
  EXPECT_NE(m.find("1/2400 s"), std::string::npos) << m;
  // 0 (no delay) and one tick are accepted.
  EXPECT_EQ(test::inputErrorOrEmpty([&] { loadControllerSetup(controllerWith(dir, "  hip: 0.005", "  hip: 0")); }), "");
  EXPECT_EQ(test::inputErrorOrEmpty([&] { loadControllerSetup(controllerWith(dir, "  hip: 0.005", "  hip: 0.000416666666666667")); }),
            "");
}

TEST(BoundedCost, ADelayShorterThanTheFixedStepCapsTheStepAndTheCommandPrintsTheStepUsed) {
  const std::string dir = test::freshOutputDir("bounded_delay_step");
  const std::string controller = controllerWith(dir, "  hip: 0.005", "  hip: 0.0005");
  const GaitSimulation sim(sourcePath(kModel), controller);
  SimulationOptions o;
  EXPECT_EQ(fixedStepUsed(o, sim.controllers().maxStepSize()), 0.0005);
  const std::string cmd = std::string(BIOLOCO_BINARY_DIR) + "/tools/bioloco simulate " + sourcePath(kModel) +
                          " --controller " + controller + " --duration 0.05 --out " + dir + "/run 2> " + dir + "/log";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 0) << readFile(dir + "/log");
  EXPECT_NE(readFile(dir + "/log").find("(step 0.0005 s = 1/2000 s, capped at the controller's smallest neural delay)"),
            std::string::npos)
      << readFile(dir + "/log");
  EXPECT_NE(readFile(dir + "/run/summary.yaml").find("fixed_step_s: 0.0005\n"), std::string::npos);
}

TEST(BoundedCost, AbsurdIntegratorSettingsAndPopulationsAreRefusedWithTheRange) {
  auto scenario = [](const std::string& simulation, const std::string& cmaes) {
    return "format: bioloco-scenario/1\nmodel: ../gh2010_walker.yaml\ncontroller: ../controllers/walk_1.25_default.yaml\n"
           "simulation: {" + simulation + "}\nobjective: {target_speed_mps: 1.25}\ncmaes: {" + cmaes +
           "}\nfree:\n  - {name: stance.G_SOL, step: 0.05}\n";
  };
  auto load = [&](const std::string& simulation, const std::string& cmaes = "population_size: 4") {
    return test::inputErrorOrEmpty([&] { parseOptimizationScenario(scenario(simulation, cmaes), "s.yaml", sourcePath("models/scenarios")); });
  };
  const std::string tinyStep = load("duration_s: 1, integrator: fixed_see, fixed_step_s: 1.0e-300");
  EXPECT_NE(tinyStep.find("key 'simulation.fixed_step_s'"), std::string::npos) << tinyStep;
  EXPECT_NE(tinyStep.find("[1e-06, 0.01]"), std::string::npos) << tinyStep;
  EXPECT_NE(load("duration_s: 1.0e+300").find("key 'simulation.duration_s'"), std::string::npos);
  EXPECT_NE(load("duration_s: 1, accuracy: 0").find("key 'simulation.accuracy'"), std::string::npos);
  EXPECT_NE(load("duration_s: 1, max_wall_time_s: -1").find("key 'simulation.max_wall_time_s'"), std::string::npos);
  const std::string huge = load("duration_s: 1", "population_size: 100000");
  EXPECT_NE(huge.find("key 'cmaes.population_size'"), std::string::npos) << huge;
  EXPECT_NE(huge.find("[2, 10000]"), std::string::npos) << huge;
  EXPECT_EQ(load("duration_s: 1, max_wall_time_s: 60, max_integrator_steps: 1000000"), "");
  // A model file's simulation block, likewise.
  std::string model = readFile(sourcePath("models/gh2010_walker_literal.yaml"));
  const std::string hint = "simulation: {integrator: see2, accuracy: 1.0e-3}";
  const auto at = model.find(hint);
  ASSERT_NE(at, std::string::npos);
  model.replace(at, hint.size(), "simulation: {integrator: fixed_see, fixed_step_s: 1.0e-300}");
  const std::string m = test::inputErrorOrEmpty([&] { parseModelDescription(model, "m.yaml", sourcePath("models")); });
  EXPECT_NE(m.find("key 'simulation.fixed_step_s'"), std::string::npos) << m;
}

TEST(BoundedCost, TheLibraryRefusesSettingsOutsideTheirRangesBeforeRunning) {
  // A 1e-300 s step never finishes its first 0.01 s chunk (measured: a 0.01 s run with a 1 s wall budget was
  // still running after 10 s), so budgets checked between chunks cannot catch it: run() refuses it first.
  const GaitSimulation sim(sourcePath(kModel), sourcePath(kController));
  SimulationOptions o;
  o.fixed_step_s = 1e-300;
  const std::string m = test::inputErrorOrEmpty([&] { sim.run(o); });
  EXPECT_NE(m.find("SimulationOptions::fixed_step_s: 1e-300 outside the allowed range [1e-06, 0.01]"), std::string::npos)
      << m;
  o = SimulationOptions();
  o.duration_s = 1e300;
  EXPECT_NE(test::inputErrorOrEmpty([&] { sim.run(o); }).find("SimulationOptions::duration_s"), std::string::npos);
  o = SimulationOptions();
  o.record_interval_s = 1e-9;
  EXPECT_NE(test::inputErrorOrEmpty([&] { sim.run(o); }).find("SimulationOptions::record_interval_s"), std::string::npos);
}

TEST(BoundedCost, AScenarioSampleOverItsStepBudgetGetsTheFailureCostWithTheReason) {
  const OptimizationScenario s = parseOptimizationScenario(
      "format: bioloco-scenario/1\nmodel: ../gh2010_walker.yaml\ncontroller: ../controllers/walk_1.25_default.yaml\n"
      "simulation: {duration_s: 1, max_integrator_steps: 60}\n"
      "objective: {target_speed_mps: 1.25, failure_cost: 1000}\ncmaes: {population_size: 2, max_generations: 1}\n"
      "free:\n  - {name: stance.G_SOL, step: 0.05}\n",
      "budget.yaml", sourcePath("models/scenarios"));
  EXPECT_EQ(s.simulation.max_integrator_steps, 60);
  const ControllerOptimizer optimizer(s, ControllerOptimizerOptions{});
  const GaitObjectiveTerms t = optimizer.evaluateSample(Eigen::VectorXd::Zero(1));
  EXPECT_TRUE(t.failed);
  EXPECT_EQ(t.status, "over_budget");
  EXPECT_EQ(t.cost, 1000);
  EXPECT_NE(t.message.find("step budget of 60"), std::string::npos) << t.message;
}

TEST(BoundedCost, FilesLargerThanTheirLimitAreRefusedBeforeParsing) {
  const std::string dir = test::freshOutputDir("bounded_file_size");
  const std::string yaml = dir + "/big.yaml", csv = dir + "/big.csv";
  std::ofstream(yaml) << "format: bioloco-model/1\n";
  std::ofstream(csv) << "time_s\n0\n";
  // Sparse files: their size is what counts, nothing is written or read.
  std::filesystem::resize_file(yaml, inputFileLimitBytes(InputFileKind::kYaml) + 1);
  std::filesystem::resize_file(csv, inputFileLimitBytes(InputFileKind::kCsv) + 1);
  const std::string y = test::inputErrorOrEmpty([&] { YamlNode::loadFile(yaml); });
  EXPECT_NE(y.find(yaml + ": the file has 16777217 bytes, more than the 16 MiB limit for YAML files"),
            std::string::npos)
      << y;
  const std::string m = test::inputErrorOrEmpty([&] { loadModelDescription(yaml); });
  EXPECT_NE(m.find("16 MiB limit"), std::string::npos) << m;
  const std::string c = test::inputErrorOrEmpty([&] { CsvTable::read(csv); });
  EXPECT_NE(c.find(csv + ": the file has 536870913 bytes, more than the 512 MiB limit for CSV files"),
            std::string::npos)
      << c;
  std::filesystem::remove(yaml);
  std::filesystem::remove(csv);
}

}  // namespace
}  // namespace bioloco
