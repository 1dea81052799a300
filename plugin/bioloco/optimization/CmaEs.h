#pragma once
/** @file
 * (μ/μ_w, λ)-CMA-ES with cumulative step-size adaptation, rank-one + rank-μ covariance updates, box bounds and
 * IPOP restarts, for the controller optimizer.
 *
 * Source: N. Hansen, "The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772 (2016), and its reference
 * implementation purecmaes.m, with the tutorial's default constants (Table 1; no active update).
 * Bounds: Hansen's piecewise quadratic transform (c-cmaes `boundary_transformation.c`) or SCONE's reflection
 * (Hansen 2016). Restarts: IPOP, Auger & Hansen 2005 (Hansen 2016). Stop rules: libcmaes/pycma (Hansen 2016).
 * See docs/cmaes.md for the parameter space, defaults and measured evaluation counts.
 *
 * Usage (ask/tell; the caller may evaluate the λ samples in parallel):
 * @code
 *   bioloco::CmaEsOptions options;
 *   options.initial_sigma = 0.5;
 *   bioloco::CmaEs es(options, x0);
 *   while (!es.shouldStop()) {
 *     std::vector<Eigen::VectorXd> xs = es.ask();
 *     std::vector<double> costs(xs.size());
 *     for (size_t k = 0; k < xs.size(); ++k) costs[k] = f(xs[k]);
 *     es.tell(costs);
 *   }
 *   // es.bestX(), es.bestCost(), es.stopReason()
 * @endcode
 */
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace bioloco {

/** How samples are mapped into the box [lower_bounds, upper_bounds]. Either way the search distribution lives in
 *  unbounded internal coordinates ("genotype") and ask() returns the mapped, feasible points ("phenotype"); the
 *  mapping is the identity away from the bounds, so f only ever sees feasible x. */
enum class CmaEsBoundsHandling {
  /** Hansen's piecewise quadratic/linear periodic transform (c-cmaes `boundary_transformation.c`, libcmaes
   *  `pwq_bound_strategy`): identity on [lb + a_l, ub − a_u] with a = min((ub − lb)/2, (1 + |bound|)/20),
   *  quadratic next to the bounds, periodic outside. Smooth, so the distribution is not trapped (default). */
  kPiecewiseQuadratic,
  /** Mirror at the bounds (periodic with period 2·(ub − lb)), as SCONE's spot `reflective_boundary_transformer`:
   *  identity on [lb, ub]. */
  kReflect,
};

/** Why a run stopped (Hansen 2016). kNone while it is running. */
enum class CmaEsStopReason {
  kNone,
  kTargetCost,      ///< best cost ≤ CmaEsOptions::target_cost.
  kMaxEvaluations,  ///< evaluations ≥ CmaEsOptions::max_evaluations.
  kMaxGenerations,  ///< generation ≥ CmaEsOptions::max_generations.
  kTolFun,          ///< range of recent best costs and of the current generation < tol_fun.
  kTolX,            ///< σ·max(|p_c,i|, √C_ii) < tol_x in every coordinate.
  kTolUpSigma,      ///< σ/σ₀ > tol_up_sigma·max(D): σ diverges (the initial σ was far too small).
  kConditionCov,    ///< cond(C) > max_condition, or C lost positive definiteness.
  kNoEffectAxis,    ///< adding 0.1·σ·d_k·b_k to the mean does not change it (k = generation mod n).
  kNoEffectCoord,   ///< adding 0.2·σ·√C_ii to some m_i does not change it.
};

/** Short name of a stop reason ("target_cost", "tol_fun", ...). */
const char* toString(CmaEsStopReason reason);

/** Options of CmaEs (Ceres-style options struct). Defaults follow Hansen 2016 Table 1 and its stop rules.
 *
 *  Parameter space: CMA-ES searches directly in the caller's parameter units; there is no hidden affine
 *  rescaling. The sample distribution is N(m, σ²·C) with C = B·D²·Bᵀ. The overall step size σ carries the units
 *  of the parameters, and C is dimensionless and normalized so that its initial mean diagonal is 1 (C₀ = I, or
 *  C₀ = diag(D_i²) with Σ D_i² = n when per-parameter stds are given). Parameters should be encoded so that they
 *  have similar sensitivity (e.g. normalized multipliers of nominal values), and then C₀ = I is right. */
struct CmaEsOptions {
  /** Population size λ (samples per generation). 0 = default 4 + ⌊3·ln n⌋ (Hansen 2016 eq. 48). */
  int population_size = 0;
  /** Parent number μ (samples that are recombined into the new mean), 1 ≤ μ ≤ λ. 0 = default ⌊λ/2⌋. */
  int parent_number = 0;
  /** Initial step size σ₀ (parameter units) with C₀ = I. Hansen recommends about ¼ of the range of the optimum
   *  location per coordinate. Used only when initial_stds is empty. Default 0.3 (purecmaes). */
  double initial_sigma = 0.3;
  /** Per-parameter initial standard deviations std_i > 0 (units of parameter i), or empty. When set (size n), the
   *  initial distribution is N(x0, diag(std²)) through σ₀ = √(mean_i std_i²) and C₀ = diag(D_i²) with
   *  D_i = std_i/σ₀ (so σ₀·D_i = std_i; Hansen 2016, SCONE's pattern), and initial_sigma is ignored.
   *  SCONE's shorthand: std_i = max(0.1·|x0_i|, 0.01), or (ub_i − lb_i)/4 with bounds only. Default empty. */
  Eigen::VectorXd initial_stds;
  /** Lower / upper bounds (parameter units), both empty (unbounded, default) or both of size n with
   *  lower_bounds(i) < upper_bounds(i). Entries may be ∓infinity for one-sided or free coordinates. x0 must lie
   *  inside the bounds. */
  Eigen::VectorXd lower_bounds, upper_bounds;
  /** How samples are mapped into the bounds. Default kPiecewiseQuadratic. */
  CmaEsBoundsHandling bounds_handling = CmaEsBoundsHandling::kPiecewiseQuadratic;

  /** Stop after this many generations (per run; each IPOP restart gets its own). 0 = no limit (default). */
  int max_generations = 0;
  /** Stop once this many cost evaluations were told (checked after each generation, so a run may exceed it by
   *  up to λ − 1; minimizeCmaEs() counts all restarts together). 0 = no limit (default). */
  std::int64_t max_evaluations = 0;
  /** Stop when the best cost so far is ≤ target_cost (cost units). Default −∞ (never). */
  double target_cost = -std::numeric_limits<double>::infinity();
  /** TolFun (cost units): stop when the range of the best costs of the last 10 + ⌈30·n/λ⌉ generations and of
   *  all costs of the current generation is below tol_fun. Default 1e-12 (libcmaes TolHistFun). ≤ 0 disables. */
  double tol_fun = 1e-12;
  /** TolX (parameter units): stop when σ·max(|p_c,i|, √C_ii) < tol_x for all i. Default 1e-11 (pycma,
   *  c-cmaes). ≤ 0 disables. */
  double tol_x = 1e-11;
  /** TolUpSigma (dimensionless): stop when σ/σ₀ > tol_up_sigma·max_i D_i. Default 1e20 (pycma, libcmaes).
   *  ≤ 0 disables. */
  double tol_up_sigma = 1e20;
  /** ConditionCov: stop when the condition number of C, (max D / min D)², exceeds this. Default 1e14. */
  double max_condition = 1e14;
  /** NoEffectAxis / NoEffectCoord checks (Hansen 2016 App. B.3 "stopping criteria"). Default true. */
  bool check_no_effect = true;

  /** IPOP restarts in minimizeCmaEs() (Auger & Hansen 2005): after any stop other than kTargetCost or
   *  kMaxEvaluations, restart from x0 with σ₀ and λ multiplied by population_increase_factor. Default false. */
  bool ipop_restarts = false;
  /** Maximum number of IPOP restarts (libcmaes default 9). */
  int max_restarts = 9;
  /** Factor by which λ grows at each IPOP restart (and μ, when parent_number is set). Default 2. */
  double population_increase_factor = 2.0;
  /** Seed of the std::mt19937_64 sampler. Restart r of minimizeCmaEs() uses seed + r. Default 1. */
  std::uint64_t seed = 1;
};

/** The complete dynamic state of a CmaEs run, enough to resume it bit-exactly (the constants derive from n, λ, μ
 *  and the options). Matrices and vectors are in internal (genotype) coordinates except best_x. */
struct CmaEsState {
  int dimension = 0;            ///< n
  int population_size = 0;      ///< λ
  int parent_number = 0;        ///< μ
  int generation = 0;           ///< completed generations g
  std::int64_t evaluations = 0; ///< told evaluations
  int eigen_generation = 0;     ///< generation of the last eigendecomposition of C
  double sigma = 0;             ///< σ (parameter units)
  double initial_sigma = 0;     ///< σ₀, for TolUpSigma
  Eigen::VectorXd mean;         ///< m
  Eigen::VectorXd path_sigma;   ///< p_σ (conjugate evolution path)
  Eigen::VectorXd path_c;       ///< p_c (evolution path)
  Eigen::MatrixXd C;            ///< covariance matrix (dimensionless)
  Eigen::MatrixXd B;            ///< eigenvectors of C at the last decomposition (columns)
  Eigen::VectorXd D;            ///< square roots of the eigenvalues of C at the last decomposition
  Eigen::VectorXd best_x;       ///< best evaluated point so far (feasible coordinates); empty before any tell
  double best_cost = std::numeric_limits<double>::infinity();  ///< its cost
  std::vector<double> best_history;  ///< best cost of each of the last 10 + ⌈30n/λ⌉ generations (TolFun)
  Eigen::MatrixXd pending;      ///< genotypes of the samples of an ask() not yet told (n × λ), else 0 × 0
  CmaEsStopReason stop_reason = CmaEsStopReason::kNone;
  std::string rng;              ///< std::mt19937_64 state, as written by operator<<
};

/** Hansen's (μ/μ_w, λ)-CMA-ES (minimization), with an ask/tell interface. Deterministic for a given seed: the
 *  normal deviates come from std::mt19937_64 through the Box–Muller transform implemented here (not
 *  std::normal_distribution), consumed in pairs along the n × λ sample matrix in column-major order. */
class CmaEs {
 public:
  /** Starts a run at the mean x0 (feasible coordinates, size n ≥ 1). Throws std::invalid_argument on invalid
   *  options or x0 outside the bounds. */
  CmaEs(const CmaEsOptions& options, const Eigen::VectorXd& x0);

  /** Draws the λ samples of the next generation, already mapped into the bounds. Must alternate with tell();
   *  throws std::logic_error when the previous ask() was not told yet. */
  std::vector<Eigen::VectorXd> ask();
  /** Ranks the samples of the last ask() by cost (to minimize; same order as ask()) and updates the mean, the
   *  evolution paths, C, σ and the stop reason. A NaN or ±infinite cost counts as worse than every finite cost
   *  (ties keep sample order). Throws std::logic_error without a pending ask() or on a size mismatch. */
  void tell(const std::vector<double>& costs);

  /** True once a stop criterion holds (ask() still works, for a caller who wants to continue). */
  bool shouldStop() const { return stop_reason_ != CmaEsStopReason::kNone; }
  CmaEsStopReason stopReason() const { return stop_reason_; }

  int dimension() const { return n_; }
  int populationSize() const { return lambda_; }
  int parentNumber() const { return mu_; }
  /** Recombination weights w_1..w_μ ∝ ln(μ_w + ½) − ln i, Σw = 1, with μ_w = λ/2 when μ = ⌊λ/2⌋ (so
   *  ln((λ + 1)/2) − ln i, Hansen 2016 eq. 49 and purecmaes) and μ_w = μ otherwise. */
  const Eigen::VectorXd& weights() const { return weights_; }
  /** Variance-effective selection mass μ_eff = (Σw)²/Σw². */
  double muEff() const { return mueff_; }
  /** Distribution mean m in internal coordinates (equal to feasible ones without bounds). */
  const Eigen::VectorXd& mean() const { return mean_; }
  /** Distribution mean mapped into the bounds (the point to use when the run is stopped without a better best). */
  Eigen::VectorXd feasibleMean() const { return toFeasible(mean_); }
  /** Overall step size σ (parameter units). */
  double sigma() const { return sigma_; }
  /** Covariance matrix C (dimensionless; the sample covariance is σ²·C). */
  const Eigen::MatrixXd& covariance() const { return C_; }
  /** Best evaluated point so far (feasible coordinates) and its cost; empty / +∞ before any finite cost. */
  const Eigen::VectorXd& bestX() const { return best_x_; }
  double bestCost() const { return best_cost_; }
  /** Completed generations and told cost evaluations. */
  int generation() const { return generation_; }
  std::int64_t evaluations() const { return evaluations_; }
  const CmaEsOptions& options() const { return options_; }
  /** Maps internal coordinates into the bounds (identity without bounds). */
  Eigen::VectorXd toFeasible(const Eigen::VectorXd& genotype) const;

  /** The complete state (see CmaEsState) and a run rebuilt from it; `options` supplies bounds and stop rules
   *  and must have the bounds of the original run (λ and μ come from the state). */
  CmaEsState getState() const;
  static CmaEs fromState(const CmaEsOptions& options, const CmaEsState& state);
  /** The state as line-based text ("key values...", doubles as their shortest exact text, so it round-trips exactly), and back. */
  std::string serialize() const;
  static CmaEs deserialize(const CmaEsOptions& options, const std::string& text);

 private:
  CmaEs(const CmaEsOptions& options, int n, int lambda, int mu);  // constants only
  bool updateEigensystemOk();  // false when C is not positive definite
  void updateStopReason(const std::vector<double>& costs, bool eigen_ok);

  CmaEsOptions options_;
  // Constants (Hansen 2016 Table 1; Hansen 2016).
  int n_ = 0, lambda_ = 0, mu_ = 0;
  Eigen::VectorXd weights_;
  double mueff_ = 0, cs_ = 0, ds_ = 0, cc_ = 0, c1_ = 0, cmu_ = 0, chi_n_ = 0;
  double eigen_gap_ = 0;  ///< generations between eigendecompositions, 1/(10·n·(c1 + cμ)) (purecmaes)
  int history_length_ = 0;
  bool bounded_ = false;
  Eigen::VectorXd al_, au_;  ///< pwq transform margins
  // Dynamic state (mirrors CmaEsState).
  std::mt19937_64 rng_;
  int generation_ = 0, eigen_generation_ = 0;
  std::int64_t evaluations_ = 0;
  double sigma_ = 0, sigma0_ = 0;
  Eigen::VectorXd mean_, ps_, pc_, D_;
  Eigen::MatrixXd C_, B_, inv_sqrt_C_;
  Eigen::VectorXd best_x_;
  double best_cost_ = std::numeric_limits<double>::infinity();
  std::vector<double> best_history_;
  Eigen::MatrixXd pending_;
  CmaEsStopReason stop_reason_ = CmaEsStopReason::kNone;
};

/** Result of minimizeCmaEs(). */
struct CmaEsResult {
  Eigen::VectorXd x;                 ///< best point found (feasible coordinates)
  double cost = std::numeric_limits<double>::infinity();  ///< its cost
  std::int64_t evaluations = 0;      ///< cost evaluations over all runs
  int generations = 0;               ///< generations over all runs
  int restarts = 0;                  ///< IPOP restarts done
  int final_population_size = 0;     ///< λ of the last run
  CmaEsStopReason stop_reason = CmaEsStopReason::kNone;  ///< why the last run stopped
};

/** Minimizes `cost` from x0 with CmaEs, serially, with IPOP restarts when options.ipop_restarts (each restart
 *  from x0 with σ₀, λ ← λ·population_increase_factor and seed + r; the best point over all runs is returned).
 *  At least one stop rule must be finite (max_generations, max_evaluations or the tolerances). */
CmaEsResult minimizeCmaEs(const std::function<double(const Eigen::VectorXd&)>& cost, const Eigen::VectorXd& x0,
                          const CmaEsOptions& options);

}  // namespace bioloco
