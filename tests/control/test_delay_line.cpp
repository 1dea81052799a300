// Fixed-rate delay lines: delays exact for signals the grid can represent, whatever the append steps.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bioloco/control/DelayLine.h"

namespace bioloco {
namespace {

TEST(DelayLine, LinearSignalIsDelayedExactlyWhateverTheSteps) {
  // x0(t) = 3t − 1, x1(t) = −2t: linear interpolation is exact, so x(t − δ) must be exact to rounding.
  for (int pattern = 0; pattern < 3; ++pattern) {
    DelayLine d(2, 1.0 / 2400, 0.03);
    double v0[2] = {-1.0, 0.0};
    d.reset(0.0, v0);
    std::mt19937 rng(pattern);
    std::uniform_real_distribution<double> step(pattern == 0 ? 1e-5 : 1e-4, pattern == 2 ? 4.9e-3 : 1e-3);
    double t = 0;
    while (t < 0.5) {
      t += step(rng);
      const double v[2] = {3 * t - 1, -2 * t};
      d.append(t, v);
      for (double delay : {0.005, 0.010, 0.020}) {
        const double td = t - delay;
        if (td < 0.03) continue;
        EXPECT_NEAR(d.sample(0, td), 3 * td - 1, 1e-12) << "pattern " << pattern << " t " << t;
        EXPECT_NEAR(d.sample(1, td), -2 * td, 1e-12);
      }
    }
  }
}

TEST(DelayLine, HistoryBeforeTheStartIsTheInitialValue) {
  DelayLine d(1, 1.0 / 1000, 0.02);
  const double v0 = 7.0;
  d.reset(0.0, &v0);
  const double v1 = 9.0;
  d.append(0.001, &v1);
  EXPECT_DOUBLE_EQ(d.sample(0, -0.01), 7.0);
  EXPECT_DOUBLE_EQ(d.sample(0, 0.0), 7.0);
  EXPECT_DOUBLE_EQ(d.sample(0, 0.0005), 8.0);
  EXPECT_DOUBLE_EQ(d.sample(0, 0.001), 9.0);
  EXPECT_DOUBLE_EQ(d.sample(0, 0.002), 9.0);  // later than the last sample: held
}

TEST(DelayLine, SmoothSignalErrorIsSecondOrderInTheGrid) {
  DelayLine d(1, 1.0 / 2400, 0.03);
  const double w = 2 * M_PI * 2;  // a 2 Hz gait-like signal
  double v = 0;
  d.reset(0, &v);
  double worst = 0;
  for (double t = 1e-3; t < 1.0; t += 1e-3) {
    v = std::sin(w * t);
    d.append(t, &v);
    if (t > 0.05) worst = std::max(worst, std::abs(d.sample(0, t - 0.0123) - std::sin(w * (t - 0.0123))));
  }
  // Bounded by the 1 ms append interval: w²·h²/8 = 1.97e-5.
  EXPECT_LT(worst, 2.0e-5);
}

TEST(DelayLine, OldSamplesAreForgottenButTheWindowIsKept) {
  DelayLine d(1, 0.001, 0.01);
  double v = 0;
  d.reset(0, &v);
  for (int i = 1; i <= 100; ++i) {
    v = i;
    d.append(i * 0.001, &v);
  }
  EXPECT_NEAR(d.sample(0, 0.095), 95.0, 1e-9);
  EXPECT_NEAR(d.sample(0, 0.0905), 90.5, 1e-9);
  EXPECT_GE(d.sample(0, 0.01), 80.0);  // beyond the window: the oldest kept value, not garbage
}

}  // namespace
}  // namespace bioloco
