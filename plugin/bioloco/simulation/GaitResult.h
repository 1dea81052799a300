#pragma once
/** @file
 * A result folder of `bioloco simulate`: `DIR/timeseries.csv` (one row per record interval, the columns of
 * GaitSimulation::timeSeriesColumns, named by ResultColumns.h) and `DIR/summary.yaml` (ResultSummary.h), written
 * last so that its presence means the run finished. This file writes and reads the folder; every reader of
 * results (exports, renderers, the validation report, the CLI) starts here and nothing else parses either file.
 */
#include <string>
#include <vector>

#include "bioloco/io/CsvTable.h"
#include "bioloco/model/ModelDescription.h"
#include "bioloco/simulation/ResultColumns.h"
#include "bioloco/simulation/ResultSummary.h"

namespace bioloco {

/** DIR/summary.yaml and DIR/timeseries.csv. */
std::string resultSummaryPath(const std::string& dir);
std::string resultTimeSeriesPath(const std::string& dir);

/** Before a run: creates DIR and removes a stale DIR/summary.yaml (it must not vouch for the new run). */
void prepareResultFolder(const std::string& dir);
/** After a run: writes the time series (if given) and then the summary, each atomically. */
void writeResultFolder(const std::string& dir, const CsvTable* timeseries, const ResultSummary& summary);

/** A result folder read back. */
struct GaitResult {
  std::string dir;              ///< the result folder
  std::string model_path;       ///< resolved path of the model file ("" when not loaded)
  std::string controller_path;  ///< as written in summary.yaml (not resolved; informational)
  ResultSummary summary;        ///< summary.yaml
  CsvTable table{{columns::time()}};  ///< timeseries.csv
  ModelDescription model;       ///< loaded from model_path (when GaitResultOptions::load_model)

  /** Linearly interpolated value of `column` (index) at time `t` (clamped to the recorded range). */
  double valueAt(std::size_t column, double t) const;
  double startTime() const { return table.rows() ? table.at(0, 0) : 0.0; }
  double endTime() const { return table.rows() ? table.at(table.rows() - 1, 0) : 0.0; }
  /** Index of a column, or −1 when the time series has none of that name. */
  long findColumn(const std::string& name) const;
};

struct GaitResultOptions {
  /** Replaces summary.yaml's `model:` when not empty (used as written). */
  std::string model_path;
  /** Load the model file (then summary.yaml needs `model:` unless `model_path` is given). */
  bool load_model = true;
  /** Further summary.yaml keys the caller needs (an InputError naming file and key when one is missing). */
  std::vector<std::string> required_summary_keys;
  /** Appended to the "model file not found" error: how the user can name the model. */
  std::string model_hint = "pass --model PATH";
};

/** Loads DIR/summary.yaml, DIR/timeseries.csv (first column time_s) and the model. The model path is used as
 *  written when it exists (relative to the working directory), else relative to DIR and DIR's ancestors.
 *  Throws InputError naming the missing file, key or column, and "DIR/timeseries.csv:LINE: column 'NAME':
 *  non-finite value nan …" for a NaN or infinite cell (CsvTable::requireFinite). */
GaitResult loadGaitResult(const std::string& dir, const GaitResultOptions& options);
/** Same with default options; `model_override` (if not empty) replaces summary.yaml's model path. */
GaitResult loadGaitResult(const std::string& dir, const std::string& model_override = "");

}  // namespace bioloco
