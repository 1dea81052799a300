// bioloco optimize SCENARIO.yaml --out DIR [--threads N] [--resume] [--max-generations G]
#include <cstdio>
#include <string>

#include "CommandLine.h"
#include "MpiGenerationEvaluator.h"
#include "StopSignal.h"
#include "bioloco/optimization/ControllerOptimizer.h"

namespace bioloco::cli {

namespace {
const char* kHelp =
    "usage: bioloco optimize SCENARIO.yaml --out DIR [--threads N] [--resume] [--max-generations G]\n"
    "\n"
    "Optimizes the scenario's free controller parameters with CMA-ES (docs/optimizer.md).\n"
    "  --out DIR             output folder: checkpoint.txt, best_controller.yaml, generations.csv\n"
    "  --threads N           evaluation threads (default 1; 0 = all cores)\n"
    "  --resume              continue exactly from DIR/checkpoint.txt\n"
    "  --max-generations G   total generations (overrides the scenario's cmaes.max_generations); a new run\n"
    "                        needs G >= 1, 0 is accepted only with --resume\n"
    "Each generation prints one progress line on stderr and rewrites the three files atomically.\n"
    "Under mpirun (Open MPI) the samples of each generation are spread over the ranks (each using --threads\n"
    "threads); rank 0 owns the CMA-ES state and the files, and the result equals a single-process run:\n"
    "  mpirun -np 4 bioloco optimize SCENARIO.yaml --out DIR   (as root add --allow-run-as-root)\n"
    "Ctrl-C (SIGINT) or SIGTERM stops the run cleanly: the samples still running end early, their generation is\n"
    "discarded, DIR/checkpoint.txt holds the last complete generation and --resume continues exactly (the result\n"
    "equals an uninterrupted run). A second Ctrl-C kills at once.\n"
    "Exit status: 0 finished, 1 runtime failure, 2 bad input, 130 interrupted (checkpoint written).\n";
}  // namespace

namespace {
void printDone(const OptimizationResult& r, const std::string& out) {
  std::fprintf(stderr,
               "[optimize] done (%s): %d generations, %lld evaluations, best cost %.6g from generation %d "
               "(speed %.4g, fall %.4g, effort %.4g, cot %.4g; %.3f m/s), %.1f s wall; best controller in "
               "%s/best_controller.yaml\n",
               r.stop_reason.c_str(), r.generations, static_cast<long long>(r.evaluations), r.best_cost,
               r.best_generation, r.best_terms.speed, r.best_terms.fall, r.best_terms.effort, r.best_terms.cot,
               r.best_terms.mean_speed_mps, r.wall_time_s, out.c_str());
}

/** Rank 0 optimizes, spreading each generation over all ranks; the others evaluate until told to stop. */
int runOptimizeMpi(OptimizationScenario scenario, ControllerOptimizerOptions o) {
  int argc = 0;
  char** argv = nullptr;
  const auto [rank, size] = mpiInit(&argc, &argv);
  int rc = 0;
  {
    if (rank == 0)
      std::fprintf(stderr, "[optimize] %s: %zu free parameters, lambda %d, %.2f s per evaluation, %d MPI ranks x %d "
                   "thread(s)\n", scenario.file.c_str(), scenario.free.size(), scenario.population_size,
                   scenario.simulation.duration_s, size, o.threads);
    ControllerOptimizer optimizer(std::move(scenario), o);
    if (rank == 0) {
      ControllerOptimizerOptions withMpi = o;
      withMpi.distribute = mpiDistributor(optimizer, o.threads);
      ControllerOptimizer distributed(optimizer.scenario(), withMpi);
      try {
        const OptimizationResult r = distributed.run();
        printDone(r, o.out_dir);
        if (r.stop_reason == "interrupted") rc = kExitInterrupted;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "bioloco optimize: failed: %s\n", e.what());
        rc = dynamic_cast<const InputError*>(&e) ? 2 : 1;
      }
      mpiStopWorkers();
    } else {
      mpiWorkerLoop(optimizer, o.threads);
    }
  }
  mpiFinalize();
  return rc;
}
}  // namespace

int runOptimize(int argc, char** argv) {
  CommandLine cl(argc, argv, 1, {"--out", "--threads", "--max-generations"}, {"--help", "--resume"});
  if (cl.has("--help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  if (cl.positional().size() != 1) throw InputError("expected one scenario file\n" + std::string(kHelp));
  ControllerOptimizerOptions o;
  o.out_dir = cl.require("--out");
  o.threads = cl.getInt("--threads", 1);
  o.resume = cl.has("--resume");
  o.max_generations = cl.getInt("--max-generations", -1);
  if (o.threads < 0) throw InputError("--threads must be ≥ 0");
  if (cl.has("--max-generations") && o.max_generations < 0) throw InputError("--max-generations must be ≥ 0");

  OptimizationScenario scenario = loadOptimizationScenario(cl.positional()[0]);
  o.stop_requested = installStopSignalHandlers();  // Ctrl-C: finish cleanly with a checkpoint (exit 130)
  if (launchedUnderMpi()) return runOptimizeMpi(std::move(scenario), o);
  std::fprintf(stderr, "[optimize] %s: %zu free parameters, lambda %d, %.2f s per evaluation with %s, %d thread(s)\n",
               scenario.file.c_str(), scenario.free.size(), scenario.population_size, scenario.simulation.duration_s,
               toString(scenario.simulation.integrator).c_str(), o.threads);
  ControllerOptimizer optimizer(std::move(scenario), o);
  const OptimizationResult r = optimizer.run();
  printDone(r, o.out_dir);
  return r.stop_reason == "interrupted" ? kExitInterrupted : 0;
}

}  // namespace bioloco::cli
