#pragma once
/** @file
 * `summary.yaml` of a result folder (GaitResult.h): the run's inputs (model and controller files, integrator
 * settings) and its SimulationSummary, one `key: value` line each, written last by `bioloco simulate` so that
 * its presence means the run finished (or, with `status: interrupted`, that it was stopped on request and the
 * folder holds the complete record of the part simulated). Numbers have 10 significant digits; strings are YAML double-quoted.
 * The keys, in file order: model, controller, integrator, accuracy, fixed_step_s, status, reason, fell,
 * fall_time_s, simulated_time_s, distance_m, mean_speed_mps, steps, stride_time_s, metabolic_energy_J,
 * basal_energy_J, mean_metabolic_rate_W, cost_of_transport_J_per_kg_m, limit_torque_squared_mean_N2m2,
 * wall_time_s, real_time_factor, integrator_steps, integrator_steps_attempted, realizations (units in the
 * names; the meanings are SimulationSummary's, simulation/GaitSimulation.h).
 */
#include <string>
#include <vector>

#include "bioloco/core/IntegratorKind.h"
#include "bioloco/simulation/GaitSimulation.h"

namespace bioloco {

struct ResultSummary {
  std::string model;       ///< the model file as given to `bioloco simulate` (not resolved)
  std::string controller;  ///< the controller file, likewise
  IntegratorKind integrator = IntegratorKind::FixedSemiExplicitEuler;
  double accuracy = 1e-3;            ///< error-controlled integrators' relative accuracy
  double fixed_step_s = 1.0 / 1200;  ///< fixed-step integrators' step (s)
  /** The run: status, reason, fell, fall_time_s, ..., realizations (the fields summary.yaml holds; the
   *  optimizer-only means are not written and read back as 0). */
  SimulationSummary run;
  /** The keys a read file had (a reader may accept a partial file; see readSummaryYaml); every key when made by
   *  makeResultSummary. */
  std::vector<std::string> keys;
  bool has(const std::string& key) const;
};

/** One `key: value` line of summary.yaml, with the value as a number (full precision) or text. */
struct SummaryValue {
  enum class Kind {
    kText,    ///< a string written double-quoted (model, controller, reason)
    kWord,    ///< a word written as is (integrator, status)
    kFlag,    ///< true / false (fell)
    kNumber,  ///< a double (10 significant digits in the file)
    kCount,   ///< an integer (steps, integrator_steps, ...)
  };
  std::string key;
  Kind kind = Kind::kNumber;
  std::string text;      ///< kText, kWord
  double number = 0;     ///< kNumber; kFlag 0/1; kCount the count
};
/** Every line of summary.yaml for `summary`, in file order (summaryYamlText writes these; the Python module's
 *  `Result.summary` dict holds them at full precision). */
std::vector<SummaryValue> summaryYamlValues(const ResultSummary& summary);

/** Every key of summary.yaml, in file order. */
const std::vector<std::string>& summaryYamlKeys();

/** The summary of a finished run (all keys present). */
ResultSummary makeResultSummary(const SimulationSummary& run, const std::string& model_path,
                                const std::string& controller_path, const SimulationOptions& options);

/** The file text (every key, in file order). */
std::string summaryYamlText(const ResultSummary& summary);
/** Writes summaryYamlText atomically (io/AtomicFile.h). */
void writeSummaryYaml(const std::string& path, const ResultSummary& summary);

/** Parses summary.yaml text. Keys in `required_keys` must be present, other known keys may be missing (they keep
 *  ResultSummary's defaults); an unknown key, a missing required key or a malformed value is an InputError
 *  "FILE:LINE:COLUMN: key 'KEY': ..." (`source_name` stands for FILE). */
ResultSummary parseSummaryYaml(const std::string& text, const std::string& source_name,
                               const std::vector<std::string>& required_keys = {});
/** Reads a file (InputError "PATH: cannot open file" when it cannot be read). */
ResultSummary readSummaryYaml(const std::string& path, const std::vector<std::string>& required_keys = {});

}  // namespace bioloco
