#include "bioloco/muscle/Musculotendon.h"

#include <algorithm>
#include <cmath>

namespace bioloco {
namespace {

/** Root ṽ of g(ṽ) = D·f_V(ṽ) + β·ṽ − Num (g strictly increasing for β > 0): Newton steps kept inside a
 *  shrinking bracket, to |Δṽ| < 1e-12. Bracket: g(−1) = −β − Num; for ṽ ≥ −1, g(ṽ) ≥ β·ṽ − Num, so
 *  g(max(Num/β, −1)) ≥ 0. If g(−1) ≥ 0 the root lies on the flat part (f_V = 0): ṽ = Num/β. */
double solveDampedForceBalance(const MuscleCurveParameters& c, double num, double D) {
  const double beta = c.fiber_damping;
  if (-beta - num >= 0.0) return num / beta;
  double lo = -1.0, hi = std::max(num / beta, -1.0);
  // Start from the undamped inversion, clamped into the bracket.
  double v = std::clamp(inverseForceVelocity(c, num / D), lo, hi);
  for (int it = 0; it < 60; ++it) {
    double slope;
    const double g = D * extendedForceVelocity(c, v, &slope) + beta * v - num;
    if (g > 0) hi = v;
    else lo = v;
    double next = v - g / (D * slope + beta);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - v) < 1e-12 || hi - lo < 1e-12) return next;
    v = next;
  }
  return v;
}

}  // namespace

MusculotendonKinematics computeContraction(const MusculotendonParameters& m, const MuscleCurveParameters& c,
                                           double activation, double lTilde, double mtuLength) {
  MusculotendonKinematics k;
  const double a = std::clamp(activation, m.min_excitation, 1.0);
  lTilde = std::max(lTilde, 1e-3);
  const double F0 = m.max_isometric_force_N, lopt = m.optimal_fiber_length_m;
  k.mtu_length_m = mtuLength;
  k.normalized_fiber_length = lTilde;
  k.fiber_length_m = lTilde * lopt;
  k.tendon_strain = (mtuLength - k.fiber_length_m - m.tendon_slack_length_m) / m.tendon_slack_length_m;

  const double fSE = seriesElastic(c, k.tendon_strain);
  const double fL = forceLength(c, lTilde);
  const double fPE = parallelElastic(c, lTilde);
  const double fBE = bufferElastic(c, lTilde);

  // Force balance: f_SE + f_BE = a·f_L·f_V + f_PE·(f_V or 1). Solve for f_V.
  double numerator = fSE + fBE, denominator = a * fL;
  if (c.pe_scaled_by_fv) denominator += fPE;
  else numerator -= fPE;
  if (denominator < c.fv_denominator_floor) {
    denominator = c.fv_denominator_floor;
    k.fv_regularized = true;
  }
  double fV, vTilde;
  if (c.fiber_damping <= 0.0) {
    fV = numerator / denominator;
    if (fV < 0.0 || fV > c.fv_eccentric_force) k.fv_regularized = true;
    vTilde = inverseForceVelocity(c, fV);
    fV = std::max(fV, 0.0);
  } else {
    vTilde = solveDampedForceBalance(c, numerator, denominator);
    fV = extendedForceVelocity(c, vTilde);
    if (vTilde <= -1.0 || vTilde > 1.0) k.fv_regularized = true;
  }

  k.force_length = fL;
  k.force_velocity = fV;
  k.normalized_fiber_velocity = vTilde;
  k.fiber_velocity_mps = vTilde * m.max_contraction_velocity_lopt_per_s * lopt;
  k.active_fiber_force_N = a * F0 * fL * fV;
  k.passive_fiber_force_N = F0 * fPE * (c.pe_scaled_by_fv ? fV : 1.0);
  k.buffer_force_N = F0 * fBE;
  k.damping_force_N = F0 * c.fiber_damping * vTilde;
  k.tendon_force_N = F0 * fSE;
  return k;
}

}  // namespace bioloco
