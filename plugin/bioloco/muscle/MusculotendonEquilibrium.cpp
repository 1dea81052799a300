#include "bioloco/muscle/MusculotendonEquilibrium.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "bioloco/muscle/MusculotendonForce.h"

namespace bioloco {
namespace {

/** Static force balance residual (normalized by F0) at v_CE = 0. */
double staticResidual(const MusculotendonParameters& m, const MuscleCurveParameters& c, double a, double lMTU,
                      double l) {
  const double strain = (lMTU - l * m.optimal_fiber_length_m - m.tendon_slack_length_m) / m.tendon_slack_length_m;
  return seriesElastic(c, strain) + bufferElastic(c, l) - a * forceLength(c, l) - parallelElastic(c, l);
}

/** Residuals of the velocity-dependent equilibrium, unknowns x = (l̃, ṽ). */
struct VelocityEquilibriumResidual {
  const MusculotendonParameters& m;
  const MuscleCurveParameters& c;
  double a, lMTU, vMTU;

  template <class T>
  T fiberForce(const T& l, const T& v) const {  // (a·f_L + f_PE)·f_V − f_BE, or the additive form
    const T fV = forceVelocity(c, v);
    const T damping = c.fiber_damping * v;
    if (c.pe_scaled_by_fv) return (a * forceLength(c, l) + parallelElastic(c, l)) * fV - bufferElastic(c, l) + damping;
    return a * forceLength(c, l) * fV + parallelElastic(c, l) - bufferElastic(c, l) + damping;
  }
  template <class T>
  T tendonForce(const T& l) const {
    const T strain = (lMTU - l * m.optimal_fiber_length_m - m.tendon_slack_length_m) / m.tendon_slack_length_m;
    return seriesElastic(c, strain);
  }
  template <class T>
  bool operator()(const T* x, T* r) const {
    const T& l = x[0];
    const T& v = x[1];
    const double h = 1e-6;  // central differences for the stiffnesses (per unit l̃)
    const T kSE = -(tendonForce(T(l + h)) - tendonForce(T(l - h))) / (2 * h);   // d f_SE / d l_SE, per l̃
    const T kCE = (fiberForce(T(l + h), v) - fiberForce(T(l - h), v)) / (2 * h);  // d f_CE / d l_CE, per l̃
    const double vScale = m.max_contraction_velocity_lopt_per_s;                 // l̃/s per unit ṽ
    const T vCE = v * vScale;                                                    // l̃/s
    const T vMTUtilde = T(vMTU / m.optimal_fiber_length_m);                      // l̃/s
    r[0] = tendonForce(l) - fiberForce(l, v);
    using std::abs;
    const T scale = (abs(kSE) + abs(kCE) + 1e-3) * vScale;
    r[1] = (kSE * (vMTUtilde - vCE) - kCE * vCE) / scale;
    return true;
  }
};

}  // namespace

MusculotendonEquilibrium solveMusculotendonEquilibrium(const MusculotendonParameters& m,
                                                       const MuscleCurveParameters& c, double activation,
                                                       double lMTU, double vMTU,
                                                       const MusculotendonEquilibriumOptions& o) {
  MusculotendonEquilibrium out;
  const double a = std::clamp(activation, m.min_excitation, 1.0);
  if (!std::isfinite(lMTU) || !std::isfinite(vMTU)) {
    out.message = "non-finite MTU length or velocity";
    return out;
  }
  const double lo = o.min_normalized_fiber_length, hi = o.max_normalized_fiber_length;
  const int n = std::max(o.bracket_samples, 2);
  // Scan for stable roots (sign change from + to −), pick the one closest to l̃ = 1.
  double bestL = std::numeric_limits<double>::quiet_NaN();
  double prevL = lo, prevR = staticResidual(m, c, a, lMTU, lo);
  for (int i = 1; i <= n; ++i) {
    const double l = lo + (hi - lo) * i / n;
    const double r = staticResidual(m, c, a, lMTU, l);
    if (prevR > 0 && r <= 0) {
      double left = prevL, right = l;  // r(left) > 0 ≥ r(right)
      while (right - left > o.length_tolerance) {
        const double mid = 0.5 * (left + right);
        if (staticResidual(m, c, a, lMTU, mid) > 0) left = mid;
        else right = mid;
      }
      const double root = 0.5 * (left + right);
      if (std::isnan(bestL) || std::abs(root - 1.0) < std::abs(bestL - 1.0)) bestL = root;
    }
    prevL = l;
    prevR = r;
  }
  if (std::isnan(bestL)) {
    // No stable root: the MTU is too long (tendon force exceeds every fiber force) or too short.
    const bool tooLong = staticResidual(m, c, a, lMTU, hi) > 0;
    out.normalized_fiber_length = tooLong ? hi : lo;
    out.force_residual = std::abs(staticResidual(m, c, a, lMTU, out.normalized_fiber_length));
    out.message = std::string("no force equilibrium for l_MTU = ") + std::to_string(lMTU) + " m; fiber set to the " +
                  (tooLong ? "upper" : "lower") + " bound";
    return out;
  }
  out.normalized_fiber_length = bestL;
  out.force_residual = std::abs(staticResidual(m, c, a, lMTU, bestL));
  out.converged = true;
  if (!o.velocity_dependent || vMTU == 0.0) return out;

  double x[2] = {bestL, 0.0};
  ceres::Problem problem;
  auto* cost = new ceres::AutoDiffCostFunction<VelocityEquilibriumResidual, 2, 2>(
      new VelocityEquilibriumResidual{m, c, a, lMTU, vMTU});
  problem.AddResidualBlock(cost, nullptr, x);
  problem.SetParameterLowerBound(x, 0, lo);
  problem.SetParameterUpperBound(x, 0, hi);
  problem.SetParameterLowerBound(x, 1, -1.0);
  problem.SetParameterUpperBound(x, 1, 1.0);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  double r[2];
  VelocityEquilibriumResidual{m, c, a, lMTU, vMTU}(x, r);
  if (summary.IsSolutionUsable() && std::abs(r[0]) < 1e-6 && std::abs(r[1]) < 1e-6) {
    out.normalized_fiber_length = x[0];
    out.normalized_fiber_velocity = x[1];
    out.force_residual = std::abs(r[0]);
  } else {
    out.message = "velocity-dependent equilibrium did not converge (" + summary.message +
                  "); kept the static solution";
  }
  return out;
}

MusculotendonEquilibrium equilibrate(const MusculotendonForce& mtu, SimTK::State& s,
                                     const MusculotendonEquilibriumOptions& o) {
  mtu.getSet().getForceSubsystem().getSystem().realize(s, SimTK::Stage::Velocity);
  const MusculotendonEquilibrium e =
      solveMusculotendonEquilibrium(mtu.getParameters(), mtu.getCurves(), mtu.getActivation(s), mtu.getMtuLength(s),
                                    mtu.getMtuVelocity(s), o);
  mtu.setNormalizedFiberLength(s, e.normalized_fiber_length);
  return e;
}

}  // namespace bioloco
