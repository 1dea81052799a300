#include "bioloco/export/GaitCycle.h"

#include <algorithm>

#include "bioloco/simulation/HeelStrikes.h"

namespace bioloco {

std::vector<double> findTouchDowns(const GaitResult& result, int leg, double threshold_N, double min_swing_s) {
  if (leg < 0 || leg >= int(result.model.legs.size())) return {};
  const long c = result.findColumn(columns::grf(result.model.legs[leg].suffix, GroundAxis::Y));
  if (c < 0) return {};
  std::vector<double> t(result.table.rows()), f(result.table.rows());
  for (std::size_t r = 0; r < t.size(); ++r) t[r] = result.table.at(r, 0), f[r] = result.table.at(r, std::size_t(c));
  return heelStrikesFromGrf(t, f, threshold_N, min_swing_s);
}

std::pair<double, double> lastGaitCycle(const GaitResult& result, int leg, double fallback_s) {
  const auto td = findTouchDowns(result, leg);
  if (td.size() >= 2) return {td[td.size() - 2], td.back()};
  const double t1 = result.endTime();
  return {std::max(result.startTime(), t1 - fallback_s), t1};
}

PoseTimes filmstripPoseTimes(const GaitResult& result, int leg, int poses) {
  PoseTimes p;
  if (poses < 1) return p;
  const auto td = findTouchDowns(result, leg);
  if (td.size() >= 2) {
    p.gait_cycle = true;
    p.start_s = td[td.size() - 2], p.end_s = td.back();
    for (int k = 0; k < poses; ++k) p.times_s.push_back(p.start_s + k * (p.end_s - p.start_s) / poses);
    return p;
  }
  p.start_s = result.startTime(), p.end_s = result.endTime();
  if (poses == 1) p.times_s.push_back(p.end_s);
  else
    for (int k = 0; k < poses; ++k) p.times_s.push_back(p.start_s + k * (p.end_s - p.start_s) / (poses - 1));
  return p;
}

}  // namespace bioloco
