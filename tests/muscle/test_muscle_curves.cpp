// Element laws of the GH2010 Hill-type MTU (Geyer & Herr 2010 and §5 unit-test anchors).
#include <gtest/gtest.h>

#include "bioloco/muscle/MuscleCurves.h"

namespace bioloco {

TEST(MuscleCurves, ForceLengthIsOneAtOptimumAndFivePercentAtWidth) {
  MuscleCurveParameters c;
  EXPECT_DOUBLE_EQ(forceLength(c, 1.0), 1.0);
  EXPECT_NEAR(forceLength(c, 1.0 + c.fl_width), 0.05, 1e-12);
  EXPECT_NEAR(forceLength(c, 1.0 - c.fl_width), 0.05, 1e-12);
  EXPECT_LT(forceLength(c, 1.3), forceLength(c, 1.1));
  c.fl_exponent = 4;  // the option changes the shape but keeps both anchors
  EXPECT_NEAR(forceLength(c, 1.0 + c.fl_width), 0.05, 1e-12);
  EXPECT_GT(forceLength(c, 1.3), forceLength(MuscleCurveParameters{}, 1.3));  // flatter top
}

TEST(MuscleCurves, ForceVelocityAnchors) {
  const MuscleCurveParameters c;
  EXPECT_DOUBLE_EQ(forceVelocity(c, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(forceVelocity(c, -1.0), 0.0);   // v = −v_max: no force
  EXPECT_DOUBLE_EQ(forceVelocity(c, -2.0), 0.0);   // clamped beyond −v_max
  EXPECT_NEAR(forceVelocity(c, 1.0), c.fv_eccentric_force, 1e-12);
  // Eccentric asymptote N + (N − 1)/(7.56 K) = 1.51323 for GH2010.
  const double asymptote = c.fv_eccentric_force + (c.fv_eccentric_force - 1) / (c.fv_eccentric_shape * c.fv_curvature);
  EXPECT_NEAR(asymptote, 1.5132275, 1e-6);
  EXPECT_NEAR(forceVelocity(c, 1e9), asymptote, 1e-6);
  EXPECT_LT(forceVelocity(c, 10.0), asymptote);
  // Hill's hyperbola on the concentric side: f_V(−0.5) = 0.5/3.5.
  EXPECT_NEAR(forceVelocity(c, -0.5), 0.5 / 3.5, 1e-12);
}

TEST(MuscleCurves, InverseForceVelocityRoundTripsAndStaysFinite) {
  const MuscleCurveParameters c;
  for (double v = -1.0; v <= 1.0; v += 0.01) EXPECT_NEAR(inverseForceVelocity(c, forceVelocity(c, v)), v, 1e-9) << v;
  EXPECT_DOUBLE_EQ(inverseForceVelocity(c, -5.0), -1.0);
  EXPECT_TRUE(std::isfinite(inverseForceVelocity(c, 1e12)));
  // Continuous at f_V = N (start of the linear extension).
  EXPECT_NEAR(inverseForceVelocity(c, c.fv_eccentric_force + 1e-12), inverseForceVelocity(c, c.fv_eccentric_force), 1e-9);
}

TEST(MuscleCurves, SeriesElasticAtReferenceStrainIsOne) {
  MuscleCurveParameters c;
  EXPECT_DOUBLE_EQ(seriesElastic(c, c.tendon_reference_strain), 1.0);
  EXPECT_DOUBLE_EQ(seriesElastic(c, -0.01), 0.0);  // slack tendon
  EXPECT_DOUBLE_EQ(seriesElastic(c, 0.02), 0.25);
  c.tendon_curve = TendonCurve::Thelen2003Exponential;
  EXPECT_NEAR(seriesElastic(c, c.tendon_reference_strain), 1.0027, 1e-3);
  EXPECT_DOUBLE_EQ(seriesElastic(c, 0.0), 0.0);
  // Continuous at the end of the toe region.
  const double xToe = 0.609 * c.tendon_reference_strain;
  EXPECT_NEAR(seriesElastic(c, xToe - 1e-9), seriesElastic(c, xToe + 1e-9), 1e-6);
}

TEST(MuscleCurves, PassiveAndBufferElements) {
  const MuscleCurveParameters c;
  EXPECT_DOUBLE_EQ(parallelElastic(c, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(parallelElastic(c, 1.0 + c.fl_width), 1.0);
  EXPECT_DOUBLE_EQ(bufferElastic(c, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(bufferElastic(c, 1.0 - c.fl_width - 0.5 * c.fl_width), 1.0);
}

}  // namespace bioloco
