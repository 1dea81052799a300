// Tests of bioloco::CmaEs against the reference evaluation counts in docs/cmaes.md (from Hansen's tutorial and purecmaes.m) and for bounds,
// determinism, checkpoint/resume and robustness. Reproduce the tables in docs/cmaes.md with
//   ./build/tests/bioloco_tests --gtest_filter='CmaEs*'
#include "bioloco/optimization/CmaEs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace bioloco {
namespace {

using Eigen::VectorXd;
using Cost = std::function<double(const VectorXd&)>;

double sphere(const VectorXd& x) { return x.squaredNorm(); }

// f = Σ 10^(6(i−1)/(n−1))·x_i², condition 1e6 (Hansen 2016).
double ellipsoid(const VectorXd& x) {
  const Eigen::Index n = x.size();
  double f = 0;
  for (Eigen::Index i = 0; i < n; ++i) f += std::pow(1e6, static_cast<double>(i) / (n - 1)) * x(i) * x(i);
  return f;
}

// f = Σ 100·(x_{i+1} − x_i²)² + (1 − x_i)².
double rosenbrock(const VectorXd& x) {
  double f = 0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
    f += 100 * std::pow(x(i + 1) - x(i) * x(i), 2) + std::pow(1 - x(i), 2);
  return f;
}

double rastrigin(const VectorXd& x) {
  double f = 10.0 * x.size();
  for (Eigen::Index i = 0; i < x.size(); ++i) f += x(i) * x(i) - 10 * std::cos(2 * 3.14159265358979323846 * x(i));
  return f;
}

// Runs one CMA-ES without restarts until f ≤ 1e-8 (Hansen 2016 settings); returns the evaluations used, or −1
// when another stop rule ended the run first.
std::int64_t evaluationsToTarget(const Cost& f, const VectorXd& x0, double sigma0, std::uint64_t seed,
                                 std::int64_t max_evaluations) {
  CmaEsOptions o;
  o.initial_sigma = sigma0;
  o.seed = seed;
  o.target_cost = 1e-8;
  o.max_evaluations = max_evaluations;
  const CmaEsResult r = minimizeCmaEs(f, x0, o);
  return r.stop_reason == CmaEsStopReason::kTargetCost ? r.evaluations : -1;
}

struct Benchmark {
  std::int64_t median = 0, min = 0, max = 0;
  int successes = 0, runs = 0;
  std::vector<std::int64_t> counts;  // successful runs, sorted
};

Benchmark runBenchmark(const char* name, const Cost& f, const VectorXd& x0, int seeds, std::int64_t max_evals) {
  Benchmark b;
  b.runs = seeds;
  for (int s = 1; s <= seeds; ++s) {
    const std::int64_t e = evaluationsToTarget(f, x0, 0.5, static_cast<std::uint64_t>(s), max_evals);
    if (e > 0) b.counts.push_back(e);
  }
  std::sort(b.counts.begin(), b.counts.end());
  b.successes = static_cast<int>(b.counts.size());
  if (!b.counts.empty()) {
    b.median = b.counts[b.counts.size() / 2];
    b.min = b.counts.front();
    b.max = b.counts.back();
  }
  std::printf("[ CMA-ES   ] %s n=%d: median %lld [%lld-%lld] evaluations, %d/%d seeds reached f<1e-8\n", name,
              static_cast<int>(x0.size()), static_cast<long long>(b.median), static_cast<long long>(b.min),
              static_cast<long long>(b.max), b.successes, b.runs);
  ::testing::Test::RecordProperty(std::string(name) + "_median_evaluations", static_cast<int>(b.median));
  return b;
}

int countInBand(const Benchmark& b, std::int64_t lo, std::int64_t hi) {
  return static_cast<int>(std::count_if(b.counts.begin(), b.counts.end(), [&](auto e) { return lo <= e && e <= hi; }));
}

// Runs `generations` ask/tell steps of `es` on f, returning every sample (for bit-exact comparisons).
std::vector<VectorXd> step(CmaEs& es, const Cost& f, int generations) {
  std::vector<VectorXd> all;
  for (int g = 0; g < generations; ++g) {
    const auto xs = es.ask();
    std::vector<double> c;
    for (const auto& x : xs) c.push_back(f(x));
    es.tell(c);
    all.insert(all.end(), xs.begin(), xs.end());
  }
  return all;
}

bool bitEqual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

bool bitEqual(const std::vector<VectorXd>& a, const std::vector<VectorXd>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!bitEqual(a[i], b[i])) return false;
  return true;
}

void expectSameRun(const CmaEs& a, const CmaEs& b) {
  EXPECT_TRUE(bitEqual(a.mean(), b.mean()));
  EXPECT_TRUE(bitEqual(a.covariance(), b.covariance()));
  const double sa = a.sigma(), sb = b.sigma();
  EXPECT_EQ(std::memcmp(&sa, &sb, sizeof(double)), 0) << sa << " vs " << sb;
  EXPECT_TRUE(bitEqual(a.bestX(), b.bestX()));
  EXPECT_EQ(a.bestCost(), b.bestCost());
  EXPECT_EQ(a.generation(), b.generation());
  EXPECT_EQ(a.evaluations(), b.evaluations());
  EXPECT_EQ(a.stopReason(), b.stopReason());
  EXPECT_EQ(a.serialize(), b.serialize());
}

// ------------------------------------------------------------------------------------------------------------
// Constants

TEST(CmaEs, DefaultStrategyParameters) {
  const CmaEs es(CmaEsOptions{}, VectorXd::Zero(10));
  EXPECT_EQ(es.populationSize(), 10);  // 4 + ⌊3 ln 10⌋
  EXPECT_EQ(es.parentNumber(), 5);
  EXPECT_NEAR(es.weights().sum(), 1.0, 1e-15);
  EXPECT_GT(es.weights()(0), es.weights()(4));
  EXPECT_NEAR(es.muEff(), 3.1672, 1e-3);  // (Σw)²/Σw² with w_i ∝ ln 5.5 − ln i
  EXPECT_EQ(CmaEs(CmaEsOptions{}, VectorXd::Zero(124)).populationSize(), 18);  // cmaes.md: the paper's n
  const CmaEs es100(CmaEsOptions{}, VectorXd::Zero(100));
  EXPECT_EQ(es100.populationSize(), 17);
  EXPECT_EQ(es100.parentNumber(), 8);
  // Odd λ: w_i ∝ ln((λ + 1)/2) − ln i = ln 9 − ln i (Hansen 2016 eq. 49, purecmaes).
  EXPECT_NEAR(es100.weights()(7) / es100.weights()(0), (std::log(9.0) - std::log(8.0)) / std::log(9.0), 1e-14);
  CmaEsOptions o;
  o.parent_number = 3;  // explicit μ: w_i ∝ ln(μ + ½) − ln i
  const CmaEs es3(o, VectorXd::Zero(10));
  EXPECT_NEAR(es3.weights()(2) / es3.weights()(0), (std::log(3.5) - std::log(3.0)) / std::log(3.5), 1e-14);
}

TEST(CmaEs, PerParameterInitialStds) {
  CmaEsOptions o;
  o.initial_stds = (VectorXd(3) << 0.1, 0.2, 0.4).finished();
  const CmaEs es(o, VectorXd::Zero(3));
  const double sigma0 = std::sqrt((0.01 + 0.04 + 0.16) / 3);  // Hansen 2016
  EXPECT_DOUBLE_EQ(es.sigma(), sigma0);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(es.sigma() * std::sqrt(es.covariance()(i, i)), o.initial_stds(i), 1e-15);  // σ₀·D_i = std_i
  EXPECT_NEAR(es.covariance().trace(), 3.0, 1e-14);
}

TEST(CmaEs, RejectsInvalidUse) {
  CmaEsOptions o;
  EXPECT_THROW(CmaEs(o, VectorXd()), std::invalid_argument);
  o.lower_bounds = VectorXd::Zero(2);
  o.upper_bounds = VectorXd::Ones(2);
  EXPECT_THROW(CmaEs(o, VectorXd::Constant(2, 2.0)), std::invalid_argument);  // x0 outside the bounds
  CmaEs es(CmaEsOptions{}, VectorXd::Zero(2));
  EXPECT_THROW(es.tell(std::vector<double>(es.populationSize(), 0.0)), std::logic_error);
  es.ask();
  EXPECT_THROW(es.ask(), std::logic_error);
  EXPECT_THROW(es.tell({1.0}), std::logic_error);
}

// ------------------------------------------------------------------------------------------------------------
// Reference evaluation counts (Hansen 2016: target f < 1e-8, σ0 = 0.5, no restarts, seeds 1..21, n = 10,
// x0 = 1 for sphere/ellipsoid and 0 for Rosenbrock). Our RNG differs from NumPy's, so only the bands are
// comparable, not the individual runs.

TEST(CmaEsBenchmark, Sphere10D) {
  const Benchmark b = runBenchmark("sphere", sphere, VectorXd::Ones(10), 21, 20000);
  EXPECT_EQ(b.successes, 21);
  EXPECT_GE(b.median, 1000);  // band 1000–1800 (textbook 1310 [1210–1460])
  EXPECT_LE(b.median, 1800);
  EXPECT_EQ(countInBand(b, 1000, 1800), 21);
}

TEST(CmaEsBenchmark, Ellipsoid10D) {
  const Benchmark b = runBenchmark("ellipsoid", ellipsoid, VectorXd::Ones(10), 21, 50000);
  EXPECT_EQ(b.successes, 21);
  EXPECT_GE(b.median, 4500);  // band 4500–7000 (textbook 5650 [5060–5840])
  EXPECT_LE(b.median, 7000);
  EXPECT_EQ(countInBand(b, 4500, 7000), 21);
}

TEST(CmaEsBenchmark, Rosenbrock10D) {
  const Benchmark b = runBenchmark("rosenbrock", rosenbrock, VectorXd::Zero(10), 21, 50000);
  // Band 4500–9000 in ≥ 90 % of seeds (19/21); the others may end in the local optimum near x_1 ≈ −1.
  EXPECT_GE(countInBand(b, 4500, 9000), 19);
  EXPECT_GE(b.median, 4500);  // textbook 5920 [4890–7870]
  EXPECT_LE(b.median, 9000);
}

TEST(CmaEsBenchmark, Sphere100D) {
  // Hansen 2016: λ = 17, 3 seeds, band 9500–12 000 (textbook 10 710 [10 591–10 897]).
  const Benchmark b = runBenchmark("sphere100", sphere, VectorXd::Ones(100), 3, 30000);
  EXPECT_EQ(b.successes, 3);
  EXPECT_EQ(countInBand(b, 9500, 12000), 3);
}

// Hansen 2016 marks this one slow/optional (band 3.3e5–4.5e5, 3 seeds, about 50 s); run it with
// --gtest_also_run_disabled_tests --gtest_filter='CmaEsBenchmark.DISABLED_Ellipsoid100D'.
TEST(CmaEsBenchmark, DISABLED_Ellipsoid100D) {
  const Benchmark b = runBenchmark("ellipsoid100", ellipsoid, VectorXd::Ones(100), 3, 1000000);
  EXPECT_EQ(b.successes, 3);
  EXPECT_EQ(countInBand(b, 330000, 450000), 3);
}

// ------------------------------------------------------------------------------------------------------------
// Invariance (Hansen 2016): CMA-ES uses ranks only, so exp(f) gives the identical trajectory.

TEST(CmaEsInvariance, MonotoneTransformGivesIdenticalTrajectory) {
  CmaEsOptions o;
  o.initial_sigma = 0.5;
  o.seed = 7;
  CmaEs a(o, VectorXd::Ones(6)), b(o, VectorXd::Ones(6));
  const auto xa = step(a, sphere, 60);
  const auto xb = step(b, [](const VectorXd& x) { return std::exp(sphere(x)); }, 60);
  EXPECT_TRUE(bitEqual(xa, xb));
  EXPECT_TRUE(bitEqual(a.mean(), b.mean()));
  EXPECT_TRUE(bitEqual(a.covariance(), b.covariance()));
}

// ------------------------------------------------------------------------------------------------------------
// Bounds

void checkBounds(CmaEsBoundsHandling handling) {
  CmaEsOptions o;
  o.bounds_handling = handling;
  o.initial_sigma = 1.0;
  const int n = 5;
  const double inf = std::numeric_limits<double>::infinity();
  o.lower_bounds = (VectorXd(n) << -1, -1, 0.5, -inf, -inf).finished();
  o.upper_bounds = (VectorXd(n) << 2, 2, inf, 0.25, inf).finished();
  // Optimum at (3, −3, −3, 3, 1): outside the box in the first four coordinates, so the best feasible point
  // is (2, −1, 0.5, 0.25, 1).
  const VectorXd opt = (VectorXd(n) << 3, -3, -3, 3, 1).finished();
  const Cost f = [&](const VectorXd& x) { return (x - opt).squaredNorm(); };
  CmaEs es(o, (VectorXd(n) << 0, 1.99, 0.5, 0.25, 0).finished());  // x0 may lie on or next to a bound
  int violations = 0;
  for (int g = 0; g < 300 && !es.shouldStop(); ++g) {
    const auto xs = es.ask();
    std::vector<double> c;
    for (const auto& x : xs) {
      for (int i = 0; i < n; ++i) violations += !(x(i) >= o.lower_bounds(i) && x(i) <= o.upper_bounds(i));
      c.push_back(f(x));
    }
    es.tell(c);
  }
  EXPECT_EQ(violations, 0);
  const VectorXd expected = (VectorXd(n) << 2, -1, 0.5, 0.25, 1).finished();
  EXPECT_LT((es.bestX() - expected).cwiseAbs().maxCoeff(), 1e-3) << es.bestX().transpose();
  const VectorXd m = es.feasibleMean();
  for (int i = 0; i < n; ++i) EXPECT_TRUE(m(i) >= o.lower_bounds(i) && m(i) <= o.upper_bounds(i));
}

TEST(CmaEsBounds, PiecewiseQuadraticSamplesStayInside) { checkBounds(CmaEsBoundsHandling::kPiecewiseQuadratic); }
TEST(CmaEsBounds, ReflectSamplesStayInside) { checkBounds(CmaEsBoundsHandling::kReflect); }

TEST(CmaEsBounds, TransformIsIdentityInsideAndStartsAtX0) {
  CmaEsOptions o;
  o.lower_bounds = VectorXd::Constant(2, -1.0);
  o.upper_bounds = VectorXd::Constant(2, 1.0);
  const VectorXd x0 = (VectorXd(2) << 0.3, -0.99).finished();  // second coordinate in the quadratic zone
  const CmaEs es(o, x0);
  EXPECT_NEAR((es.feasibleMean() - x0).norm(), 0.0, 1e-15);
  EXPECT_EQ(es.toFeasible(VectorXd::Constant(2, 0.5))(0), 0.5);
  EXPECT_NEAR(es.toFeasible(VectorXd::Constant(2, 100.3))(0), es.toFeasible(VectorXd::Constant(2, 100.3 - 4.4))(0),
              1e-12);  // period 2·(ub − lb + a_l + a_u) = 4.4
}

// ------------------------------------------------------------------------------------------------------------
// Determinism and checkpoint/resume

TEST(CmaEsDeterminism, SameSeedGivesBitIdenticalRuns) {
  CmaEsOptions o;
  o.initial_sigma = 0.5;
  o.seed = 42;
  CmaEs a(o, VectorXd::Zero(8)), b(o, VectorXd::Zero(8));
  EXPECT_TRUE(bitEqual(step(a, rosenbrock, 150), step(b, rosenbrock, 150)));
  expectSameRun(a, b);
  o.seed = 43;
  CmaEs c(o, VectorXd::Zero(8));
  step(c, rosenbrock, 150);
  EXPECT_FALSE(bitEqual(a.mean(), c.mean()));

  o.seed = 5;  // whole minimize() loops, with bounds and IPOP restarts
  o.ipop_restarts = true;
  o.max_restarts = 2;
  o.max_generations = 100;
  o.lower_bounds = VectorXd::Constant(4, -5.12);
  o.upper_bounds = VectorXd::Constant(4, 5.12);
  const CmaEsResult r1 = minimizeCmaEs(rastrigin, VectorXd::Constant(4, 3.0), o);
  const CmaEsResult r2 = minimizeCmaEs(rastrigin, VectorXd::Constant(4, 3.0), o);
  EXPECT_TRUE(bitEqual(r1.x, r2.x));
  EXPECT_EQ(r1.evaluations, r2.evaluations);
}

TEST(CmaEsState, SerializeMidRunContinuesBitExactly) {
  CmaEsOptions o;
  o.initial_sigma = 0.5;
  o.seed = 3;
  o.lower_bounds = VectorXd::Constant(7, -4.0);
  o.upper_bounds = VectorXd::Constant(7, 4.0);
  CmaEs uninterrupted(o, VectorXd::Zero(7));
  const auto x_ref = step(uninterrupted, rosenbrock, 400);

  CmaEs first(o, VectorXd::Zero(7));
  auto x_run = step(first, rosenbrock, 150);
  const std::string text = first.serialize();
  CmaEs resumed = CmaEs::deserialize(o, text);
  EXPECT_EQ(resumed.serialize(), text);  // exact round trip of every double and of the RNG
  expectSameRun(first, resumed);
  // Resume again from a checkpoint taken between ask() and tell() (pending samples are part of the state).
  const auto xs = resumed.ask();
  CmaEs resumed2 = CmaEs::deserialize(o, resumed.serialize());
  std::vector<double> c;
  for (const auto& x : xs) c.push_back(rosenbrock(x));
  resumed2.tell(c);
  x_run.insert(x_run.end(), xs.begin(), xs.end());
  // And through getState()/fromState().
  CmaEs resumed3 = CmaEs::fromState(o, resumed2.getState());
  const auto tail = step(resumed3, rosenbrock, 249);
  x_run.insert(x_run.end(), tail.begin(), tail.end());

  EXPECT_TRUE(bitEqual(x_ref, x_run));
  expectSameRun(uninterrupted, resumed3);
}

// ------------------------------------------------------------------------------------------------------------
// Robustness

TEST(CmaEsRobustness, NonFiniteCostsCountAsWorst) {
  // The sphere, but NaN in a half-space and +inf/−inf for every 5th/7th evaluation: still converges.
  int calls = 0;
  const Cost f = [&](const VectorXd& x) {
    ++calls;
    if (x(0) > 1.5) return std::numeric_limits<double>::quiet_NaN();
    if (calls % 5 == 0) return std::numeric_limits<double>::infinity();
    if (calls % 7 == 0) return -std::numeric_limits<double>::infinity();
    return sphere(x);
  };
  CmaEsOptions o;
  o.initial_sigma = 1.0;
  o.target_cost = 1e-10;
  o.max_evaluations = 20000;
  const CmaEsResult r = minimizeCmaEs(f, VectorXd::Ones(5), o);
  EXPECT_EQ(r.stop_reason, CmaEsStopReason::kTargetCost);
  EXPECT_LT(r.cost, 1e-10);
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_LT(r.x.norm(), 1e-4);

  // A generation of nothing but NaN does not corrupt the state.
  CmaEs es(o, VectorXd::Ones(3));
  es.ask();
  es.tell(std::vector<double>(es.populationSize(), std::numeric_limits<double>::quiet_NaN()));
  EXPECT_TRUE(es.mean().allFinite());
  EXPECT_TRUE(std::isfinite(es.sigma()));
  EXPECT_TRUE(std::isinf(es.bestCost()));
  step(es, sphere, 5);
  EXPECT_TRUE(std::isfinite(es.bestCost()));
}

TEST(CmaEsRobustness, StopsOnTolerancesAndLimits) {
  CmaEsOptions o;
  o.initial_sigma = 0.5;
  EXPECT_EQ(minimizeCmaEs(sphere, VectorXd::Ones(4), o).stop_reason, CmaEsStopReason::kTolFun);
  o.max_generations = 10;
  const CmaEsResult r = minimizeCmaEs(sphere, VectorXd::Ones(4), o);
  EXPECT_EQ(r.stop_reason, CmaEsStopReason::kMaxGenerations);
  EXPECT_EQ(r.generations, 10);
  o.max_generations = 0;
  o.max_evaluations = 64;
  EXPECT_EQ(minimizeCmaEs(sphere, VectorXd::Ones(4), o).stop_reason, CmaEsStopReason::kMaxEvaluations);
}

// ------------------------------------------------------------------------------------------------------------
// IPOP (Hansen 2016): λ doubles at each restart; on the multimodal Rastrigin function the larger populations
// find the global optimum that the default λ usually misses.

TEST(CmaEsIpop, RestartsWithDoubledPopulationSolveRastrigin) {
  CmaEsOptions o;
  o.initial_sigma = 2.0;
  o.target_cost = 1e-8;
  o.ipop_restarts = true;
  o.max_evaluations = 200000;
  int solved = 0, restarted = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    o.seed = seed;
    const CmaEsResult r = minimizeCmaEs(rastrigin, VectorXd::Constant(5, 3.0), o);
    solved += r.stop_reason == CmaEsStopReason::kTargetCost;
    restarted += r.restarts > 0;
    EXPECT_EQ(r.final_population_size, 8 << r.restarts);  // λ0 = 4 + ⌊3 ln 5⌋ = 8
  }
  EXPECT_EQ(solved, 5);
  EXPECT_GE(restarted, 1);
}

}  // namespace
}  // namespace bioloco
