#pragma once
/** @file
 * Fixed-rate history of a group of scalar signals, for neural delays (paper §4.1: 5 / 10 / 20 ms; GH2010).
 *
 * Samples are kept on a time grid t_k = k·Δ (Δ = 1/sample_rate; bioloco uses 2400 Hz, the paper's control rate).
 * Each accepted simulation state is appended with its time; the grid samples between the previous and the
 * current state are linearly interpolated, so the history does not depend on where the integrator happened to
 * step. A delayed value x(t − δ) is read by linear interpolation between grid samples (or between the last grid
 * sample and the last appended state). Before the first sample the history is constant (reset()).
 *
 * A plain copyable value type: it lives inside the Simbody State (an auto-update discrete variable of the
 * controller), never in controller members, so runs are reproducible and states can be copied and restored.
 */
#include <vector>

namespace bioloco {

class DelayLine {
 public:
  DelayLine() = default;
  /** `num_signals` signals, grid interval `sample_interval_s`, history long enough for `max_delay_s`. */
  DelayLine(int num_signals, double sample_interval_s, double max_delay_s);

  int numSignals() const { return n_; }
  double sampleInterval() const { return dt_; }
  /** Time of the last appended state (s). */
  double lastTime() const { return raw_time_; }

  /** Forgets everything: the history is `values` for all times ≤ t. */
  void reset(double t, const double* values);
  /** Appends the state at time t (> lastTime(); an equal time replaces the last raw sample). */
  void append(double t, const double* values);
  /** x_signal(t), for t ≤ lastTime() (later times return the last value; earlier than the kept history, the
   *  oldest kept value). */
  double sample(int signal, double t) const;
  /** Grid index of the newest grid sample, and the range appended by the last call (for per-tick logic). */
  long long lastTick() const { return last_tick_; }

 private:
  int n_ = 0;
  long long cap_ = 0;
  double dt_ = 0;
  long long first_tick_ = 0, last_tick_ = -1;
  double raw_time_ = 0;
  std::vector<double> ring_;
  std::vector<double> raw_;
};

}  // namespace bioloco
