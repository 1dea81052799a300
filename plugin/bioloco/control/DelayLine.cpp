#include "bioloco/control/DelayLine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bioloco {

DelayLine::DelayLine(int n, double dt, double maxDelay) : n_(n), dt_(dt) {
  if (n <= 0 || !(dt > 0) || !(maxDelay >= 0)) throw std::invalid_argument("DelayLine: bad sizes");
  cap_ = static_cast<long long>(std::ceil(maxDelay / dt)) + 3;
  ring_.assign(static_cast<std::size_t>(cap_ * n_), 0.0);
  raw_.assign(n_, 0.0);
}

void DelayLine::reset(double t, const double* values) {
  last_tick_ = static_cast<long long>(std::floor(t / dt_ + 1e-9));
  first_tick_ = last_tick_ - cap_ + 1;
  for (long long k = first_tick_; k <= last_tick_; ++k)
    std::copy(values, values + n_, &ring_[static_cast<std::size_t>(((k % cap_) + cap_) % cap_) * n_]);
  raw_time_ = t;
  std::copy(values, values + n_, raw_.begin());
}

void DelayLine::append(double t, const double* values) {
  if (t < raw_time_) throw std::invalid_argument("DelayLine::append: time went backwards");
  const double t0 = raw_time_;
  const long long newLast = static_cast<long long>(std::floor(t / dt_ + 1e-9));
  for (long long k = last_tick_ + 1; k <= newLast; ++k) {
    const double tk = k * dt_;
    const double f = t > t0 ? std::clamp((tk - t0) / (t - t0), 0.0, 1.0) : 1.0;
    double* row = &ring_[static_cast<std::size_t>(((k % cap_) + cap_) % cap_) * n_];
    for (int i = 0; i < n_; ++i) row[i] = raw_[i] + f * (values[i] - raw_[i]);
  }
  if (newLast > last_tick_) {
    last_tick_ = newLast;
    first_tick_ = std::max(first_tick_, last_tick_ - cap_ + 1);
  }
  raw_time_ = t;
  std::copy(values, values + n_, raw_.begin());
}

double DelayLine::sample(int i, double t) const {
  auto row = [&](long long k) { return &ring_[static_cast<std::size_t>(((k % cap_) + cap_) % cap_) * n_]; };
  if (t >= raw_time_) return raw_[i];
  const double tLast = last_tick_ * dt_;
  if (t >= tLast) {
    const double span = raw_time_ - tLast;
    const double f = span > 0 ? (t - tLast) / span : 1.0;
    return row(last_tick_)[i] + f * (raw_[i] - row(last_tick_)[i]);
  }
  const double x = t / dt_;
  long long k = static_cast<long long>(std::floor(x));
  if (k < first_tick_) return row(first_tick_)[i];
  const double f = x - k;
  return row(k)[i] + f * (row(k + 1)[i] - row(k)[i]);
}

}  // namespace bioloco
