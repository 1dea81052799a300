// Fiber damping (MuscleCurveParameters::fiber_damping, Millard et al. 2013): the damped force balance is solved
// exactly, reduces to GH2010's closed-form inversion as beta -> 0, and bounds the fiber's stiff rate.
#include <gtest/gtest.h>

#include <cmath>

#include "bioloco/muscle/MuscleSet.h"
#include "bioloco/muscle/Musculotendon.h"
#include "../support/TestFiles.h"

namespace bioloco {
namespace {

MuscleSet gh2010() { return loadMuscleSet(test::sourcePath("models/muscles/gh2010.yaml")); }

/** MTU length that puts the tendon at `strain` with the fiber at l̃. */
double mtuLength(const MusculotendonParameters& m, double lTilde, double strain) {
  return lTilde * m.optimal_fiber_length_m + m.tendon_slack_length_m * (1 + strain);
}

}  // namespace

TEST(FiberDamping, ExtendedForceVelocityIsTheForwardLawOfTheInverse) {
  const MuscleCurveParameters c;
  for (double fV : {0.01, 0.3, 0.9, 1.0, 1.2, 1.49, 1.5, 1.7, 3.0}) {
    const double v = inverseForceVelocity(c, fV);
    EXPECT_NEAR(extendedForceVelocity(c, v), fV, 1e-12) << "f_V " << fV;
  }
  for (double v = -1.5; v < 3; v += 0.01) {  // non-decreasing, slope matches a central difference
    double slope;
    extendedForceVelocity(c, v, &slope);
    EXPECT_GE(extendedForceVelocity(c, v + 1e-3), extendedForceVelocity(c, v));
    if (std::abs(v + 1) > 2e-6 && std::abs(v) > 2e-6 && std::abs(v - 1) > 2e-6)
      EXPECT_NEAR(slope, (extendedForceVelocity(c, v + 1e-7) - extendedForceVelocity(c, v - 1e-7)) / 2e-7,
                  1e-5 * (1 + slope));
  }
}

TEST(FiberDamping, DampedForceBalanceHoldsToRoundOff) {
  const MuscleSet set = gh2010();
  MuscleCurveParameters c = set.curves;
  c.fiber_damping = 0.1;
  int cases = 0;
  for (const auto& m : set.muscles)
    for (double a : {0.01, 0.05, 0.3, 1.0})
      for (double l : {0.5, 0.8, 1.0, 1.2, 1.5})
        for (double strain : {0.0, 0.01, 0.03, 0.05, 0.08}) {
          const auto k = computeContraction(m, c, a, l, mtuLength(m, l, strain));
          const double fiber = k.active_fiber_force_N + k.passive_fiber_force_N + k.damping_force_N;
          EXPECT_NEAR(k.tendon_force_N + k.buffer_force_N, fiber, 1e-9 * m.max_isometric_force_N)
              << m.name << " a " << a << " l " << l << " strain " << strain;
          EXPECT_NEAR(k.damping_force_N, 0.1 * m.max_isometric_force_N * k.normalized_fiber_velocity, 1e-9);
          EXPECT_TRUE(std::isfinite(k.fiber_velocity_mps));
          ++cases;
        }
  EXPECT_EQ(cases, 8 * 4 * 5 * 5);
}

TEST(FiberDamping, SmallDampingConvergesToTheUndampedInversion) {
  const MuscleSet set = gh2010();
  const auto& vas = set.get("VAS");
  MuscleCurveParameters c = set.curves;
  const double L = mtuLength(vas, 1.0, 0.02);  // f_SE = 0.25 at a = 0.5: concentric
  const auto undamped = computeContraction(vas, c, 0.5, 1.0, L);
  double previousError = 1e9;
  for (double beta : {1e-1, 1e-2, 1e-3, 1e-4}) {
    c.fiber_damping = beta;
    const double err = std::abs(computeContraction(vas, c, 0.5, 1.0, L).normalized_fiber_velocity -
                                undamped.normalized_fiber_velocity);
    EXPECT_LT(err, previousError);
    previousError = err;
  }
  EXPECT_LT(previousError, 1e-4);
}

TEST(FiberDamping, BoundsTheStiffRateOfALightlyActivatedFiber) {
  // ∂(dl̃/dt)/∂l̃ at fixed MTU length: the fiber's own eigenvalue. GH2010: ~ −v_max·k_SE/((1+K)·a·f_L), thousands
  // of 1/s at a = 0.01; with beta = 0.1 it is bounded by v_max·k_SE/beta.
  const MuscleSet set = gh2010();
  const auto& glu = set.get("GLU");
  MuscleCurveParameters c = set.curves;
  const double L = mtuLength(glu, 1.0, 0.002);  // f_SE = 0.0025: the fiber shortens at f_V = 0.25
  auto rate = [&](const MuscleCurveParameters& cc) {
    const double h = 1e-7;
    const double vp = computeContraction(glu, cc, 0.01, 1.0 + h, L).normalized_fiber_velocity;
    const double vm = computeContraction(glu, cc, 0.01, 1.0 - h, L).normalized_fiber_velocity;
    return glu.max_contraction_velocity_lopt_per_s * (vp - vm) / (2 * h);  // 1/s
  };
  const double undamped = rate(c);
  c.fiber_damping = 0.1;
  const double damped = rate(c);
  // Analytic (f_L = 1, f_PE' = 0 at l̃ = 1): rate = −v_max·k_SE/(a·f_V'(ṽ) + β) with k_SE = 2(ε/ε_ref)/ε_ref·l_opt/l_slack
  // at the operating ṽ: undamped ṽ = −0.1154 (f_V = 0.25) gives −3009 1/s; damped, a·f_V(ṽ) + β·ṽ = f_SE gives
  // ṽ = −0.05072 and −183.71 1/s (16× slower).
  EXPECT_NEAR(undamped, -3008.5, 0.5);
  EXPECT_NEAR(damped, -183.71, 0.05);
}

}  // namespace bioloco
