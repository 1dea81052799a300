#pragma once
/** @file
 * Optimizes reflex-controller parameters with CMA-ES (the paper's §5 set-up): a scenario file names the model,
 * the initial controller, the free parameters, the simulation options, the objective weights and the CMA-ES
 * settings; each generation's λ samples are simulated in N threads; every generation writes a progress line, a
 * checkpoint and the best controller so far. See docs/optimizer.md.
 *
 * Parameter space: CMA-ES runs in normalized coordinates x_i = (p_i − p0_i)/σ_i, with p0 the initial
 * controller's value and σ_i the scenario's `step` (parameter units, i.e. the controller file's units: degrees
 * for `_deg` names), from x0 = 0 with global σ = `cmaes.sigma` (default 1), C₀ = I. Bounds [lower, upper] (the
 * scenario's, defaulting to the range the controller loader accepts) become [(lower − p0)/σ_i, (upper − p0)/σ_i]
 * and are enforced by CmaEs's bounds handling, so every sample is a loadable controller.
 *
 * Determinism: sample k of a generation is always evaluated from ask()'s k-th point and its cost stored at
 * index k, whatever thread ran it, so a run is identical for any thread count; a resumed run continues from the
 * checkpoint's exact CMA-ES state (RNG included) and equals an uninterrupted run bit for bit.
 */
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "bioloco/control/ControllerComponentList.h"
#include "bioloco/control/ControllerComposition.h"
#include "bioloco/control/ReflexControllerParameterSpace.h"
#include "bioloco/model/ModelDescription.h"
#include "bioloco/optimization/CmaEs.h"
#include "bioloco/optimization/GaitObjective.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {

/** One free parameter of a scenario. */
struct FreeParameter {
  /** ReflexControllerParameterSpace name, e.g. "stance.G_SOL", or a component parameter
   *  "components.<component>.<path>" (ControllerComponentList), e.g. "components.arms.alpha_arm". */
  std::string name;
  /** `also:` further parameters that take the same value (e.g. the left servo of a symmetric pair). */
  std::vector<std::string> also;
  double initial = 0;    ///< p0, from the initial controller (file units)
  double step = 0;       ///< σ_i > 0 (file units): one unit of the normalized coordinate
  double lower = 0, upper = 0;  ///< bounds (file units; may be ∓infinity)
};

/** `simulation.robust_cost`: how the runs under `simulation` and `robust_to` make one sample's cost.
 *  - kWorstWhenWalking (`worst_when_walking`, the default): a sample that walks the whole duration under
 *    `simulation` is re-run under each `robust_to` setting and gets the terms of the costliest run; a sample that
 *    falls is not re-run. Cheap early in a search, but blind to robustness until some sample walks.
 *  - kMean (`mean`): every sample is run under every setting and its terms are the means over the runs. A
 *    smoother objective for chaotic walkers (a falling 3D walker's fall time changes by seconds with a 4e-16 s
 *    change of step, docs/walker3d.md): it rewards samples that walk longer under all settings at once. */
enum class RobustCost { kWorstWhenWalking, kMean };

/** A scenario file (`format: bioloco-scenario/1`, docs/optimizer.md), with its paths resolved and the initial
 *  controller loaded. */
struct OptimizationScenario {
  std::string file;              ///< the scenario file read ("" from text)
  std::string name;
  std::string model_path;        ///< resolved relative to the scenario's folder
  std::string controller_path;   ///< the initial controller, resolved likewise
  ControllerSetup initial_controller;
  std::vector<FreeParameter> free;
  SimulationOptions simulation;  ///< duration, integrator, accuracy (record_interval_s = 0)
  /** `simulation.robust_to`: further integrator settings (same duration) a sample must also walk with. A sample
   *  that runs without falling under `simulation` is re-run under each, and its terms are those of the worst
   *  (highest-cost) run, so the search cannot exploit one integrator's error. Measured: a controller optimized at
   *  a fixed 1/1200 s step alone walked 20 s there but fell after 2.6 s with see2 at 1e-3 (docs/optimizer.md). */
  std::vector<SimulationOptions> robust_to;
  /** How the `robust_to` runs enter a sample's cost (`simulation.robust_cost`). */
  RobustCost robust_cost = RobustCost::kWorstWhenWalking;
  GaitObjectiveWeights objective;
  int population_size = 16;      ///< λ
  int max_generations = 100;     ///< total generations of the run (resume counts those done); ≥ 1 for a new run
  /** FILE:LINE:COLUMN of `cmaes.max_generations` in the scenario file ("" when the file does not set it). */
  std::string max_generations_location;
  std::uint64_t seed = 1;
  double sigma = 1.0;            ///< global σ₀ in normalized coordinates
  CmaEsBoundsHandling bounds_handling = CmaEsBoundsHandling::kPiecewiseQuadratic;
  /** `components:` further controller components (control/ControllerComposition.h) every sample is simulated
   *  with, after the reflex controller: e.g. `push` perturbations, so that the optimizer sees pushes (paper §6). */
  ControllerComponentList components;
  /** `strength:` F0 factors of MTU types applied to the model for this scenario (applyMuscleStrength), e.g. a
   *  continuation towards a weakness experiment ({HAM: 0.5} on the way to the weak model's 0.25); empty: none. */
  std::string strength_yaml;
};

/** Whether a free-parameter name addresses a component ("components.<component>.<path>"); fills the parts. */
bool isComponentParameter(const std::string& name, std::string* component = nullptr, std::string* path = nullptr);

/** Loads and validates a scenario (InputError with file:line:column:key). */
OptimizationScenario loadOptimizationScenario(const std::string& path);
/** Same from text; relative model/controller paths resolve against `base_dir`. */
OptimizationScenario parseOptimizationScenario(const std::string& yaml_text, const std::string& source_name,
                                               const std::string& base_dir);

/** The free parameters' values (file units, scenario order) of normalized point x: p_i = p0_i + σ_i·x_i. */
Eigen::VectorXd physicalParameters(const OptimizationScenario& scenario, const Eigen::VectorXd& x);
/** The initial controller with the free parameters set to `p` (file units, scenario order). */
ControllerSetup controllerAt(const OptimizationScenario& scenario, const Eigen::VectorXd& p);
/** The scenario's components with their free parameters set to `p` (file units, scenario order). */
ControllerComponentList componentsAt(const OptimizationScenario& scenario, const Eigen::VectorXd& p);

/** Simulates one controller (with the further `components`, e.g. pushes) and scores it; never throws (an exception
 *  becomes a failure with its message). */
GaitObjectiveTerms evaluateController(const ModelDescription& model, const ControllerSetup& controller,
                                      const SimulationOptions& options, const GaitObjective& objective,
                                      const std::vector<ControllerComponentFactory>& components = {});

/** An evaluation: the terms of the controller `setup`, whose free parameters are `p` (file units). Called
 *  concurrently from several threads; must not share mutable state. May throw; a throw or a non-finite cost
 *  counts as a failure (the scenario's failure_cost). */
using ControllerEvaluation = std::function<GaitObjectiveTerms(const Eigen::VectorXd& p, const ControllerSetup& setup)>;

struct GenerationRecord;

/** Options of a run (the command line). */
struct ControllerOptimizerOptions {
  std::string out_dir;           ///< checkpoint.txt, best_controller.yaml, generations.csv (created if missing)
  int threads = 1;               ///< evaluation threads; 0 = std::thread::hardware_concurrency()
  /** Continue from out_dir/checkpoint.txt (InputError if missing). Without it, an existing checkpoint in
   *  out_dir is an InputError, so a long run is never overwritten by mistake. */
  bool resume = false;
  /** ≥ 0 overrides the scenario's total. A new run (no `resume`) needs ≥ 1: 0 would optimize nothing and write
   *  no controller, so run() refuses it (InputError naming the option or the scenario key); a resumed run may
   *  pass 0 (it then only reports the checkpoint's best). */
  int max_generations = -1;
  /** Receives the progress and failure lines; default: stderr. */
  std::function<void(const std::string&)> log;
  /** Evaluates a whole generation elsewhere (e.g. across MPI ranks, tools/bioloco/MpiGenerationEvaluator.cpp):
   *  fills terms[k] for every sample xs[k] (normalized points). Unset: local threads. It must give each sample the
   *  result evaluateSample() would, so runs stay identical whatever the distribution. */
  std::function<void(const std::vector<Eigen::VectorXd>& xs, std::vector<GaitObjectiveTerms>& terms)> distribute;
  /** A stop request from outside (the `bioloco` command's SIGINT/SIGTERM handler, another thread). Read before
   *  each generation and after its evaluations; the scenario's simulations also read it (SimulationOptions), so a
   *  generation in progress ends within one check interval of each running sample. A generation during which the
   *  flag was set is discarded whole (CMA-ES is not told, no file is rewritten): checkpoint.txt stays the one of the
   *  last complete generation (a new run stopped in its first generation writes one of generation 0), so
   *  `--resume` repeats the discarded generation from the same CMA-ES state and the run equals an uninterrupted one
   *  bit for bit. run() then returns with stop_reason "interrupted". Not owned; must outlive run(). */
  const std::atomic<bool>* stop_requested = nullptr;
  /** Called after each generation, once its files (checkpoint included) are written, with its record; returning
   *  false stops the run there (stop reason "callback"; the checkpoint is complete, so `resume` continues it
   *  exactly). Unset: never stops. Called on the thread that called run(). (The Python module's `callback`.) */
  std::function<bool(const GenerationRecord&)> on_generation;
};

/** One generation's record (generations.csv and the checkpoint). */
struct GenerationRecord {
  int generation = 0;            ///< 1-based
  std::int64_t evaluations = 0;  ///< total after this generation
  double best_cost = 0;          ///< best so far
  double generation_best = 0, generation_median = 0;
  double sigma = 0;              ///< CMA-ES σ after the update
  int failures = 0;
  double wall_time_s = 0;        ///< total after this generation
};

struct OptimizationResult {
  int generations = 0;
  std::int64_t evaluations = 0;
  double best_cost = 0;
  Eigen::VectorXd best_x;              ///< normalized
  Eigen::VectorXd best_parameters;     ///< file units
  GaitObjectiveTerms best_terms;
  int best_generation = 0;
  std::string stop_reason;             ///< max_generations, a CMA-ES stop rule, "interrupted" (stop_requested) or
                                       ///< "callback" (on_generation returned false)
  std::vector<GenerationRecord> history;
  std::string cmaes_state;             ///< CmaEs::serialize() at the end (bit-exact comparisons)
  double wall_time_s = 0;
};

class ControllerOptimizer {
 public:
  /** Evaluations simulate the scenario's model (each in its own GaitSimulation). */
  ControllerOptimizer(OptimizationScenario scenario, ControllerOptimizerOptions options);
  /** Evaluations call `evaluation` instead (tests, custom objectives). */
  ControllerOptimizer(OptimizationScenario scenario, ControllerOptimizerOptions options,
                      ControllerEvaluation evaluation);

  /** Runs (or resumes) until max_generations or a CMA-ES stop rule. Throws InputError for a missing or
   *  mismatched checkpoint, std::runtime_error for I/O failures. */
  OptimizationResult run();

  /** One sample: the terms of normalized point x (failures become the scenario's failure_cost). Thread-safe. */
  GaitObjectiveTerms evaluateSample(const Eigen::VectorXd& x) const;
  /** Samples xs[k] for k in `indices`, on `threads` local threads; results in terms[k]. */
  void evaluateSamples(const std::vector<Eigen::VectorXd>& xs, const std::vector<int>& indices, int threads,
                       std::vector<GaitObjectiveTerms>& terms) const;

  const OptimizationScenario& scenario() const { return scenario_; }
  CmaEsOptions cmaesOptions() const;

 private:
  std::string fingerprint() const;
  void log(const std::string& line) const;

  OptimizationScenario scenario_;
  ControllerOptimizerOptions options_;
  ControllerEvaluation evaluation_;
};

}  // namespace bioloco
