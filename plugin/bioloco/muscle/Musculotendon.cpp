#include "bioloco/muscle/Musculotendon.h"

#include <algorithm>

namespace bioloco {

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
  double fV = numerator / denominator;
  if (fV < 0.0 || fV > c.fv_eccentric_force) k.fv_regularized = true;
  const double vTilde = inverseForceVelocity(c, fV);
  fV = std::max(fV, 0.0);

  k.force_length = fL;
  k.force_velocity = fV;
  k.normalized_fiber_velocity = vTilde;
  k.fiber_velocity_mps = vTilde * m.max_contraction_velocity_lopt_per_s * lopt;
  k.active_fiber_force_N = a * F0 * fL * fV;
  k.passive_fiber_force_N = F0 * fPE * (c.pe_scaled_by_fv ? fV : 1.0);
  k.buffer_force_N = F0 * fBE;
  k.tendon_force_N = F0 * fSE;
  return k;
}

}  // namespace bioloco
