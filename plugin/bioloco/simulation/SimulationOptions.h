#pragma once
/** @file Options of one gait simulation (Ceres style: one struct in, defaults measured in docs/benchmarks.md). */
#include <atomic>
#include <functional>
#include <string>

#include "bioloco/core/IntegratorKind.h"
#include "bioloco/model/ModelDescription.h"

namespace bioloco {

struct SimulationOptions {
  double duration_s = 10.0;
  /** Semi-explicit Euler at a fixed 1/1200 s step: the fastest stable choice for the default (non-stiff) walker,
   *  like the paper's fixed-step scheme (docs/benchmarks.md, integrator table). A stiff model (e.g.
   *  gh2010_walker_literal.yaml) needs an error-controlled integrator instead: SemiExplicitEuler2 at 1e-3. */
  IntegratorKind integrator = IntegratorKind::FixedSemiExplicitEuler;
  /** Relative accuracy of the error-controlled integrators. */
  double accuracy = 1e-3;
  /** Step of the fixed-step integrators (s). The paper uses 1/2400 s; the default walker is stable and within
   *  ~3 % of a tight reference's mean speed at 1/1200 s (docs/benchmarks.md). */
  double fixed_step_s = 1.0 / 1200;
  /** Time-series sample interval (s); 0 records nothing. */
  double record_interval_s = 0.01;
  /** Integrator chunk length (s): fall and NaN checks happen at this rate when not recording. */
  double check_interval_s = 0.01;
  /** A fall: the whole-body COM height along the up axis below this fraction of its initial value (SCONE: 0.85
   *  of initial COM height for its GaitMeasure; bioloco uses 0.75 for a planar walker), or a knee (the origin
   *  of a leg's knee body) lower than `fall_knee_height_m` (a non-foot body part at the ground). */
  double fall_com_height_fraction = 0.75;
  double fall_knee_height_m = 0.1;
  /** End the run as soon as it has fallen. */
  bool stop_on_fall = true;
  /** A stop request from outside the run (e.g. the `bioloco` command's SIGINT/SIGTERM handler, or another
   *  thread): read (relaxed) before every check/record chunk. Once it is true the run ends at the chunk boundary
   *  it has reached, with a complete partial record (the time series so far, a summary of the simulated part)
   *  whose status is `interrupted`. Not owned; must outlive run(). nullptr: never stopped from outside. */
  const std::atomic<bool>* stop_requested = nullptr;
  /** Budgets of one run (0: none; ranges: SimulationSettingRanges). Checked after every chunk: a run over its
   *  wall time (s, the simulation only) or its attempted integrator steps ends there with status `over_budget`
   *  and a reason naming the budget; the record so far is complete, as for `interrupted`. The step budget is
   *  deterministic; the wall-time budget depends on the machine. */
  double max_wall_time_s = 0;
  long long max_integrator_steps = 0;
  /** Called after every chunk with the simulated time and the wall time of the run so far (s); `bioloco
   *  simulate` prints the progress of long runs from it. Empty: not called. */
  std::function<void(double simulated_s, double wall_s)> progress;
};

/** InputError "SimulationOptions::KEY: VALUE outside the allowed range [MIN, MAX]" for a setting outside
 *  SimulationSettingRanges (the integrator's own setting only: `fixed_step_s` for a fixed-step integrator,
 *  `accuracy` for the others), a record interval neither 0 nor in [1e-4, duration], a negative budget or fall
 *  setting. GaitSimulation::run() calls it, so a library caller (e.g. Python) cannot start an endless run either:
 *  the budgets are checked between chunks, and a 1e-300 s step never finishes its first chunk. */
void checkSimulationOptions(const SimulationOptions& options);

/** The names a caller gives the options in its messages (the command line's flags, the Python module's keyword
 *  arguments); by default the fields' own names. */
struct SimulationOptionNames {
  const char* duration = "duration_s";
  const char* accuracy = "accuracy";
  const char* fixed_step = "fixed_step_s";
  const char* record_interval = "record_interval_s";
  const char* max_wall_time = "max_wall_time_s";
};

/** Checks a caller's arguments (the simulate command's flags, the Python module's keywords) before it builds a run,
 *  naming them as the caller does (checkSimulationOptions above is the library's own check in run()): duration,
 *  accuracy, fixed step and (when not 0) the wall-time budget against SimulationSettingRanges
 *  (model/ModelDescription.h), the record interval 0 (summary only) or in [1e-4, duration] s. InputError
 *  "NAME: VALUE is outside [LO, HI] UNIT" with `names`' name otherwise. */
void checkSimulationArguments(const SimulationOptions& options, const SimulationOptionNames& names = {});

/** Sets `options->integrator` to the integrator called `name` (IntegratorKind.h); InputError "OPTION: unknown 'NAME'
 *  (rkm, rk3, ...)" for any other name, `option` being the caller's name for it (`--integrator`, `integrator`). */
void setIntegratorByName(const std::string& name, SimulationOptions* options, const char* option = "integrator");

/** The fixed step a fixed-step integrator actually takes (s): `options.fixed_step_s`, capped at the controllers'
 *  largest tolerated step `max_step_s` (their smallest neural delay; ControllerComposition::maxStepSize). */
double fixedStepUsed(const SimulationOptions& options, double max_step_s);

/** Applies a model file's `simulation:` block (integrator, and accuracy / fixed step if given) to `options`;
 *  no-op when the model has none. Callers apply it only when the user named no integrator. */
void applyIntegratorHint(const ModelDescription& model, SimulationOptions* options);

}  // namespace bioloco
