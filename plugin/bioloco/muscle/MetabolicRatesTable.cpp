#include "bioloco/muscle/MetabolicRatesTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bioloco/io/NameList.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

const std::vector<std::string>& metabolicStateColumns() {
  static const std::vector<std::string> c = {
      "excitation",           "activation",           "normalized_fiber_length", "fiber_velocity_mps",
      "active_fiber_force_N", "passive_fiber_force_N", "mtu_force_N",            "force_length",
      "optimal_fiber_length_m", "max_contraction_velocity_lopt_per_s", "mass_kg", "slow_twitch_fraction"};
  return c;
}

const std::vector<std::string>& metabolicRateColumns() {
  static const std::vector<std::string> c = {"activation_heat_W", "maintenance_heat_W", "shortening_heat_W",
                                             "work_rate_W", "total_W"};
  return c;
}

CsvTable metabolicRatesTable(const MetabolicEnergyModel& met, const CsvTable& in, const std::string& source) {
  const auto& names = metabolicStateColumns();
  const auto& have = in.columns();
  std::vector<std::string> missing;
  std::vector<std::size_t> col;
  for (const auto& n : names) {
    const auto it = std::find(have.begin(), have.end(), n);
    if (it == have.end()) missing.push_back(n);
    else col.push_back(std::size_t(it - have.begin()));
  }
  if (!missing.empty())
    throw InputError(source + ": missing column" + (missing.size() > 1 ? "s " : " ") + joinNames(missing) +
                     " (needed: " + joinNames(names) + "; found: " + joinNames(have) + ")");
  auto value = [&](std::size_t row, const char* name) {
    const std::size_t k = std::size_t(std::find(names.begin(), names.end(), name) - names.begin());
    return in.at(row, col.at(k));
  };
  // Numbers the model cannot mean: a NaN or infinity anywhere, activation or slow-twitch fraction outside [0, 1],
  // a muscle mass ≤ 0. Each is refused naming the file, line and column (CsvTable::where).
  auto where = [&](std::size_t row, const char* name) {
    const std::size_t k = std::size_t(std::find(names.begin(), names.end(), name) - names.begin());
    const std::string w = in.where(row, col.at(k));
    return in.source().empty() ? source + ": " + w : w;
  };
  auto number = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", x);
    return std::string(b);
  };
  for (std::size_t i = 0; i < in.rows(); ++i) {
    for (const auto& n : names)
      if (!std::isfinite(value(i, n.c_str())))
        throw InputError(where(i, n.c_str()) + ": non-finite value " + number(value(i, n.c_str())));
    for (const char* fraction : {"activation", "slow_twitch_fraction"})
      if (!(value(i, fraction) >= 0.0 && value(i, fraction) <= 1.0))
        throw InputError(where(i, fraction) + ": " + number(value(i, fraction)) + " is outside [0, 1]");
    if (!(value(i, "mass_kg") > 0.0))
      throw InputError(where(i, "mass_kg") + ": " + number(value(i, "mass_kg")) + " kg; a muscle mass must be > 0");
  }
  std::vector<std::string> outCols = names;
  outCols.insert(outCols.end(), metabolicRateColumns().begin(), metabolicRateColumns().end());
  CsvTable out(outCols);
  for (std::size_t i = 0; i < in.rows(); ++i) {
    MetabolicInputs x;
    x.excitation = value(i, "excitation");
    x.activation = value(i, "activation");
    x.normalized_fiber_length = value(i, "normalized_fiber_length");
    x.fiber_velocity_mps = value(i, "fiber_velocity_mps");
    x.active_fiber_force_N = value(i, "active_fiber_force_N");
    x.passive_fiber_force_N = value(i, "passive_fiber_force_N");
    x.mtu_force_N = value(i, "mtu_force_N");
    x.force_length = value(i, "force_length");
    x.optimal_fiber_length_m = value(i, "optimal_fiber_length_m");
    x.max_contraction_velocity_lopt_per_s = value(i, "max_contraction_velocity_lopt_per_s");
    const MetabolicRates r = met.rates(x, value(i, "mass_kg"), value(i, "slow_twitch_fraction"));
    std::vector<double> row;
    for (std::size_t k = 0; k < names.size(); ++k) row.push_back(in.at(i, col[k]));
    row.insert(row.end(), {r.activation_heat_W, r.maintenance_heat_W, r.shortening_heat_W, r.work_rate_W, r.total_W});
    out.addRow(row);
  }
  return out;
}

}  // namespace bioloco
