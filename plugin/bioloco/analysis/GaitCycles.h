#pragma once
/** @file
 * Gait cycles of a `bioloco simulate` time series (timeseries.csv): right foot strikes, cycles from one strike to
 * the next time-normalized to 101 points (0, 1, ..., 100 % of the cycle), and the mean and SD across cycles.
 *
 * Strikes come from simulation/HeelStrikes.h, either from the vertical GRF of the leg (default; `grf_r_y_N`
 * rising through `grf_threshold_N`, time linearly interpolated between samples, the foot unloaded for at least
 * `min_unloaded_s` before; this is the force-plate definition of the human data) or from the controller's phase
 * (`phase_r` entering stance, i.e. 0/1 after 2/3, at the first stance sample; it lags contact by the 10 ms
 * sensor delay).
 * Cycles starting before `transient_s` are dropped, and so are cycles whose duration is outside
 * [0.5, 1.5] × the median cycle (stumbles). Values are resampled by linear interpolation in time.
 */
#include <string>
#include <vector>

#include "bioloco/io/CsvTable.h"
#include "bioloco/simulation/HeelStrikes.h"

namespace bioloco {

constexpr int kCyclePoints = 101;  ///< 0..100 % of the gait cycle, 1 % apart

struct GaitCycleOptions {
  double transient_s = 5.0;        ///< cycles that start earlier are dropped (s)
  StrikeSource source = StrikeSource::Grf;  ///< StrikeSource: simulation/HeelStrikes.h
  std::string leg_suffix = "_r";   ///< column suffix of the leg whose strikes define the cycle
  double grf_threshold_N = 20.0;   ///< GRF strikes: vertical GRF threshold (N; Hamner 2013's 20 N)
  double min_unloaded_s = 0.1;     ///< GRF strikes: time below the threshold before a strike counts (s)
};

/** Mean and SD (sample SD, ddof 1; 0 with one cycle) across cycles, kCyclePoints each. */
struct CycleCurve {
  std::vector<double> mean, sd;
};

class GaitCycles {
 public:
  /** Finds the strikes; throws InputError when a needed column is missing or times do not increase. */
  GaitCycles(const CsvTable& timeseries, const GaitCycleOptions& options = {});

  /** Foot-strike times (s) of the cycles kept: cycle k runs from cycleStart(k) to cycleEnd(k). */
  int count() const { return static_cast<int>(starts_.size()); }
  double cycleStart(int k) const { return starts_.at(k); }
  double cycleEnd(int k) const { return ends_.at(k); }
  /** All strikes found after the transient (s), including those of dropped cycles. */
  const std::vector<double>& strikes() const { return strikes_; }
  int droppedCycles() const { return dropped_; }
  double meanCycleDuration() const;

  /** One column (times `scale`) averaged over the cycles; throws InputError if there is no cycle. */
  CycleCurve average(const std::string& column, double scale = 1.0) const;
  /** Per-sample values (one per time-series row) averaged over the cycles. */
  CycleCurve average(const std::vector<double>& values) const;
  /** One column of the time series as a vector. */
  std::vector<double> columnValues(const std::string& column) const;

  /** Fraction of samples after the transient with both feet unloaded (sum of `grf_*_y_N` below the
   *  threshold): > 0 for running (flight phases), 0 for walking. */
  double flightFraction() const;

 private:
  const CsvTable& ts_;
  GaitCycleOptions o_;
  std::vector<double> time_, strikes_, starts_, ends_;
  int dropped_ = 0;
};

/** Resamples one cycle [t0, t1] of a sampled signal (t increasing) at kCyclePoints evenly spaced times. */
std::vector<double> resampleCycle(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1);

}  // namespace bioloco
