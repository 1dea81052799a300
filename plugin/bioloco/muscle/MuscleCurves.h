#pragma once
/** @file
 * Normalized Hill-type element laws of a musculotendon unit (MTU).
 *
 * Source: Geyer & Herr 2010 (GH2010), IEEE TNSRE 18(3), as implemented in Geyer's Simulink model
 * (`nms_model.mdl`). The paper (Wang et al. 2012, §3.1) names
 * the elements but leaves their analytic forms to its (unavailable) supplement, so bioloco uses GH2010's forms
 * and makes every open choice a named option in MuscleCurveParameters.
 *
 * Conventions: forces are normalized by the maximum isometric force F0 (dimensionless); fiber length is
 * normalized by the optimal fiber length, l̃ = l_CE / l_opt; fiber velocity is normalized by v_max·l_opt,
 * ṽ = v_CE / (v_max·l_opt), **negative when shortening**; tendon strain ε = (l_SE − l_slack)/l_slack.
 *
 * All functions are templates so that Ceres can differentiate them with automatic differentiation
 * (see MusculotendonEquilibrium). They use unqualified math calls so argument-dependent lookup finds
 * the overloads of a Jet type.
 */
#include <cmath>
#include <string>

namespace bioloco {

/** Which series-elastic (tendon) law to use. */
enum class TendonCurve {
  /** GH2010: f_SE = (ε/ε_ref)² for ε > 0, else 0. */
  Gh2010Quadratic,
  /** Thelen 2003 (OpenSim Thelen2003Muscle): exponential toe region up to normalized force 0.33, linear
   *  above (k_toe = 3, ε_toe = 0.609·ε_ref, k_lin = 1.712/ε_ref), so f_SE(ε_ref) = 1.003. An alternative
   *  stiffness profile for sensitivity studies. */
  Thelen2003Exponential,
};

/** Constants and options of the element laws; defaults are GH2010's values (Geyer & Herr 2010).
 *  The muscle-set YAML file sets every value explicitly (`curves:` block); these defaults only document them. */
struct MuscleCurveParameters {
  /** Tendon reference strain at which f_SE = 1 (GH2010 ε_ref = 0.04). */
  double tendon_reference_strain = 0.04;
  /** Series-elastic law. */
  TendonCurve tendon_curve = TendonCurve::Gh2010Quadratic;
  /** Width w of the force–length curve in l_opt (GH2010 w = 0.56). */
  double fl_width = 0.56;
  /** f_L at l̃ = 1 ± w (GH2010 c = ln 0.05 → f_L(1 ± w) = 0.05). Stored as the value, not its log. */
  double fl_value_at_width = 0.05;
  /** Exponent of the force–length curve f_L = exp(c·|(l̃−1)/w|^n). GH2010 uses n = 3; a re-implementation
   *  citing the paper's supplement uses 4 (unverified). Option `fl_exponent`. */
  double fl_exponent = 3.0;
  /** Curvature K of the force–velocity curve (GH2010 K = 5). */
  double fv_curvature = 5.0;
  /** Eccentric force enhancement N (GH2010 N = 1.5): f_V(ṽ = 1) = N. */
  double fv_eccentric_force = 1.5;
  /** Eccentric shape factor (GH2010 7.56) in f_V = N + (N−1)(ṽ−1)/(7.56·K·ṽ + 1). */
  double fv_eccentric_shape = 7.56;
  /** Slope dṽ/df_V of the inverse force–velocity law beyond f_V > N (GH2010 mdl: 0.01). Keeps ṽ finite
   *  when the fiber is asked for more force than it can hold. */
  double fv_inverse_extension_slope = 0.01;
  /** Whether the parallel-elastic force is multiplied by f_V, as in GH2010's mdl (f_SE + f_BE =
   *  (a·f_L + f_PE)·f_V). The paper's §3.1 text reads F_MTU = F_CE + F_PE (additive: false).
   *  Option `pe_scaled_by_fv`, GH2010 default. */
  bool pe_scaled_by_fv = true;
  /** Floor of the denominator of the force–velocity inversion (a·f_L [+ f_PE]). With a ≥ 0.01 the floor only
   *  matters far from l_opt, where f_L underflows; it bounds ṽ and avoids a division by zero. */
  double fv_denominator_floor = 1e-3;
  /** Fiber damping β (normalized: force β·ṽ·F0, i.e. β·F0 at ṽ = 1) added to the fiber side of the force
   *  balance, f_SE + f_BE = (a·f_L [+ f_PE])·f_V(ṽ) [+ f_PE] + β·ṽ, which is then solved for ṽ (Newton with a
   *  bracket). GH2010 and the paper have none (β = 0, the default, which keeps the closed-form inversion).
   *  Millard et al. 2013 (J Biomech Eng 135(2), OpenSim Millard2012EquilibriumMuscle `fiber_damping`, default
   *  0.1) use it to bound the fiber velocity; here it also removes the stiff fiber mode of a lightly activated
   *  MTU (rate ≈ v_max·k_SE/(β + (1+K)·a·f_L), docs/benchmarks.md). Option `fiber_damping`. */
  double fiber_damping = 0.0;
  /** Whether activation follows excitation through first-order dynamics ȧ = (u − a)/τ (GH2010, the paper's §3.1;
   *  default) or equals it instantly, a = u (the paper's §6 ablation "no activation dynamics"). The activation
   *  state is then held constant and unused. Option `activation_dynamics`. */
  bool activation_dynamics = true;
};

/** Parses "gh2010_quadratic" / "thelen2003_exponential"; returns false for anything else. */
bool parseTendonCurve(const std::string& name, TendonCurve* out);
std::string toString(TendonCurve curve);

/** Force–length relation f_L(l̃) = exp(ln(f_w)·|(l̃−1)/w|^n); f_L(1) = 1, f_L(1 ± w) = f_w. */
template <class T>
T forceLength(const MuscleCurveParameters& p, const T& lTilde) {
  using std::abs;
  using std::exp;
  using std::pow;
  const double c = std::log(p.fl_value_at_width);
  const T x = abs((lTilde - 1.0) / p.fl_width);
  if (p.fl_exponent == 3.0) return exp(c * (x * x * x));  // GH2010's exponent: no pow() (hot: every MTU, every realization)
  if (p.fl_exponent == 4.0) return exp(c * ((x * x) * (x * x)));
  return exp(c * pow(x, p.fl_exponent));
}

/** Parallel elastic element f_PE = ((l̃−1)/w)² for l̃ > 1, else 0 (GH2010). */
template <class T>
T parallelElastic(const MuscleCurveParameters& p, const T& lTilde) {
  if (lTilde <= 1.0) return T(0.0);
  const T x = (lTilde - 1.0) / p.fl_width;
  return x * x;
}

/** Buffer elastic element f_BE = ((l̃−(1−w))/(w/2))² for l̃ < 1 − w, else 0 (GH2010): resists fiber
 *  shortening far below l_opt, so a slack MTU keeps a bounded fiber length. */
template <class T>
T bufferElastic(const MuscleCurveParameters& p, const T& lTilde) {
  const double lMin = 1.0 - p.fl_width;
  if (lTilde >= lMin) return T(0.0);
  const T x = (lTilde - lMin) / (0.5 * p.fl_width);
  return x * x;
}

/** Series elastic element (tendon) force f_SE(ε); f_SE(ε_ref) = 1 for GH2010 (1.003 for Thelen 2003). */
template <class T>
T seriesElastic(const MuscleCurveParameters& p, const T& strain) {
  using std::exp;
  if (strain <= 0.0) return T(0.0);
  const T x = strain / p.tendon_reference_strain;
  switch (p.tendon_curve) {
    case TendonCurve::Gh2010Quadratic:
      return x * x;
    case TendonCurve::Thelen2003Exponential: {
      // Thelen 2003 with F_toe = 0.33, k_toe = 3, scaled so that f(ε_ref) = 1.
      const double kToe = 3.0, fToe = 1.0 / 3.0;
      const double e = std::exp(kToe);
      const double xToe = 0.609;  // normalized toe strain ε_toe/ε_ref (Thelen 2003: 0.609·ε0)
      const double kLin = 1.712;  // linear stiffness 1.712/ε0, per unit of x = ε/ε0
      if (x <= xToe) return fToe / (e - 1.0) * (exp(kToe * x / xToe) - 1.0);
      return kLin * (x - xToe) + fToe;
    }
  }
  return x * x;
}

/** Force–velocity relation f_V(ṽ) (GH2010): concentric (ṽ < 0) (1+ṽ)/(1−Kṽ), zero at ṽ = −1 and clamped at 0
 *  below; eccentric N + (N−1)(ṽ−1)/(7.56Kṽ+1), tending to N + (N−1)/(7.56K) as ṽ → ∞. */
template <class T>
T forceVelocity(const MuscleCurveParameters& p, const T& vTilde) {
  const double K = p.fv_curvature, N = p.fv_eccentric_force;
  if (vTilde < 0.0) {
    if (vTilde <= -1.0) return T(0.0);
    return (1.0 + vTilde) / (1.0 - K * vTilde);
  }
  return N + (N - 1.0) * (vTilde - 1.0) / (p.fv_eccentric_shape * K * vTilde + 1.0);
}

/** Inverse force–velocity relation ṽ(f_V) as GH2010's mdl: exact inverse for 0 ≤ f_V ≤ N, ṽ = −1 for
 *  f_V ≤ 0, and a linear extension ṽ = 1 + s·(f_V − N) beyond N (s = fv_inverse_extension_slope). */
template <class T>
T inverseForceVelocity(const MuscleCurveParameters& p, const T& fV) {
  const double K = p.fv_curvature, N = p.fv_eccentric_force;
  if (fV <= 0.0) return T(-1.0);
  if (fV <= 1.0) return (fV - 1.0) / (1.0 + K * fV);
  if (fV <= N) {
    const T z = (fV - N) / (N - 1.0);
    return (1.0 + z) / (1.0 - p.fv_eccentric_shape * K * z);
  }
  return 1.0 + p.fv_inverse_extension_slope * (fV - N);
}

/** The forward law that inverseForceVelocity inverts, including its extension: f_V = 0 for ṽ ≤ −1, GH2010's
 *  law on (−1, 1], and f_V = N + (ṽ − 1)/s beyond ṽ = 1. Continuous and non-decreasing; used where the force
 *  balance with fiber damping is solved for ṽ. */
inline double extendedForceVelocity(const MuscleCurveParameters& p, double vTilde, double* slope = nullptr) {
  const double K = p.fv_curvature, N = p.fv_eccentric_force, c = p.fv_eccentric_shape * K;
  double f, df;
  if (vTilde <= -1.0) {
    f = 0.0;
    df = 0.0;
  } else if (vTilde <= 0.0) {
    const double d = 1.0 - K * vTilde;
    f = (1.0 + vTilde) / d;
    df = (1.0 + K) / (d * d);
  } else if (vTilde <= 1.0) {
    const double d = c * vTilde + 1.0;
    f = N + (N - 1.0) * (vTilde - 1.0) / d;
    df = (N - 1.0) * (1.0 + c) / (d * d);
  } else {
    f = N + (vTilde - 1.0) / p.fv_inverse_extension_slope;
    df = 1.0 / p.fv_inverse_extension_slope;
  }
  if (slope) *slope = df;
  return f;
}

}  // namespace bioloco
