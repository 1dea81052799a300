#include "bioloco/simulation/HeelStrikes.h"

#include <cmath>
#include <stdexcept>

#include "bioloco/control/GaitPhase.h"
#include "bioloco/io/InputError.h"
#include "bioloco/simulation/ResultColumns.h"

namespace bioloco {

std::vector<double> heelStrikesFromGrf(const std::vector<double>& t, const std::vector<double>& f, double threshold,
                                       double min_unloaded_s) {
  if (t.size() != f.size()) throw std::invalid_argument("heelStrikesFromGrf: time and force differ in length");
  std::vector<double> out;
  if (f.empty()) return out;
  double unloaded_since = f[0] < threshold ? t[0] : NAN;
  for (std::size_t i = 1; i < f.size(); ++i) {
    if (f[i] < threshold) {
      if (!(f[i - 1] < threshold)) unloaded_since = t[i];
      continue;
    }
    if (f[i - 1] < threshold) {  // rising through the threshold between i-1 and i
      const double tc = t[i - 1] + (threshold - f[i - 1]) / (f[i] - f[i - 1]) * (t[i] - t[i - 1]);
      if (std::isfinite(unloaded_since) && tc - unloaded_since >= min_unloaded_s) out.push_back(tc);
    }
  }
  return out;
}

std::vector<double> heelStrikesFromPhase(const std::vector<double>& t, const std::vector<double>& phase) {
  if (t.size() != phase.size()) throw std::invalid_argument("heelStrikesFromPhase: time and phase differ in length");
  auto stance = [&](std::size_t i) {
    return phase[i] == double(GaitPhase::Stance) || phase[i] == double(GaitPhase::SwingInitiation);
  };
  std::vector<double> out;
  for (std::size_t i = 1; i < phase.size(); ++i)
    if (stance(i) && !stance(i - 1)) out.push_back(t[i]);
  return out;
}

std::vector<double> findHeelStrikes(const CsvTable& ts, const std::string& sfx, const HeelStrikeOptions& o) {
  auto values = [&](const std::string& name) {
    const std::size_t c = ts.column(name);
    std::vector<double> v(ts.rows());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = ts.at(i, c);
    return v;
  };
  const std::vector<double> t = values(columns::time());
  if (o.source == StrikeSource::Phase) return heelStrikesFromPhase(t, values(columns::phase(sfx)));
  return heelStrikesFromGrf(t, values(columns::grf(sfx, GroundAxis::Y)), o.grf_threshold_N, o.min_unloaded_s);
}

}  // namespace bioloco
