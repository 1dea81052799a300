// A clean stop on request (issue #15): SimulationOptions::stop_requested ends a run at a chunk boundary with a
// complete partial record (status interrupted), and `bioloco simulate` / `bioloco optimize` turn SIGINT into that
// stop and exit with 130.
//   ./build/tests/bioloco_tests --gtest_filter='InterruptedRun*:InterruptCommand*'
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "../support/TestFiles.h"
#include "bioloco/analysis/ValidationReport.h"
#include "bioloco/simulation/GaitResult.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {
namespace {

using test::readFile;
using test::sourcePath;

GaitSimulation walker() {
  return GaitSimulation(sourcePath("models/gh2010_walker.yaml"), sourcePath("models/controllers/walk_1.25_default.yaml"));
}

/** Writes a result folder as `bioloco simulate` does and reads it back. */
GaitResult writeAndLoad(const std::string& name, const GaitSimulation& sim, const SimulationSummary& s,
                        const CsvTable& ts, const SimulationOptions& o) {
  const std::string dir = test::freshOutputDir(name);
  writeResultFolder(dir, &ts,
                    makeResultSummary(s, sourcePath("models/gh2010_walker.yaml"),
                                      sourcePath("models/controllers/walk_1.25_default.yaml"), o));
  return loadGaitResult(dir);
}

TEST(InterruptedRun, AFlagSetBeforeTheStartGivesAnEmptyInterruptedRecord) {
  const GaitSimulation sim = walker();
  const std::atomic<bool> stop{true};
  SimulationOptions o;
  o.duration_s = 5;
  o.stop_requested = &stop;
  CsvTable ts(sim.timeSeriesColumns());
  const SimulationSummary s = sim.run(o, &ts);
  EXPECT_EQ(s.status, "interrupted");
  EXPECT_NE(s.reason.find("interrupted at t = 0.000000 s of 5.000000 s"), std::string::npos) << s.reason;
  EXPECT_EQ(s.simulated_time_s, 0.0);
  EXPECT_EQ(s.distance_m, 0.0);
  EXPECT_EQ(ts.rows(), 1u);  // the initial state
  const GaitResult back = writeAndLoad("interrupted_at_start", sim, s, ts, o);
  EXPECT_EQ(back.summary.run.status, "interrupted");
  EXPECT_EQ(back.table.rows(), 1u);
}

TEST(InterruptedRun, AFlagSetFromAnotherThreadEndsTheRunWithAReadablePartialRecord) {
  const GaitSimulation sim = walker();
  std::atomic<bool> stop{false};
  SimulationOptions o;
  o.duration_s = 1000;  // would take minutes
  o.stop_requested = &stop;
  CsvTable ts(sim.timeSeriesColumns());
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop.store(true);
  });
  const auto t0 = std::chrono::steady_clock::now();
  const SimulationSummary s = sim.run(o, &ts);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stopper.join();
  EXPECT_LT(wall_s, 5.0);
  EXPECT_EQ(s.status, "interrupted") << s.reason;
  EXPECT_GT(s.simulated_time_s, 0.0);
  EXPECT_LT(s.simulated_time_s, 1000.0);
  // Every record interval up to the stop is there, and the summary describes the same span.
  ASSERT_GE(ts.rows(), 2u);
  EXPECT_NEAR(ts.at(ts.rows() - 1, 0), s.simulated_time_s, 1e-9);
  EXPECT_NEAR(static_cast<double>(ts.rows() - 1), s.simulated_time_s / o.record_interval_s, 1e-6);
  EXPECT_GT(s.distance_m, 0.0);
  EXPECT_GT(s.metabolic_energy_J, 0.0);
  const GaitResult back = writeAndLoad("interrupted_by_thread", sim, s, ts, o);
  EXPECT_EQ(back.summary.run.status, "interrupted");
  EXPECT_NEAR(back.summary.run.simulated_time_s, s.simulated_time_s, 1e-9);  // summary.yaml: 10 digits
  EXPECT_EQ(back.table.rows(), ts.rows());
}

TEST(InterruptedRun, AnUnsetFlagChangesNothing) {
  const GaitSimulation sim = walker();
  const std::atomic<bool> stop{false};
  SimulationOptions o;
  o.duration_s = 0.2;
  const SimulationSummary plain = sim.run(o);
  o.stop_requested = &stop;
  const SimulationSummary flagged = sim.run(o);
  EXPECT_EQ(flagged.status, "ok");
  EXPECT_EQ(flagged.distance_m, plain.distance_m);
  EXPECT_EQ(flagged.integrator_steps, plain.integrator_steps);
}

TEST(InterruptedRun, AStoppedRunIsScoredWithAWarningThatItStoppedEarly) {
  const GaitSimulation sim = walker();
  SimulationOptions o;
  o.duration_s = 100;
  o.max_integrator_steps = 8 * 1200;  // a deterministic early stop at 8 s (1/1200 s steps; 5 s transient)
  CsvTable ts(sim.timeSeriesColumns());
  const SimulationSummary s = sim.run(o, &ts);
  ASSERT_EQ(s.status, "over_budget") << s.reason;
  const GaitResult back = writeAndLoad("stopped_early_scored", sim, s, ts, o);
  ValidationOptions v;
  v.plots = false;
  std::vector<ResultValidation> results = {validateResult(back.dir, v)};
  EXPECT_GE(results[0].cycles, 1);
  const ReportOutput out = writeValidationReport(results, v, test::freshOutputDir("stopped_early_report"));
  bool warned = false;
  for (const std::string& w : out.warnings) warned = warned || w.find("stopped early (status over_budget)") != std::string::npos;
  EXPECT_TRUE(warned);
}

/** Starts `bioloco ARGS` with stderr to `log`; returns its PID (the shell execs bioloco, so the PID is bioloco's). */
pid_t startCli(const std::string& args, const std::string& log) {
  const std::string cmd = "exec " + std::string(BIOLOCO_BINARY_DIR) + "/tools/bioloco " + args + " > /dev/null 2> " + log;
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

/** Waits until `log` holds `text` (true) or `timeout_s` passed (false). */
bool waitForLog(const std::string& log, const std::string& text, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (readFile(log).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

int exitStatus(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST(InterruptCommand, SigintOrSigtermStopsSimulateWithAPartialRecordAndExitStatus130) {
  for (const int signal : {SIGINT, SIGTERM}) {
    const std::string out = test::freshOutputDir("cli_signal_simulate_" + std::to_string(signal));
    const std::string log = out + "/stderr.log";
    const pid_t pid = startCli("simulate " + sourcePath("models/gh2010_walker.yaml") + " --controller " +
                                   sourcePath("models/controllers/walk_1.25_default.yaml") +
                                   " --duration 1000 --out " + out + "/run",
                               log);
    ASSERT_TRUE(waitForLog(log, "[simulate] ", 60)) << readFile(log);  // the header: the handlers are installed
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ASSERT_EQ(kill(pid, signal), 0);
    EXPECT_EQ(exitStatus(pid), 130) << readFile(log);
    EXPECT_NE(readFile(log).find("interrupted by a signal"), std::string::npos) << readFile(log);
    EXPECT_EQ(readFile(log).find("[simulate] t = "), std::string::npos) << readFile(log);  // no progress: < 3 s
    const GaitResult r = loadGaitResult(out + "/run");
    EXPECT_EQ(r.summary.run.status, "interrupted");
    EXPECT_GT(r.summary.run.simulated_time_s, 0.0);
    EXPECT_LT(r.summary.run.simulated_time_s, 1000.0);
    EXPECT_NEAR(r.endTime(), r.summary.run.simulated_time_s, 1e-9);
    EXPECT_FALSE(std::filesystem::exists(out + "/run/.bioloco.lock"));  // released on the way out
  }
}

TEST(InterruptCommand, SigintStopsOptimizeWithAGenerationZeroCheckpointThatResumes) {
  const std::string out = test::freshOutputDir("cli_sigint_optimize");
  const std::string scenario = test::writeFile(
      out, "scenario.yaml",
      "format: bioloco-scenario/1\nmodel: " + sourcePath("models/gh2010_walker.yaml") +
          "\ncontroller: " + sourcePath("models/controllers/walk_1.25_default.yaml") +
          "\nsimulation: {duration_s: 1000}\nobjective: {target_speed_mps: 1.25}\n"
          "cmaes: {population_size: 2, max_generations: 1}\nfree:\n  - {name: stance.G_SOL, step: 1.0e-6}\n");  // walking samples
  const std::string log = out + "/stderr.log";
  const pid_t pid = startCli("optimize " + scenario + " --out " + out + "/run", log);
  ASSERT_TRUE(waitForLog(log, "[optimize] ", 60)) << readFile(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  EXPECT_EQ(exitStatus(pid), 130) << readFile(log);
  // Before or during generation 1, depending on how far the start got in 0.3 s.
  EXPECT_NE(readFile(log).find("[optimize] interrupted "), std::string::npos) << readFile(log);
  const std::string checkpoint = readFile(out + "/run/checkpoint.txt");
  EXPECT_NE(checkpoint.find("\ngeneration 0\n"), std::string::npos) << checkpoint;
  EXPECT_FALSE(std::filesystem::exists(out + "/run/best_controller.yaml"));  // no generation completed
  // The checkpoint is accepted by --resume (0 further generations: nothing is simulated).
  EXPECT_EQ(exitStatus(startCli("optimize " + scenario + " --out " + out + "/run --resume --max-generations 0",
                                out + "/resume.log")),
            0)
      << readFile(out + "/resume.log");
  EXPECT_NE(readFile(out + "/resume.log").find("resuming at generation 0"), std::string::npos)
      << readFile(out + "/resume.log");
}

}  // namespace
}  // namespace bioloco
