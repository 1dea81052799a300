#include "bioloco/analysis/GaitCycles.h"

#include <algorithm>
#include <cmath>

#include "bioloco/io/InputError.h"
#include "bioloco/simulation/ResultColumns.h"

namespace bioloco {

std::vector<double> resampleCycle(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1) {
  std::vector<double> out(kCyclePoints);
  std::size_t j = 0;
  for (int k = 0; k < kCyclePoints; ++k) {
    const double tk = t0 + (t1 - t0) * k / (kCyclePoints - 1);
    while (j + 2 < t.size() && t[j + 1] < tk) ++j;
    const double w = t[j + 1] > t[j] ? (tk - t[j]) / (t[j + 1] - t[j]) : 0.0;
    out[k] = y[j] + std::clamp(w, 0.0, 1.0) * (y[j + 1] - y[j]);
  }
  return out;
}

GaitCycles::GaitCycles(const CsvTable& ts, const GaitCycleOptions& o) : ts_(ts), o_(o) {
  time_ = columnValues(columns::time());
  if (time_.size() < 3) throw InputError("time series has fewer than 3 samples");
  for (std::size_t i = 1; i < time_.size(); ++i)
    if (!(time_[i] > time_[i - 1])) throw InputError("time series: time_s does not increase at row " + std::to_string(i + 2));
  HeelStrikeOptions strikes;
  strikes.source = o.source;
  strikes.grf_threshold_N = o.grf_threshold_N;
  strikes.min_unloaded_s = o.min_unloaded_s;
  const std::vector<double> all = findHeelStrikes(ts, o.leg_suffix, strikes);
  for (double s : all)
    if (s >= o.transient_s) strikes_.push_back(s);
  std::vector<double> d;
  for (std::size_t k = 1; k < strikes_.size(); ++k) d.push_back(strikes_[k] - strikes_[k - 1]);
  if (d.empty()) return;
  std::vector<double> sorted = d;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (d[k] < 0.5 * median || d[k] > 1.5 * median) {
      ++dropped_;
      continue;
    }
    starts_.push_back(strikes_[k]);
    ends_.push_back(strikes_[k + 1]);
  }
}

double GaitCycles::meanCycleDuration() const {
  double s = 0;
  for (int k = 0; k < count(); ++k) s += ends_[k] - starts_[k];
  return count() ? s / count() : NAN;
}

std::vector<double> GaitCycles::columnValues(const std::string& column) const {
  const std::size_t c = ts_.column(column);
  std::vector<double> v(ts_.rows());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = ts_.at(i, c);
  return v;
}

CycleCurve GaitCycles::average(const std::string& column, double scale) const {
  std::vector<double> v = columnValues(column);
  for (double& x : v) x *= scale;
  return average(v);
}

CycleCurve GaitCycles::average(const std::vector<double>& values) const {
  if (count() == 0)
    throw InputError("no complete gait cycle after the " + std::to_string(o_.transient_s) + " s transient (" +
                     std::to_string(strikes_.size()) + " foot strikes found)");
  if (values.size() != time_.size()) throw InputError("average: one value per time-series row expected");
  const int n = count();
  std::vector<std::vector<double>> cyc;
  for (int k = 0; k < n; ++k) cyc.push_back(resampleCycle(time_, values, starts_[k], ends_[k]));
  CycleCurve c{std::vector<double>(kCyclePoints, 0.0), std::vector<double>(kCyclePoints, 0.0)};
  for (int p = 0; p < kCyclePoints; ++p) {
    double m = 0;
    for (int k = 0; k < n; ++k) m += cyc[k][p];
    m /= n;
    double ss = 0;
    for (int k = 0; k < n; ++k) ss += (cyc[k][p] - m) * (cyc[k][p] - m);
    c.mean[p] = m;
    c.sd[p] = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  }
  return c;
}

double GaitCycles::flightFraction() const {
  const std::vector<double> r = columnValues(columns::grf("_r", GroundAxis::Y));
  const std::vector<double> l = columnValues(columns::grf("_l", GroundAxis::Y));
  int n = 0, flight = 0;
  for (std::size_t i = 0; i < time_.size(); ++i) {
    if (time_[i] < o_.transient_s) continue;
    ++n;
    if (r[i] + l[i] < o_.grf_threshold_N) ++flight;
  }
  return n ? double(flight) / n : 0.0;
}

}  // namespace bioloco
