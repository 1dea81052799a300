#include "bioloco/export/GaitResult.h"

#include <algorithm>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "bioloco/io/InputError.h"

namespace bioloco {

namespace fs = std::filesystem;

double GaitResult::valueAt(std::size_t column, double t) const {
  const std::size_t n = table.rows();
  if (n == 0) throw InputError(dir + "/timeseries.csv: no rows");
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

GaitResult loadGaitResult(const std::string& dir, const std::string& model_override) {
  GaitResult r;
  r.dir = dir;
  const std::string summary = dir + "/summary.yaml", series = dir + "/timeseries.csv";
  if (!fs::exists(summary))
    throw InputError(summary + ": not found (is '" + dir + "' a folder written by `bioloco simulate`?)");
  if (!fs::exists(series))
    throw InputError(series + ": not found (was the simulation run with --record-interval 0?)");
  YAML::Node y;
  try {
    y = YAML::LoadFile(summary);
  } catch (const YAML::Exception& e) {
    throw InputError(summary + ": " + e.what());
  }
  if (!y["model"]) throw InputError(summary + ": no 'model:' key");
  r.controller_path = y["controller"] ? y["controller"].as<std::string>() : "";
  std::string model = model_override.empty() ? y["model"].as<std::string>() : model_override;
  if (!model_override.empty() || fs::path(model).is_absolute() || fs::exists(model)) {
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
    throw InputError(summary + ": model file '" + model +
                     "' not found (relative to the working directory or the result folder); pass --model PATH");
  r.table = CsvTable::read(series);
  if (r.table.columns().empty() || r.table.columns()[0] != "time_s")
    throw InputError(series + ": first column must be time_s");
  r.model = loadModelDescription(r.model_path);
  return r;
}

}  // namespace bioloco
