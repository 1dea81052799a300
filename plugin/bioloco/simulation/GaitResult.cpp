#include "bioloco/simulation/GaitResult.h"

#include <algorithm>
#include <filesystem>

#include "bioloco/io/InputError.h"

namespace bioloco {

namespace fs = std::filesystem;

std::string resultSummaryPath(const std::string& dir) { return dir + "/summary.yaml"; }
std::string resultTimeSeriesPath(const std::string& dir) { return dir + "/timeseries.csv"; }

void prepareResultFolder(const std::string& dir) {
  fs::create_directories(dir);
  fs::remove(resultSummaryPath(dir));
}

void writeResultFolder(const std::string& dir, const CsvTable* timeseries, const ResultSummary& summary) {
  if (timeseries) timeseries->write(resultTimeSeriesPath(dir));
  writeSummaryYaml(resultSummaryPath(dir), summary);
}

double GaitResult::valueAt(std::size_t column, double t) const {
  const std::size_t n = table.rows();
  if (n == 0) throw InputError(resultTimeSeriesPath(dir) + ": no rows");
  if (t <= table.at(0, 0)) return table.at(0, column);
  if (t >= table.at(n - 1, 0)) return table.at(n - 1, column);
  // Binary search on the (increasing) time column.
  std::size_t lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (table.at(mid, 0) <= t ? lo : hi) = mid;
  }
  const double t0 = table.at(lo, 0), t1 = table.at(hi, 0);
  const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return (1 - w) * table.at(lo, column) + w * table.at(hi, column);
}

long GaitResult::findColumn(const std::string& name) const {
  const auto& c = table.columns();
  const auto it = std::find(c.begin(), c.end(), name);
  return it == c.end() ? -1 : long(it - c.begin());
}

GaitResult loadGaitResult(const std::string& dir, const GaitResultOptions& o) {
  GaitResult r;
  r.dir = dir;
  const std::string summary = resultSummaryPath(dir), series = resultTimeSeriesPath(dir);
  if (!fs::is_regular_file(summary))
    throw InputError(summary + ": not found (is '" + dir + "' a folder written by `bioloco simulate`?)");
  if (!fs::is_regular_file(series))
    throw InputError(series + ": not found (was the simulation run with --record-interval 0?)");
  std::vector<std::string> required = o.required_summary_keys;
  if (o.load_model && o.model_path.empty() && std::find(required.begin(), required.end(), "model") == required.end())
    required.push_back("model");
  r.summary = readSummaryYaml(summary, required);
  r.controller_path = r.summary.controller;
  if (o.load_model) {
    const std::string model = o.model_path.empty() ? r.summary.model : o.model_path;
    if (!o.model_path.empty() || fs::path(model).is_absolute() || fs::exists(model)) {
      r.model_path = model;
    } else {
      for (fs::path p = fs::absolute(dir); !p.empty(); p = p.parent_path()) {
        if (fs::exists(p / model)) {
          r.model_path = (p / model).string();
          break;
        }
        if (p == p.parent_path()) break;
      }
    }
    if (r.model_path.empty() || !fs::exists(r.model_path))
      throw InputError((o.model_path.empty() ? summary + ": key 'model': " : std::string()) + "model file '" + model +
                       "' not found (relative to the working directory or the result folder); " + o.model_hint);
  }
  r.table = CsvTable::read(series);
  if (r.table.columns().empty() || r.table.columns()[0] != columns::time())
    throw InputError(series + ": first column must be " + columns::time());
  r.table.requireFinite();  // nothing downstream (exports, scores, renders) sees a NaN or infinity
  if (o.load_model) r.model = loadModelDescription(r.model_path);
  return r;
}

GaitResult loadGaitResult(const std::string& dir, const std::string& model_override) {
  GaitResultOptions o;
  o.model_path = model_override;
  return loadGaitResult(dir, o);
}

}  // namespace bioloco
