#pragma once
/** @file
 * A result folder written by `bioloco simulate` (tools/bioloco/SimulateCommand.cpp): `timeseries.csv` (columns
 * of GaitSimulation::timeSeriesColumns) and `summary.yaml` (its `model:` and `controller:` paths). Readers of
 * results (render, export) start here.
 */
#include <string>

#include "bioloco/io/CsvTable.h"
#include "bioloco/model/ModelDescription.h"

namespace bioloco {

struct GaitResult {
  std::string dir;              ///< the result folder
  std::string model_path;       ///< resolved path of the model file named in summary.yaml
  std::string controller_path;  ///< as written in summary.yaml (not resolved; informational)
  CsvTable table{{"time_s"}};   ///< timeseries.csv
  ModelDescription model;       ///< loaded from model_path

  /** Linearly interpolated value of `column` (index) at time `t` (clamped to the recorded range). */
  double valueAt(std::size_t column, double t) const;
  double startTime() const { return table.rows() ? table.at(0, 0) : 0.0; }
  double endTime() const { return table.rows() ? table.at(table.rows() - 1, 0) : 0.0; }
};

/** Loads DIR/summary.yaml and DIR/timeseries.csv and the model. The model path is used as written when it exists
 *  (relative to the working directory), else relative to DIR and DIR's ancestors; `model_override` (if not empty)
 *  replaces it. Throws InputError naming the missing file or column. */
GaitResult loadGaitResult(const std::string& dir, const std::string& model_override = "");

}  // namespace bioloco
