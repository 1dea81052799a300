#include "bioloco/export/GaitCycle.h"

#include <algorithm>

namespace bioloco {

std::vector<double> findTouchDowns(const GaitResult& result, int leg, double threshold_N, double min_swing_s) {
  std::vector<double> out;
  if (leg < 0 || leg >= int(result.model.legs.size())) return out;
  const auto& cols = result.table.columns();
  const auto it = std::find(cols.begin(), cols.end(), "grf" + result.model.legs[leg].suffix + "_y_N");
  if (it == cols.end()) return out;
  const std::size_t c = std::size_t(it - cols.begin());
  double below_since = -1e300;
  bool loaded = true;  // a touch-down needs a preceding swing
  for (std::size_t r = 0; r < result.table.rows(); ++r) {
    const double t = result.table.at(r, 0), f = result.table.at(r, c);
    if (f < threshold_N) {
      if (loaded) below_since = t;
      loaded = false;
    } else if (!loaded) {
      if (t - below_since >= min_swing_s) out.push_back(t);
      loaded = true;
    }
  }
  return out;
}

std::pair<double, double> lastGaitCycle(const GaitResult& result, int leg, double fallback_s) {
  const auto td = findTouchDowns(result, leg);
  if (td.size() >= 2) return {td[td.size() - 2], td.back()};
  const double t1 = result.endTime();
  return {std::max(result.startTime(), t1 - fallback_s), t1};
}

}  // namespace bioloco
