// Gait-cycle extraction on synthetic periodic signals with known foot strikes.
#include <gtest/gtest.h>

#include <cmath>

#include "bioloco/io/CsvTable.h"
#include "bioloco/io/InputError.h"
#include "bioloco/analysis/GaitCycles.h"

namespace bioloco {
namespace {

/** 100 Hz samples; right strikes at t = first + k T; the GRF ramps from 0 to 800 N in 40 ms (200 N per sample),
 *  so with strikes on the sample grid it crosses 20 N 1 ms after the strike; phase_r: stance (0/1) for the first 60 % of the cycle, then 2/3. */
CsvTable periodic(double T, double first, double duration, double amplitude_noise = 0) {
  CsvTable t({"time_s", "grf_r_y_N", "grf_l_y_N", "phase_r", "x"});
  for (int k = 0; k * 0.01 <= duration; ++k) {
    const double time = k * 0.01;
    double c = std::fmod(time - first, T);
    if (c < 0) c += T;
    const double grf = c < 0.6 * T ? std::min(800.0, 800.0 * c / 0.04) : 0.0;
    const double phase = c < 0.5 * T ? 0 : c < 0.6 * T ? 1 : c < 0.9 * T ? 2 : 3;
    const int cycle = int(std::floor((time - first) / T));
    t.addRow({time, grf, 600.0, phase, std::sin(2 * M_PI * c / T) + amplitude_noise * (cycle % 2 ? 1 : -1)});
  }
  return t;
}

TEST(GaitCycles, GrfStrikesAreInterpolated) {
  const CsvTable t = periodic(1.1, 0.23, 12.0);
  GaitCycleOptions o;
  o.transient_s = 3.0;
  const GaitCycles g(t, o);
  // Strikes after 3 s: 3.53, 4.63, ..., 11.23 (8 strikes, 7 cycles); the 20 N crossing is 1 ms later.
  ASSERT_EQ(g.strikes().size(), 8u);
  for (std::size_t k = 0; k < g.strikes().size(); ++k) EXPECT_NEAR(g.strikes()[k], 3.53 + 1.1 * k + 0.001, 1e-9);
  EXPECT_EQ(g.count(), 7);
  EXPECT_NEAR(g.meanCycleDuration(), 1.1, 1e-9);
  const CycleCurve c = g.average("x");
  ASSERT_EQ(c.mean.size(), 101u);
  for (int i = 0; i <= 100; ++i) EXPECT_NEAR(c.mean[i], std::sin(2 * M_PI * (i / 100.0 + 0.001 / 1.1)), 2e-3) << i;
  EXPECT_NEAR(g.flightFraction(), 0.0, 1e-12);
}

TEST(GaitCycles, PhaseStrikesMeanAndSd) {
  const CsvTable t = periodic(1.0, 0.5, 10.0, 0.25);  // x alternates ±0.25 between cycles
  GaitCycleOptions o;
  o.source = StrikeSource::Phase;
  o.transient_s = 1.0;
  const GaitCycles g(t, o);
  ASSERT_EQ(g.count(), 8);  // strikes 1.5 .. 9.5
  EXPECT_NEAR(g.cycleStart(0), 1.5, 1e-9);
  const CycleCurve c = g.average("x", 2.0);
  // 4 cycles at +0.5 and 4 at -0.5 (scaled by 2): mean 2 sin, SD = 0.5 sqrt(8/7).
  for (int i = 0; i < 100; ++i) {
    EXPECT_NEAR(c.mean[i], 2 * std::sin(2 * M_PI * i / 100.0), 1e-9) << i;
    EXPECT_NEAR(c.sd[i], 0.5 * std::sqrt(8.0 / 7.0), 1e-9) << i;
  }
}

TEST(GaitCycles, DropsOutliersAndRejectsBadInput) {
  CsvTable t({"time_s", "grf_r_y_N", "grf_l_y_N", "phase_r"});
  // Strikes at 1, 2, 3, 3.3 (stumble), 4.3, 5.3: cycle 3→3.3 is < 0.5 × median and dropped.
  const double strikes[] = {1, 2, 3, 3.3, 4.3, 5.3, 6.3};
  for (int k = 0; k <= 700; ++k) {
    const double time = k * 0.01;
    double since = 1e9;
    for (double s : strikes)
      if (time >= s - 1e-9) since = time - s;
    t.addRow({time, since < 0.15 ? 500.0 : 0.0, 0.0, since < 0.15 ? 0.0 : 2.0});
  }
  GaitCycleOptions o;
  o.transient_s = 0;
  o.source = StrikeSource::Phase;
  const GaitCycles g(t, o);
  EXPECT_EQ(g.count(), 5);
  EXPECT_EQ(g.droppedCycles(), 1);
  EXPECT_GT(g.flightFraction(), 0.5);  // both feet unloaded most of the time
  o.transient_s = 100;
  EXPECT_THROW(GaitCycles(t, o).average("grf_r_y_N"), InputError);
  CsvTable bad({"time_s", "grf_r_y_N"});
  bad.addRow({0, 0});
  bad.addRow({0, 0});
  bad.addRow({0.1, 0});
  EXPECT_THROW(GaitCycles(bad, {}), InputError);  // time does not increase
}

TEST(GaitCycles, ResampleIsLinear) {
  const std::vector<double> t = {0, 1, 2, 3}, y = {0, 10, 20, 30};
  const auto r = resampleCycle(t, y, 0.5, 2.5);
  EXPECT_NEAR(r[0], 5, 1e-12);
  EXPECT_NEAR(r[50], 15, 1e-12);
  EXPECT_NEAR(r[100], 25, 1e-12);
}

}  // namespace
}  // namespace bioloco
