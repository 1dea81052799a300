// The controller optimizer: named parameter access and the controller writer, the scenario loader, thread-count
// independence, bit-exact kill-and-resume, failed evaluations, and one real walker evaluation.
//   ./build/tests/bioloco_tests --gtest_filter='ReflexControllerParameterSpace*:ControllerOptimizer*'
#include "bioloco/optimization/ControllerOptimizer.h"

#include "../support/InputErrors.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <unistd.h>

#include "bioloco/control/ArmSwing.h"
#include "bioloco/control/ReflexControllerParameterSpace.h"
#include "bioloco/io/InputError.h"
#include "bioloco/io/TextHash.h"

namespace bioloco {
namespace {

/** Two optimizer runs are the same run: counts, CMA-ES state, best sample and history, bit for bit. */
void expectSameRun(const OptimizationResult& a, const OptimizationResult& b) {
  EXPECT_EQ(a.generations, b.generations);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.cmaes_state, b.cmaes_state);
  EXPECT_EQ(a.best_cost, b.best_cost);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.best_generation, b.best_generation);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].best_cost, b.history[i].best_cost);
    EXPECT_EQ(a.history[i].generation_median, b.history[i].generation_median);
    EXPECT_EQ(a.history[i].sigma, b.history[i].sigma);
  }
}

namespace fs = std::filesystem;
using Space = ReflexControllerParameterSpace;

std::string src(const std::string& rel) { return std::string(BIOLOCO_SOURCE_DIR) + "/" + rel; }

/** A scenario (relative to models/scenarios) of the default walker from walk_1.25_default with stance.G_SOL free
 *  (step 0.1), in 8 lines; `simulation`, `objective` and `cmaes` are those keys' flow maps. Further keys may follow. */
std::string gSolScenario(const std::string& simulation, const std::string& objective, const std::string& cmaes) {
  return "format: bioloco-scenario/1\nmodel: ../gh2010_walker.yaml\ncontroller: ../controllers/walk_1.25_default.yaml\n"
         "simulation: " + simulation + "\nobjective: " + objective + "\ncmaes: " + cmaes +
         "\nfree:\n  - {name: stance.G_SOL, step: 0.1}\n";
}

std::string tmpDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("bioloco_opt_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void expectSameSetup(const ControllerSetup& a, const ControllerSetup& b) {
  const auto names = Space::parameters(a);
  ASSERT_EQ(names.size(), Space::parameters(b).size());
  for (const auto& p : names) {
    ASSERT_TRUE(Space::has(b, p.name)) << p.name;
    EXPECT_EQ(Space::get(a, p.name), Space::get(b, p.name)) << p.name;
  }
  // Bit-exact radians, not only the degree views.
  EXPECT_EQ(a.parameters.trunk_HFL.target_rad, b.parameters.trunk_HFL.target_rad);
  EXPECT_EQ(a.parameters.theta_h0_rad, b.parameters.theta_h0_rad);
  EXPECT_EQ(a.parameters.sp_VAS.target_rad, b.parameters.sp_VAS.target_rad);
  EXPECT_EQ(a.parameters.theta_k_off_rad, b.parameters.theta_k_off_rad);
  EXPECT_EQ(a.parameters.p, b.parameters.p);
  EXPECT_EQ(a.parameters.q, b.parameters.q);
  EXPECT_EQ(a.parameters.s, b.parameters.s);
  EXPECT_EQ(a.parameters.hip_target_global, b.parameters.hip_target_global);
  EXPECT_EQ(a.parameters.sp_replaces, b.parameters.sp_replaces);
  EXPECT_EQ(a.parameters.name, b.parameters.name);
  EXPECT_EQ(a.initial_state.joints_deg, b.initial_state.joints_deg);
  EXPECT_EQ(a.initial_state.pelvis_vx_mps, b.initial_state.pelvis_vx_mps);
}

TEST(ReflexControllerParameterSpace, NamesFollowTheFileAndConvertDegrees) {
  const ControllerSetup s = loadControllerSetup(src("models/controllers/gh2010_walk.yaml"));
  EXPECT_EQ(Space::get(s, "stance.G_SOL"), 1.2);
  EXPECT_EQ(Space::get(s, "stance.p.VAS"), 0.08);
  EXPECT_EQ(Space::get(s, "stance.trunk_pd.HAM.K_per_rad"), 1.91);
  EXPECT_NEAR(Space::get(s, "stance.trunk_pd.HAM.target_deg"), 6.0, 1e-12);
  EXPECT_NEAR(Space::get(s, "swing.sp_pd.VAS.target_deg"), 5.0, 1e-12);
  EXPECT_EQ(Space::get(s, "swing.d_SP"), -10.0);
  EXPECT_EQ(Space::get(s, "balance.c_d_rad_per_m"), 0.0);
  EXPECT_EQ(Space::get(s, "initial_state.pelvis_vx_mps"), 1.3);
  EXPECT_EQ(Space::get(s, "initial_state.joints_deg.hip_r"), 140.0);
  ControllerSetup t = s;
  Space::set(t, "swing.theta_h0_deg", 30);
  EXPECT_NEAR(t.parameters.theta_h0_rad, 30 * M_PI / 180, 1e-15);
  Space::set(t, "swing.G_TA", 2.5);
  EXPECT_EQ(t.parameters.G_TA_swing, 2.5);
  EXPECT_EQ(t.parameters.G_TA, 1.1);  // stance G_TA untouched
}

TEST(ReflexControllerParameterSpace, UnknownNamesListCloseMatches) {
  const ControllerSetup s = loadControllerSetup(src("models/controllers/gh2010_walk.yaml"));
  try {
    Space::get(s, "stance.G_SOLL");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean: stance.G_SOL"), std::string::npos) << e.what();
  }
  try {
    ControllerSetup t = s;
    Space::set(t, "G_VAS", 1.0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stance.G_VAS"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Space::get(s, "initial_state.joints_deg.elbow_r"), InputError);
}

TEST(ReflexControllerParameterSpace, WriterRoundTripsExactlyWithProvenance) {
  const std::string dir = tmpDir("roundtrip");
  ControllerSetup s = loadControllerSetup(src("models/controllers/gh2010_walk.yaml"));
  // Unchanged file.
  {
    const std::string path = dir + "/same.yaml";
    std::ofstream(path) << writeControllerYaml(s);
    expectSameSetup(s, loadControllerSetup(path));
  }
  // Awkward values everywhere, degrees and radians included.
  double v = 0.1234567890123;
  for (const auto& p : Space::parameters(s)) {
    const double x = std::min(p.max, std::max(p.min, Space::get(s, p.name) + v));
    Space::set(s, p.name, x);
    v = std::fmod(v * 1.61803398875 + 0.0137, 0.9);
  }
  s.parameters.hip_target_global = true;
  s.parameters.sp_replaces = false;
  s.parameters.s.set("TA", 0.3);  // not one of the four offsets the laws use: still saved
  std::vector<ProvenanceEntry> prov = {{"tool", "test", {}},
                                       {"cost", "12.5", {}},
                                       {"terms", "", {{"speed", "1", {}}, {"note", "a \"quoted\": text", {}}}}};
  const std::string path = dir + "/changed.yaml";
  std::ofstream(path) << writeControllerYaml(s, prov, "round trip\nsecond line");
  const ControllerSetup back = loadControllerSetup(path);
  expectSameSetup(s, back);
  ASSERT_NE(back.parameters.s.find("TA"), nullptr);
  EXPECT_EQ(*back.parameters.s.find("TA"), 0.3);
  EXPECT_NE(readFile(path).find("provenance:\n  tool: \"test\"\n  cost: 12.5\n  terms:\n    speed: 1\n"),
            std::string::npos)
      << readFile(path);
}

// A small scenario over the real model and controller (the synthetic tests never simulate).
std::string scenarioText(int lambda, const std::string& extra_free = "") {
  return "format: bioloco-scenario/1\n"
         "name: test\n"
         "model: ../gh2010_walker.yaml\n"
         "controller: ../controllers/gh2010_walk.yaml\n"
         "simulation: {duration_s: 0.3, integrator: see2, accuracy: 1.0e-3}\n"
         "objective: {target_speed_mps: 1.25, failure_cost: 1.0e+6}\n"
         "cmaes: {population_size: " + std::to_string(lambda) + ", max_generations: 6, seed: 7}\n"
         "free:\n"
         "  - {name: stance.G_SOL, step: 0.1}\n"
         "  - {name: stance.trunk_pd.HFL.target_deg, step: 1, lower: -20, upper: 30}\n"
         "  - {name: swing.d_SP, step: 0.5}\n"
         "  - {name: initial_state.joints_deg.hip_r, step: 2}\n"
         "  - {name: balance.c_d_rad_per_m, step: 0.1, lower: -1, upper: 1}\n" + extra_free;
}

OptimizationScenario testScenario(int lambda = 8) {
  return parseOptimizationScenario(scenarioText(lambda), "test_scenario.yaml", src("models/scenarios"));
}

// A rugged but cheap synthetic cost of the physical parameters (minimum away from p0).
GaitObjectiveTerms synthetic(const Eigen::VectorXd& p, const ControllerSetup& setup) {
  const double targets[] = {1.5, 10.0, -9.0, 150.0, 0.3};
  GaitObjectiveTerms t;
  for (int i = 0; i < p.size(); ++i) t.speed += std::pow((p(i) - targets[i]) / (1 + std::abs(targets[i])), 2);
  t.fall = 0.01 * std::sin(10 * p(0));
  // The controller handed over carries the same values.
  t.effort = 1e-3 * std::abs(setup.parameters.G_SOL - p(0));
  t.cost = t.speed + t.fall + t.effort;
  return t;
}

ControllerOptimizerOptions quietOptions(const std::string& dir, int threads, std::vector<std::string>* lines = nullptr) {
  ControllerOptimizerOptions o;
  o.out_dir = dir;
  o.threads = threads;
  auto mu = std::make_shared<std::mutex>();
  o.log = [lines, mu](const std::string& l) {
    std::lock_guard<std::mutex> lock(*mu);
    if (lines) lines->push_back(l);
  };
  return o;
}

TEST(ControllerOptimizer, ScenarioLoaderResolvesAndChecks) {
  const OptimizationScenario s = loadOptimizationScenario(src("models/scenarios/walk_1.25.yaml"));
  EXPECT_EQ(s.population_size, 16);
  EXPECT_EQ(s.simulation.integrator, IntegratorKind::SemiExplicitEuler2);
  EXPECT_EQ(s.simulation.accuracy, 1e-3);
  EXPECT_EQ(s.simulation.duration_s, 10.0);
  EXPECT_EQ(s.objective.target_speed_mps, 1.25);
  EXPECT_GE(s.free.size(), 40u);
  EXPECT_TRUE(fs::exists(s.model_path)) << s.model_path;
  try {
    parseOptimizationScenario(scenarioText(8, "  - {name: swing.G_TAA, step: 0.1}\n"), "bad.yaml",
                              src("models/scenarios"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("swing.G_TA"), std::string::npos) << m;
  }
  EXPECT_THROW(parseOptimizationScenario(scenarioText(8, "  - {name: swing.G_TA, step: 0.1, upper: 500}\n"),
                                         "bad.yaml", src("models/scenarios")),
               InputError);
}

TEST(ControllerOptimizer, SameResultWithOneAndTwoThreads) {
  const auto a = ControllerOptimizer(testScenario(), quietOptions(tmpDir("t1"), 1), synthetic).run();
  const auto b = ControllerOptimizer(testScenario(), quietOptions(tmpDir("t2"), 2), synthetic).run();
  EXPECT_EQ(a.generations, 6);
  EXPECT_EQ(a.evaluations, 48);
  EXPECT_EQ(a.cmaes_state, b.cmaes_state);
  EXPECT_EQ(a.best_cost, b.best_cost);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_LT(a.best_cost, a.history.front().generation_median);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].generation_median, b.history[i].generation_median);
    EXPECT_EQ(a.history[i].sigma, b.history[i].sigma);
  }
}

TEST(ControllerOptimizer, KillAndResumeEqualsUninterruptedRun) {
  const auto full = ControllerOptimizer(testScenario(), quietOptions(tmpDir("full"), 2), synthetic).run();
  const std::string dir = tmpDir("resumed");
  ControllerOptimizerOptions first = quietOptions(dir, 1);
  first.max_generations = 3;
  const auto part = ControllerOptimizer(testScenario(), first, synthetic).run();
  EXPECT_EQ(part.generations, 3);
  EXPECT_TRUE(fs::exists(dir + "/checkpoint.txt"));
  EXPECT_TRUE(fs::exists(dir + "/generations.csv"));
  // The best controller so far is a loadable controller file with provenance.
  const ControllerSetup best = loadControllerSetup(dir + "/best_controller.yaml");
  const Eigen::VectorXd p = physicalParameters(testScenario(), part.best_x);
  EXPECT_EQ(best.parameters.G_SOL, p(0));
  EXPECT_EQ(best.initial_state.joints_deg.at("hip_r"), p(3));
  EXPECT_NE(readFile(dir + "/best_controller.yaml").find("generation_found:"), std::string::npos);

  ControllerOptimizerOptions second = quietOptions(dir, 2);
  second.resume = true;
  const auto resumed = ControllerOptimizer(testScenario(), second, synthetic).run();
  EXPECT_EQ(resumed.generations, 6);
  expectSameRun(resumed, full);

  // Starting afresh over an existing run is refused.
  EXPECT_THROW(ControllerOptimizer(testScenario(), quietOptions(dir, 1), synthetic).run(), InputError);
  // A checkpoint of another scenario is refused.
  ControllerOptimizerOptions other = quietOptions(dir, 1);
  other.resume = true;
  EXPECT_THROW(ControllerOptimizer(testScenario(6), other, synthetic).run(), InputError);
  ControllerOptimizerOptions missing = quietOptions(tmpDir("missing"), 1);
  missing.resume = true;
  EXPECT_THROW(ControllerOptimizer(testScenario(), missing, synthetic).run(), InputError);
}

TEST(ControllerOptimizer, ResumeRefusesAChangedProblemAndSaysWhatChanged) {
  const std::string dir = tmpDir("resume_changed");
  ControllerOptimizerOptions first = quietOptions(dir, 1);
  first.max_generations = 1;
  ControllerOptimizer(testScenario(), first, synthetic).run();
  ControllerOptimizerOptions again = quietOptions(dir, 1);
  again.resume = true;
  auto refused = [&](const OptimizationScenario& s) -> std::string {
    try {
      ControllerOptimizer(s, again, synthetic).run();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  // A changed duration, target speed or effort weight once resumed silently and mixed two problems' costs.
  OptimizationScenario s = testScenario();
  s.simulation.duration_s = 0.5;
  EXPECT_NE(refused(s).find("simulation: see2/0.001/0.0008333333333333334/0.3/0.01 → see2/0.001/0.0008333333333333334/0.5/0.01"),
            std::string::npos) << refused(s);
  s = testScenario();
  s.objective.target_speed_mps = 1.5;
  EXPECT_NE(refused(s).find("objective: 1.25/"), std::string::npos) << refused(s);
  s = testScenario();
  s.objective.w_M = 5;
  EXPECT_NE(refused(s).find("objective:"), std::string::npos);
  s = testScenario();
  s.initial_controller.parameters.G_GAS += 0.1;  // a fixed (not free) parameter of the initial controller
  EXPECT_NE(refused(s).find("initial_controller:"), std::string::npos) << refused(s);
  s = testScenario();
  s.robust_to.push_back(s.simulation);
  s.robust_to.back().fixed_step_s /= 2;
  const std::string withRobust = refused(s);
  s.robust_cost = RobustCost::kMean;  // how the robust_to runs combine changes the cost too
  EXPECT_NE(refused(s).find("/mean"), std::string::npos) << refused(s);
  EXPECT_EQ(withRobust.find("/mean"), std::string::npos) << withRobust;
  // The same problem resumes.
  again.max_generations = 2;
  EXPECT_EQ(ControllerOptimizer(testScenario(), again, synthetic).run().generations, 2);
}

TEST(ControllerOptimizer, ResumeRefusesAHandEditedCheckpointAndAcceptsOneWithoutChecksum) {
  const std::string dir = tmpDir("checkpoint_checksum");
  ControllerOptimizerOptions first = quietOptions(dir, 1);
  first.max_generations = 1;
  ControllerOptimizer(testScenario(), first, synthetic).run();
  const std::string path = dir + "/checkpoint.txt";
  const std::string original = readFile(path);
  // The last line is the checksum of everything before it.
  const std::size_t last = original.rfind('\n', original.size() - 2) + 1;
  ASSERT_EQ(original.compare(last, 17, "checksum-fnv1a64 "), 0) << original.substr(last);
  EXPECT_EQ(original.substr(last + 17, 16), textHash(original.substr(0, last)));

  ControllerOptimizerOptions again = quietOptions(dir, 1);
  again.resume = true;
  again.max_generations = 2;
  // A hand edit (one digit of the generation count) is refused, naming the file.
  std::string edited = original;
  edited.replace(edited.find("\ngeneration 1\n"), 14, "\ngeneration 2\n");
  std::ofstream(path) << edited;
  try {
    ControllerOptimizer(testScenario(), again, synthetic).run();
    FAIL() << "an edited checkpoint was resumed";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ": checksum mismatch", 0), 0u) << m;
    EXPECT_NE(m.find("edited by hand or damaged"), std::string::npos) << m;
  }
  // An older checkpoint (no checksum line) resumes, with a warning.
  std::ofstream(path) << original.substr(0, last);
  std::vector<std::string> lines;
  ControllerOptimizerOptions old = quietOptions(dir, 1, &lines);
  old.resume = true;
  old.max_generations = 2;
  EXPECT_EQ(ControllerOptimizer(testScenario(), old, synthetic).run().generations, 2);
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
    return l.find("warning: ") != std::string::npos && l.find("has no checksum line") != std::string::npos;
  }));
  // The checkpoint it wrote has one again.
  EXPECT_NE(readFile(path).find("\nchecksum-fnv1a64 "), std::string::npos);
}

TEST(ControllerOptimizer, RemovesStaleTemporaryFilesAtTheStart) {
  const std::string dir = tmpDir("stale_temporaries");
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a PID that no longer runs
  const std::string stale = dir + "/checkpoint.txt.tmp." + std::to_string(child);
  std::ofstream(stale) << "half a checkpoint";
  std::vector<std::string> lines;
  ControllerOptimizerOptions o = quietOptions(dir, 1, &lines);
  o.max_generations = 1;
  ControllerOptimizer(testScenario(), o, synthetic).run();
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [&](const std::string& l) {
    return l == "[optimize] removed a stale temporary file " + stale;
  }));
}

TEST(ControllerOptimizer, ZeroGenerationsAreRefusedForANewRunAndAcceptedOnResume) {
  auto refusal = [](const OptimizationScenario& s, const ControllerOptimizerOptions& o) -> std::string {
    try {
      ControllerOptimizer(s, o, synthetic).run();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  // From the command line: the message names the option; nothing is created.
  const std::string dir = tmpDir("zero_generations") + "/out";
  ControllerOptimizerOptions o = quietOptions(dir, 1);
  o.max_generations = 0;
  EXPECT_EQ(refusal(testScenario(), o).rfind("--max-generations 0: a new run needs at least 1 generation", 0), 0u)
      << refusal(testScenario(), o);
  EXPECT_FALSE(fs::exists(dir));
  // From the scenario file: the message names the file, line and key.
  std::string text = scenarioText(8);
  text.replace(text.find("max_generations: 6"), 18, "max_generations: 0");
  const OptimizationScenario zero = parseOptimizationScenario(text, "zero.yaml", src("models/scenarios"));
  const std::string m = refusal(zero, quietOptions(dir, 1));
  EXPECT_EQ(m.rfind("zero.yaml:", 0), 0u) << m;
  EXPECT_NE(m.find(": key 'cmaes.max_generations': 0: a new run needs at least 1 generation"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(dir));
  // Resuming with 0 reports the checkpoint's best (its files exist) and runs nothing more.
  ControllerOptimizerOptions first = quietOptions(dir, 1);
  first.max_generations = 1;
  const auto one = ControllerOptimizer(testScenario(), first, synthetic).run();
  ControllerOptimizerOptions resume = quietOptions(dir, 1);
  resume.resume = true;
  resume.max_generations = 0;
  const auto again = ControllerOptimizer(testScenario(), resume, synthetic).run();
  EXPECT_EQ(again.generations, 1);
  EXPECT_EQ(again.best_cost, one.best_cost);
  EXPECT_TRUE(fs::exists(dir + "/best_controller.yaml"));
}

TEST(ControllerOptimizer, FailedEvaluationsGetTheWorstCostAndTheRunContinues) {
  std::vector<std::string> lines;
  int calls = 0;
  std::mutex mu;
  auto flaky = [&](const Eigen::VectorXd& p, const ControllerSetup& s) {
    int k;
    {
      std::lock_guard<std::mutex> lock(mu);
      k = calls++;
    }
    (void)k;
    if (p(0) > 1.25) throw std::runtime_error("synthetic crash");
    GaitObjectiveTerms t = synthetic(p, s);
    if (p(1) > 6.5) t.cost = std::nan("");
    return t;
  };
  const auto r = ControllerOptimizer(testScenario(), quietOptions(tmpDir("fail"), 2, &lines), flaky).run();
  EXPECT_EQ(r.generations, 6);
  int failures = 0;
  for (const auto& h : r.history) failures += h.failures;
  EXPECT_GT(failures, 0);
  EXPECT_LT(failures, 48);
  EXPECT_TRUE(std::isfinite(r.best_cost));
  EXPECT_LT(r.best_cost, 1e6);
  bool crash = false, nan = false;
  for (const auto& l : lines) {
    crash = crash || l.find("synthetic crash") != std::string::npos;
    nan = nan || l.find("non-finite cost") != std::string::npos;
  }
  EXPECT_TRUE(crash);
  EXPECT_TRUE(nan);
  for (const auto& h : r.history) EXPECT_LE(h.generation_median, 1e6);
}

TEST(ControllerOptimizer, RealWalkerEvaluationIsFinite) {
  const OptimizationScenario s = testScenario();
  const ModelDescription model = loadModelDescription(s.model_path);
  const GaitObjective objective(s.objective, model.totalMass(), s.simulation.duration_s);
  EXPECT_NEAR(objective.effortWeight(), 0.004 / model.totalMass(), 1e-15);
  const GaitObjectiveTerms t = evaluateController(model, s.initial_controller, s.simulation, objective);
  EXPECT_FALSE(t.failed) << t.status << ": " << t.message;
  EXPECT_TRUE(std::isfinite(t.cost));
  EXPECT_NEAR(t.cost, t.speed + t.fall + t.effort + t.cot, 1e-9 * std::abs(t.cost));
  EXPECT_GT(t.effort, 0);
  EXPECT_NEAR(t.simulated_time_s, 0.3, 0.02);
  // The same through the optimizer's own evaluation (one generation of two samples).
  OptimizationScenario tiny = parseOptimizationScenario(
      "format: bioloco-scenario/1\nmodel: ../gh2010_walker.yaml\ncontroller: ../controllers/gh2010_walk.yaml\n"
      "simulation: {duration_s: 0.2, integrator: see2}\nobjective: {target_speed_mps: 1.25}\n"
      "cmaes: {population_size: 2, max_generations: 1}\nfree:\n  - {name: stance.G_SOL, step: 0.05}\n",
      "tiny.yaml", src("models/scenarios"));
  const auto r = ControllerOptimizer(tiny, quietOptions(tmpDir("real"), 2)).run();
  EXPECT_EQ(r.evaluations, 2);
  EXPECT_FALSE(r.best_terms.failed) << r.best_terms.message;
  EXPECT_TRUE(std::isfinite(r.best_cost));
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

std::string robustScenario(const std::string& robust, const std::string& robustCost = "") {
  return "format: bioloco-scenario/1\nmodel: ../gh2010_walker.yaml\ncontroller: ../controllers/walk_1.25_default.yaml\n"
         "simulation:\n  duration_s: 0.5\n" + robustCost + "  robust_to:\n" + robust +
         "objective: {target_speed_mps: 1.25, failure_cost: 1.0e+6}\ncmaes: {population_size: 4, max_generations: 1}\n"
         "free:\n  - {name: stance.G_SOL, step: 0.1}\n";
}

TEST(ControllerOptimizer, RobustToTakesTheWorstIntegratorSetting) {
  const std::string base = src("models/scenarios");
  // Parsing: defaults fill what an entry leaves out; the main setting is the simulate default (fixed 1/1200 s).
  const OptimizationScenario s = parseOptimizationScenario(
      robustScenario("    - {integrator: see2}\n    - {integrator: fixed_see, fixed_step_s: 0.0004}\n"), "r.yaml", base);
  ASSERT_EQ(s.robust_to.size(), 2u);
  EXPECT_EQ(s.robust_to[0].integrator, IntegratorKind::SemiExplicitEuler2);
  EXPECT_EQ(s.robust_to[0].accuracy, 1e-3);
  EXPECT_EQ(s.robust_to[1].fixed_step_s, 0.0004);
  EXPECT_EQ(s.robust_to[1].duration_s, 0.5);
  try {
    parseOptimizationScenario(robustScenario("    - {integrator: euler}\n"), "r.yaml", base);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r.yaml:7:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("euler"), std::string::npos) << e.what();
  }
  // Behaviour: the shipped controller walks 0.5 s at 1/1200 s and at 1/2400 s; a 1/100 s step (the largest
  // accepted; the 5 ms hip delay caps it at 1/200 s) breaks it, and that run's terms are the sample's.
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(1);
  const ControllerOptimizer plain(parseOptimizationScenario(robustScenario("    []\n"), "r.yaml", base),
                                  quietOptions(tmpDir("robust_plain"), 1));
  const ControllerOptimizer fine(
      parseOptimizationScenario(robustScenario("    - {integrator: fixed_see, fixed_step_s: 0.000416666666666667}\n"),
                                "r.yaml", base),
      quietOptions(tmpDir("robust_fine"), 1));
  const ControllerOptimizer coarse(
      parseOptimizationScenario(robustScenario("    - {integrator: fixed_see, fixed_step_s: 0.01}\n"), "r.yaml", base),
      quietOptions(tmpDir("robust_coarse"), 1));
  const GaitObjectiveTerms a = plain.evaluateSample(x0), b = fine.evaluateSample(x0), c = coarse.evaluateSample(x0);
  EXPECT_EQ(a.status, "ok");
  EXPECT_EQ(b.status, "ok");
  EXPECT_GE(b.cost, a.cost);
  EXPECT_NE(c.status, "ok");
  EXPECT_GT(c.cost, 10 * a.cost);
}

TEST(ControllerOptimizer, InitialSetsStartingValuesOfFreeParameters) {
  const std::string base = src("models/scenarios");
  const std::string head =
      gSolScenario("{duration_s: 0.5}", "{target_speed_mps: 3}", "{population_size: 4, max_generations: 1}");
  const OptimizationScenario s =
      parseOptimizationScenario(head + "initial: {stance.G_SOL: 2.5, initial_state.pelvis_vx_mps: 3.05}\n", "i.yaml", base);
  ASSERT_EQ(s.free.size(), 1u);
  EXPECT_EQ(s.free[0].initial, 2.5);  // p0 of the search
  EXPECT_EQ(ReflexControllerParameterSpace::get(s.initial_controller, "initial_state.pelvis_vx_mps"), 3.05);
  EXPECT_NE(test::inputErrorOf([&] { parseOptimizationScenario(head + "fixed: {stance.G_SOL: 2.5}\n", "i.yaml", base); })
                .find("'stance.G_SOL' is both fixed and free"),
            std::string::npos);
  const std::string negative =
      test::inputErrorOf([&] { parseOptimizationScenario(head + "initial: {stance.G_SOL: -1}\n", "i.yaml", base); });
  EXPECT_NE(negative.find("i.yaml:9:25: key 'initial.stance.G_SOL'"), std::string::npos) << negative;
}

TEST(ControllerOptimizer, RobustCostMeanAveragesEveryRun) {
  const std::string base = src("models/scenarios");
  const std::string coarse = "    - {integrator: fixed_see, fixed_step_s: 0.01}\n";
  const ControllerOptimizer plain(parseOptimizationScenario(robustScenario("    []\n"), "r.yaml", base),
                                  quietOptions(tmpDir("robust_mean_plain"), 1));
  const ControllerOptimizer worst(parseOptimizationScenario(robustScenario(coarse), "r.yaml", base),
                                  quietOptions(tmpDir("robust_mean_worst"), 1));
  const ControllerOptimizer mean(
      parseOptimizationScenario(robustScenario(coarse, "  robust_cost: mean\n"), "r.yaml", base),
      quietOptions(tmpDir("robust_mean_mean"), 1));
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(1);
  const GaitObjectiveTerms a = plain.evaluateSample(x0), c = worst.evaluateSample(x0), m = mean.evaluateSample(x0);
  ASSERT_EQ(a.status, "ok");
  ASSERT_NE(c.status, "ok");  // the 1/100 s run fails (previous test)
  // Every term is the mean of the two runs; the status and message are the costliest run's.
  EXPECT_NEAR(m.cost, 0.5 * (a.cost + c.cost), 1e-9 * c.cost);
  EXPECT_NEAR(m.simulated_time_s, 0.5 * (a.simulated_time_s + c.simulated_time_s), 1e-12);
  EXPECT_NEAR(m.speed, 0.5 * (a.speed + c.speed), 1e-9 * (1 + c.speed));
  EXPECT_EQ(m.status, c.status);
  EXPECT_NE(m.message.find("with fixed_see 0.01"), std::string::npos) << m.message;
  EXPECT_LT(m.cost, c.cost);  // unlike worst_when_walking, a sample is not ranked by its worst run alone
  // Bad values name the key; `mean` without robust_to settings is refused.
  EXPECT_NE(test::inputErrorOf([&] {
              parseOptimizationScenario(robustScenario(coarse, "  robust_cost: best\n"), "r.yaml", base);
            }).find("r.yaml:6:16: key 'simulation.robust_cost'"),
            std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] {
              parseOptimizationScenario(robustScenario("    []\n", "  robust_cost: mean\n"), "r.yaml", base);
            }).find("needs robust_to"),
            std::string::npos);
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

std::string pushScenario(const std::string& components) {
  return gSolScenario("{duration_s: 1.5}", "{target_speed_mps: 1.25, failure_cost: 1.0e+6}",
                      "{population_size: 2, max_generations: 1}") + components;
}

TEST(ControllerOptimizer, ScenarioComponentsActOnEverySample) {
  const std::string base = src("models/scenarios");
  const OptimizationScenario plain = parseOptimizationScenario(pushScenario(""), "p.yaml", base);
  // A 600 N backward shove of the HAT for 0.4 s from 0.5 s: the shipped walker falls.
  const OptimizationScenario pushed = parseOptimizationScenario(
      pushScenario("components:\n  - {type: push, body: hat, force_N: 600, duration_s: 0.4, "
                   "pushes: [{start_s: 0.5, direction_deg: 180}]}\n"),
      "p.yaml", base);
  ASSERT_EQ(pushed.components.size(), 1);
  const ModelDescription model = loadModelDescription(plain.model_path);
  const GaitObjective objective(plain.objective, model.totalMass(), plain.simulation.duration_s);
  const GaitObjectiveTerms a = evaluateController(model, plain.initial_controller, plain.simulation, objective);
  const GaitObjectiveTerms b =
      evaluateController(model, pushed.initial_controller, pushed.simulation, objective, pushed.components.factories());
  EXPECT_EQ(a.status, "ok") << a.message;
  EXPECT_EQ(b.status, "fell") << b.message;
  EXPECT_GT(b.fall, 0.0);
  EXPECT_GT(b.cost, a.cost);
  // The optimizer's own evaluation uses them too.
  const auto r = ControllerOptimizer(pushed, quietOptions(tmpDir("pushed"), 1)).run();
  EXPECT_GT(r.best_terms.fall, 0.0);
}

TEST(ControllerOptimizer, AScenarioComponentNamingABodyTheModelLacksFailsAtTheStart) {
  const OptimizationScenario s = parseOptimizationScenario(
      pushScenario("components:\n  - {type: push, body: torso, force_N: 100, duration_s: 0.4, pushes: []}\n"),
      "bad_push.yaml", src("models/scenarios"));
  try {
    ControllerOptimizer(s, quietOptions(tmpDir("bad_push"), 1));
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad_push.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("components[0].body"), std::string::npos) << m;
    EXPECT_NE(m.find("torso"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

TEST(ControllerOptimizer, FixedValuesAreSetInTheInitialControllerAndChecked) {
  const std::string base = src("models/scenarios");
  const OptimizationScenario s = parseOptimizationScenario(
      pushScenario("fixed: {delays_s.hip: 0, delays_s.knee: 0, delays_s.ankle: 0, delays_s.contact: 0}\n"), "f.yaml",
      base);
  EXPECT_EQ(s.initial_controller.parameters.delay_hip_s, 0.0);
  EXPECT_EQ(s.initial_controller.parameters.delay_ankle_s, 0.0);
  EXPECT_EQ(s.initial_controller.parameters.delay_contact_s, 0.0);
  try {
    parseOptimizationScenario(pushScenario("fixed: {delays_s.hips: 0}\n"), "f.yaml", base);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("f.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("fixed.delays_s.hips"), std::string::npos) << m;
    EXPECT_NE(m.find("delays_s.hip"), std::string::npos) << m;  // did you mean
  }
  EXPECT_THROW(parseOptimizationScenario(pushScenario("fixed: {delays_s.hip: 5}\n"), "f.yaml", base), InputError);
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

// The paper also optimizes the §4.4 PD parameters: scenario names `components.<component>.<path>`, `also:` for a
// symmetric pair, and best_composition.yaml with the values of the best sample.
TEST(ControllerOptimizer, ComponentParametersAreFreeAndTheBestCompositionCarriesThem) {
  const std::string text =
      "format: bioloco-scenario/1\nmodel: ../humanoid3d.yaml\ncontroller: ../controllers/walk_1.25_default.yaml\n"
      "components:\n  - {type: include, file: ../controllers/humanoid3d_walk_posture.yaml}\n"
      "simulation: {duration_s: 0.15}\nobjective: {target_speed_mps: 1.25, failure_cost: 1.0e+6}\n"
      "cmaes: {population_size: 4, max_generations: 2, sigma: 1}\nfree:\n"
      "  - {name: components.arms.alpha_arm, step: 0.1, lower: -1, upper: 1}\n"
      "  - name: components.out_of_plane.servos.hip_adduction_r.swing_balance.c_d_rad_per_m\n"
      "    also: [components.out_of_plane.servos.hip_adduction_l.swing_balance.c_d_rad_per_m]\n"
      "    step: 0.2\n    lower: -3\n    upper: 3\n"
      "  - {name: stance.G_SOL, step: 0.1}\n";
  const OptimizationScenario s = parseOptimizationScenario(text, "h3.yaml", src("models/scenarios"));
  ASSERT_EQ(s.free.size(), 3u);
  EXPECT_EQ(s.free[0].initial, -0.25);
  EXPECT_EQ(s.free[1].initial, 0.5);
  Eigen::VectorXd p(3);
  p << -0.6, 1.5, 1.0;
  const ControllerComponentList l = componentsAt(s, p);
  EXPECT_EQ(l.get("arms", "alpha_arm"), -0.6);
  EXPECT_EQ(l.get("out_of_plane", "servos.hip_adduction_r.swing_balance.c_d_rad_per_m"), 1.5);
  EXPECT_EQ(l.get("out_of_plane", "servos.hip_adduction_l.swing_balance.c_d_rad_per_m"), 1.5);  // also:
  EXPECT_EQ(ReflexControllerParameterSpace::get(controllerAt(s, p), "stance.G_SOL"), 1.0);
  const std::string dir = tmpDir("component_free");
  const auto r = ControllerOptimizer(s, quietOptions(dir, 2)).run();
  const ControllerDescription best = loadControllerDescription(dir + "/best_composition.yaml");
  ASSERT_EQ(best.components.size(), 3u);  // the reflex file and the two posture components
  const GaitSimulation sim(loadModelDescription(s.model_path), best);
  const auto& arms = dynamic_cast<const ArmSwing&>(sim.controllers().component(2));
  EXPECT_EQ(arms.parameters().alpha_arm, r.best_parameters(0));
  EXPECT_EQ(best.initial_state.pelvis_vx_mps, s.initial_controller.initial_state.pelvis_vx_mps);
  // Bounds are required for component parameters, and unknown names are reported.
  EXPECT_THROW(parseOptimizationScenario(
                   text.substr(0, text.find("free:")) + "free:\n  - {name: components.arms.alpha_arm, step: 0.1}\n",
                   "nobounds.yaml", src("models/scenarios")),
               InputError);
  EXPECT_THROW(parseOptimizationScenario(text.substr(0, text.find("free:")) +
                                             "free:\n  - {name: components.arm.alpha_arm, step: 0.1, lower: -1, upper: 1}\n",
                                         "badname.yaml", src("models/scenarios")),
               InputError);
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

// A scenario may scale MTU strengths on its model (a continuation towards a weakness experiment).
TEST(ControllerOptimizer, ScenarioStrengthScalesTheModelsMuscles) {
  const std::string base = src("models/scenarios");
  const std::string head = gSolScenario("{duration_s: 2}", "{target_speed_mps: 1.25, failure_cost: 1.0e+6}",
                                        "{population_size: 2, max_generations: 1}");
  const OptimizationScenario plain = parseOptimizationScenario(head, "plain.yaml", base);
  const OptimizationScenario weak = parseOptimizationScenario(head + "strength: {HAM: 0.05, GLU: 0.05}\n", "weak.yaml", base);
  EXPECT_TRUE(plain.strength_yaml.empty());
  ASSERT_FALSE(weak.strength_yaml.empty());
  const auto a = ControllerOptimizer(plain, quietOptions(tmpDir("strength_plain"), 1)).run();
  const std::string weakDir = tmpDir("strength_weak");
  const auto b = ControllerOptimizer(weak, quietOptions(weakDir, 1)).run();
  EXPECT_NE(a.best_terms.cost, b.best_terms.cost);  // the hip extensors at 5 %: another walk (or a fall)
  const std::string best = readFile(weakDir + "/best_controller.yaml");
  EXPECT_NE(best.find("strength:"), std::string::npos) << best.substr(0, 2000);
  EXPECT_NE(best.find("HAM: 0.05"), std::string::npos);
  try {
    parseOptimizationScenario(head + "strength: {HAMS: 0.5}\n", "bad_strength.yaml", base);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad_strength.yaml:9:"), std::string::npos) << m;
    EXPECT_NE(m.find("HAMS"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

// Every shipped scenario loads: its model, initial controller, components and free parameters exist and fit.
TEST(ShippedScenarios, EveryScenarioUnderModelsScenariosLoads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(src("models/scenarios"))) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadOptimizationScenario(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 17);
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {

/** A stop requested after `after` evaluations (counted over the run, any thread). */
struct StopAfter {
  std::atomic<bool> flag{false};
  std::atomic<int> evaluations{0};
  int after = 0;
  ControllerEvaluation evaluation() {
    return [this](const Eigen::VectorXd& p, const ControllerSetup& setup) {
      if (++evaluations > after) flag.store(true);
      return synthetic(p, setup);
    };
  }
};

TEST(ControllerOptimizer, AStopAfterGenerationOneResumesToTheUninterruptedResult) {
  const auto full = ControllerOptimizer(testScenario(), quietOptions(tmpDir("stop_full"), 1), synthetic).run();
  const std::string dir = tmpDir("stop_after_1");
  std::atomic<bool> stop{false};
  ControllerOptimizerOptions first = quietOptions(dir, 2);
  first.stop_requested = &stop;
  std::vector<std::string> lines;
  first.log = [&](const std::string& l) {
    lines.push_back(l);
    if (l.find("gen 1/") != std::string::npos) stop.store(true);  // as a Ctrl-C right after generation 1
  };
  const auto part = ControllerOptimizer(testScenario(), first, synthetic).run();
  EXPECT_EQ(part.stop_reason, "interrupted");
  EXPECT_EQ(part.generations, 1);
  EXPECT_EQ(part.evaluations, 8);
  EXPECT_NE(lines.back().find("interrupted before generation 2"), std::string::npos) << lines.back();
  ControllerOptimizerOptions second = quietOptions(dir, 1);
  second.resume = true;
  expectSameRun(ControllerOptimizer(testScenario(), second, synthetic).run(), full);
}

TEST(ControllerOptimizer, AStopDuringAGenerationDiscardsItAndResumesExactly) {
  const auto full = ControllerOptimizer(testScenario(), quietOptions(tmpDir("stop_mid_full"), 1), synthetic).run();
  for (const int after : {3, 8 + 5}) {  // during generation 1 (a new run: a generation-0 checkpoint), during 2
    const std::string dir = tmpDir("stop_mid_" + std::to_string(after));
    StopAfter stop;
    stop.after = after;
    ControllerOptimizerOptions first = quietOptions(dir, 2);
    first.stop_requested = &stop.flag;
    const auto part = ControllerOptimizer(testScenario(), first, stop.evaluation()).run();
    EXPECT_EQ(part.stop_reason, "interrupted");
    EXPECT_EQ(part.generations, after / 8);  // the generation in progress is not counted
    EXPECT_EQ(part.evaluations, 8 * (after / 8));
    const std::string checkpoint = readFile(dir + "/checkpoint.txt");
    EXPECT_NE(checkpoint.find("\ngeneration " + std::to_string(after / 8) + "\n"), std::string::npos) << checkpoint;
    EXPECT_EQ(fs::exists(dir + "/best_controller.yaml"), after >= 8);
    ControllerOptimizerOptions second = quietOptions(dir, 2);
    second.resume = true;
    expectSameRun(ControllerOptimizer(testScenario(), second, synthetic).run(), full);
  }
}

TEST(ControllerOptimizer, AStopEndsTheRunningSimulationsOfAGeneration) {
  // Real walker samples of 1000 s each: without the flag reaching the simulations this would take an hour.
  OptimizationScenario s = parseOptimizationScenario(
      "format: bioloco-scenario/1\nmodel: ../gh2010_walker.yaml\ncontroller: ../controllers/walk_1.25_default.yaml\n"
      "simulation: {duration_s: 1000}\nobjective: {target_speed_mps: 1.25}\n"
      "cmaes: {population_size: 2, max_generations: 1}\nfree:\n  - {name: stance.G_SOL, step: 1.0e-6}\n",
      "long.yaml", src("models/scenarios"));  // a tiny step: the samples walk (G_SOL +-0.05 fell at 2.3 s)
  std::atomic<bool> stop{false};
  std::vector<std::string> lines;
  ControllerOptimizerOptions o = quietOptions(tmpDir("stop_real"), 2, &lines);
  o.stop_requested = &stop;
  ControllerOptimizer optimizer(s, o);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the two samples are running by then
    stop.store(true);
  });
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = optimizer.run();
  stopper.join();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
  EXPECT_EQ(r.stop_reason, "interrupted");
  EXPECT_EQ(r.generations, 0);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("interrupted during generation 1"), std::string::npos) << lines.back();
}

}  // namespace
}  // namespace bioloco

namespace bioloco {
namespace {
// The per-generation callback (the Python module's `callback`): false stops the run after that generation's files,
// and a resume continues it exactly.
TEST(ControllerOptimizer, APerGenerationCallbackStopsTheRunAndResumeContinuesIt) {
  const auto full = ControllerOptimizer(testScenario(), quietOptions(tmpDir("cb_full"), 1), synthetic).run();
  const std::string dir = tmpDir("cb_stopped");
  ControllerOptimizerOptions o = quietOptions(dir, 2);
  std::vector<int> seen;
  o.on_generation = [&](const GenerationRecord& g) {
    seen.push_back(g.generation);
    return g.generation < 2;
  };
  const auto stopped = ControllerOptimizer(testScenario(), o, synthetic).run();
  EXPECT_EQ(stopped.stop_reason, "callback");
  EXPECT_EQ(stopped.generations, 2);
  EXPECT_EQ(seen, (std::vector<int>{1, 2}));
  ControllerOptimizerOptions more = quietOptions(dir, 2);
  more.resume = true;
  const auto resumed = ControllerOptimizer(testScenario(), more, synthetic).run();
  EXPECT_EQ(resumed.generations, full.generations);
  EXPECT_EQ(resumed.cmaes_state, full.cmaes_state);
  EXPECT_EQ(resumed.best_cost, full.best_cost);
}

// Paper names resolve to the file's dotted keys; setInRange refuses what the loader would.
TEST(ReflexControllerParameterSpace, PaperNamesResolveAndSetInRangeChecks) {
  ControllerSetup s = loadControllerSetup(src("models/controllers/walk_1.25_default.yaml"));
  EXPECT_EQ(ReflexControllerParameterSpace::resolveName(s, "G_SOL"), "stance.G_SOL");
  EXPECT_EQ(ReflexControllerParameterSpace::resolveName(s, "G_TA"), "stance.G_TA");
  EXPECT_EQ(ReflexControllerParameterSpace::resolveName(s, "G_TA (swing)"), "swing.G_TA");
  EXPECT_EQ(ReflexControllerParameterSpace::resolveName(s, "swing.d_SP"), "swing.d_SP");
  EXPECT_EQ(ReflexControllerParameterSpace::resolveName(s, "joints_deg.hip_r"), "initial_state.joints_deg.hip_r");
  try {
    ReflexControllerParameterSpace::resolveName(s, "G_SOLL");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean: stance.G_SOL"), std::string::npos) << e.what();
  }
  ReflexControllerParameterSpace::setInRange(s, "stance.G_SOL", 2.5);
  EXPECT_EQ(ReflexControllerParameterSpace::get(s, "stance.G_SOL"), 2.5);
  EXPECT_THROW(ReflexControllerParameterSpace::setInRange(s, "stance.G_SOL", 1e9), InputError);
  EXPECT_THROW(ReflexControllerParameterSpace::setInRange(s, "stance.G_SOL", std::nan("")), InputError);
}
}  // namespace
}  // namespace bioloco
