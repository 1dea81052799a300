#pragma once
/** @file
 * `bioloco validate`: scores `bioloco simulate` results (folders with timeseries.csv and summary.yaml) against
 * human reference curves (HumanReference.h) with the standard score (StandardScore.h), and writes a report:
 *   OUT/table.md, OUT/table.csv        one row per result (md rounded to 2 decimals like the paper; csv %.17g)
 *   OUT/report.html                    one self-contained page: the tables and the plots as base64 data URIs
 *   OUT/<result>_cycles.csv            the simulated 101-point mean/SD curves, reference format + activations
 *   OUT/<result>_{angles,moments,activations}.png   (with VTK and a display; else a warning and no images)
 *
 * Simulated quantities (signs as the reference): angles `hip_flexion_r_deg`, `knee_flexion_r_deg`,
 * `ankle_dorsiflexion_r_deg`; moments = (`<joint>_r_muscle_torque_Nm` + `<joint>_r_limit_torque_Nm`) / body
 * mass, i.e. the net internal joint moment that inverse dynamics gives for a human (the soft limits stand for
 * ligaments and other passive structures), or the muscle torque only (`net_moments = false`); both columns are
 * + for hip extension, knee extension, ankle plantarflexion. Body mass: `mass_kg`, else the total mass of the
 * model file named in summary.yaml (`model:`, resolved as loadGaitResult does: the working directory, then the
 * result folder and its parents).
 */
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "bioloco/analysis/GaitCycles.h"
#include "bioloco/analysis/HumanReference.h"
#include "bioloco/analysis/StandardScore.h"
#include "bioloco/simulation/GaitResult.h"

namespace bioloco {

struct ValidationOptions {
  std::string reference = "auto";  ///< name, .csv path, or auto (nearest speed; walk or run by flight phases)
  std::string reference_dir;       ///< "" = defaultReferenceDir()
  GaitCycleOptions cycles;
  StandardScoreOptions score;
  bool net_moments = true;
  double mass_kg = 0;              ///< > 0 overrides the model's mass
  bool plots = true;
  double run_flight_fraction = 0.02;  ///< auto: a result with more flight (both feet unloaded) is running
};

/** The names a caller gives the options in its messages (the command's flags, the Python keyword arguments). */
struct ValidationOptionNames {
  const char* strikes = "strikes";
  const char* sd_floor = "sd_floor";
  const char* transient = "transient";
  const char* mass = "mass";
};
/** The strike source called `name` ("grf" or "phase"); InputError "STRIKES: expected grf or phase, not 'X'". */
StrikeSource parseStrikeSource(const std::string& name, const ValidationOptionNames& names = {});
/** Checks what `bioloco validate` checks: SD floors and the transient ≥ 0 (s), the mass ≥ 0 (kg; 0 = the model's).
 *  InputError "SD_FLOOR values and TRANSIENT must be >= 0", "MASS must be > 0" with `names`' names. */
void checkValidationOptions(const ValidationOptions& options, const ValidationOptionNames& names = {});

struct ResultValidation {
  std::string name, dir, model;
  double mean_speed_mps = 0, mass_kg = 0, flight_fraction = 0, cycle_duration_s = 0;
  std::string gait;  ///< "walk" or "run" (from flight phases)
  std::string status;
  int cycles = 0, dropped_cycles = 0;
  HumanReference reference;
  std::array<CycleCurve, 3> angle_deg, moment_Nm_per_kg;       ///< hip, knee, ankle
  std::vector<std::pair<std::string, CycleCurve>> activations;  ///< MTU name (without leg suffix), a (0..1)
  GaitScores scores;
};

/** Reads (simulation/GaitResult.h) and scores one result folder; throws InputError on missing files, keys or
 *  columns, or no cycle. */
ResultValidation validateResult(const std::string& dir, const ValidationOptions& options);

/** Scores a result already read or made in memory (GaitResult: its summary's mean_speed_mps, its time series and,
 *  unless `options.mass_kg` is given, its model's mass); `name` is the row's name in the report. What
 *  validateResult does after reading the folder. InputError on missing columns, non-finite values or no cycle. */
ResultValidation validateGaitResult(const GaitResult& result, const std::string& name, const ValidationOptions& options);

/** A result folder that could not be scored, and why (the error message). */
struct SkippedResult {
  std::string dir, reason;
};
/** The scored results of a batch and those skipped. */
struct ValidationBatch {
  std::vector<ResultValidation> results;
  std::vector<SkippedResult> skipped;
};
/** Scores every folder. A batch goes on past results that cannot be scored (no complete cycle, e.g. an early
 *  fall; any error) and lists them in `skipped`; a single folder's error, or the first error when none can be
 *  scored, is thrown (InputError). */
ValidationBatch validateResults(const std::vector<std::string>& dirs, const ValidationOptions& options);

/** One cell of table.csv: its column, and its value as a number (exact; `is_count`: an integer) or as text. */
struct ValidationTableCell {
  std::string column;
  bool is_number = false;
  double number = 0;
  std::string text;
  bool is_count = false;
};
/** The rows of table.csv, one per result, cells in column order (the table.csv writer writes these; the Python
 *  module's `Validation.scores`): result, result_dir, reference, reference_speed_mps, gait, mean_speed_mps,
 *  mass_kg, cycles, dropped_cycles, cycle_duration_s, angle_sd_floor_deg, moment_sd_floor_Nm_per_kg, then
 *  angle_, angle_offset_removed_ and moment_ hip/knee/ankle/average (standard scores, dimensionless), and with
 *  `options.score.align` shift_pct and aligned_angle_, aligned_moment_ likewise. */
std::vector<std::vector<ValidationTableCell>> validationTableRows(const std::vector<ResultValidation>& results,
                                                                  const ValidationOptions& options);
/** The simulated 101-point cycle curves of a result, as OUT/<result>_cycles.csv holds them: percent_gait_cycle,
 *  then `<angle stem>_mean`/`_sd` (deg), `<moment stem>_mean`/`_sd` (N·m/kg), `<MTU>_a_mean`/`_sd`. */
CsvTable validationCyclesTable(const ResultValidation& result);

struct ReportOutput {
  std::vector<std::string> files;     ///< paths written
  std::vector<std::string> warnings;  ///< e.g. no display: plots skipped
};

/** Writes the report of `results` (names made unique) into `out_dir` (created); the `skipped` folders are
 *  listed, with their reasons, in a "Not scored" section of table.md and report.html. */
ReportOutput writeValidationReport(std::vector<ResultValidation>& results, const ValidationOptions& options,
                                   const std::string& out_dir, const std::vector<SkippedResult>& skipped = {});

}  // namespace bioloco
