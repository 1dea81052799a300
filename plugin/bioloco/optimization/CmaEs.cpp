#include "bioloco/core/Units.h"
#include "bioloco/core/NumberFormat.h"
#include "bioloco/optimization/CmaEs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace bioloco {
namespace {
constexpr const char* kStateHeader = "bioloco_cmaes_state";
constexpr int kStateVersion = 1;

constexpr CmaEsStopReason kAllReasons[] = {
    CmaEsStopReason::kNone,          CmaEsStopReason::kTargetCost,   CmaEsStopReason::kMaxEvaluations,
    CmaEsStopReason::kMaxGenerations, CmaEsStopReason::kTolFun,      CmaEsStopReason::kTolX,
    CmaEsStopReason::kTolUpSigma,    CmaEsStopReason::kConditionCov, CmaEsStopReason::kNoEffectAxis,
    CmaEsStopReason::kNoEffectCoord};

/** Hansen's piecewise quadratic/linear periodic map of y into [lb, ub] (c-cmaes boundary_transformation.c),
 *  extended to one-sided bounds (mirror at lb − a_l, then the quadratic piece). */
double pwqTransform(double y, double lb, double ub, double al, double au) {
  const bool has_l = std::isfinite(lb), has_u = std::isfinite(ub);
  if (has_l && has_u) {
    const double xlow = lb - 2 * al - (ub - lb) / 2, xup = ub + 2 * au + (ub - lb) / 2;
    const double r = 2 * (ub - lb + al + au);  // period = xup − xlow
    if (y < xlow) y += r * (1 + std::floor((xlow - y) / r));
    if (y > xup) y -= r * (1 + std::floor((y - xup) / r));
  }
  if (has_l && y < lb - al) y += 2 * (lb - al - y);
  if (has_u && y > ub + au) y -= 2 * (y - ub - au);
  if (has_l && y < lb + al) y = lb + (y - (lb - al)) * (y - (lb - al)) / (4 * al);
  else if (has_u && y > ub - au) y = ub - (y - (ub + au)) * (y - (ub + au)) / (4 * au);
  return std::min(std::max(y, lb), ub);  // guards against rounding only
}

/** Inverse of pwqTransform on [lb, ub] (the branch through the identity region). */
double pwqInverse(double x, double lb, double ub, double al, double au) {
  if (std::isfinite(lb) && x < lb + al) return (lb - al) + 2 * std::sqrt(al * (x - lb));
  if (std::isfinite(ub) && x > ub - au) return (ub + au) - 2 * std::sqrt(au * (ub - x));
  return x;
}

/** Mirror y into [lb, ub]: periodic with period 2·(ub − lb) for a box, a single reflection for one bound. */
double reflectTransform(double y, double lb, double ub) {
  const bool has_l = std::isfinite(lb), has_u = std::isfinite(ub);
  if (has_l && has_u) {
    const double w = ub - lb;
    double t = std::fmod(y - lb, 2 * w);
    if (t < 0) t += 2 * w;
    y = lb + (t <= w ? t : 2 * w - t);
  } else if (has_l && y < lb) {
    y = 2 * lb - y;
  } else if (has_u && y > ub) {
    y = 2 * ub - y;
  }
  return std::min(std::max(y, lb), ub);
}

std::string formatDouble(double v) { return formatDoubleExact(v); }

double parseDouble(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') throw std::invalid_argument("CmaEs::deserialize: bad number '" + s + "'");
  return v;
}

void writeValues(std::ostringstream& os, const double* p, Eigen::Index count) {
  for (Eigen::Index i = 0; i < count; ++i) os << ' ' << formatDouble(p[i]);
  os << '\n';
}

std::vector<double> readValues(std::istringstream& is, Eigen::Index count, const std::string& key) {
  std::vector<double> v(static_cast<size_t>(count));
  std::string token;
  for (auto& x : v) {
    if (!(is >> token)) throw std::invalid_argument("CmaEs::deserialize: too few values for " + key);
    x = parseDouble(token);
  }
  return v;
}

/** λ = population_size, or Hansen's default 4 + ⌊3·ln n⌋. */
int resolvePopulationSize(const CmaEsOptions& options, Eigen::Index n) {
  if (options.population_size > 0) return options.population_size;
  return 4 + static_cast<int>(std::floor(3 * std::log(static_cast<double>(std::max<Eigen::Index>(n, 1)))));
}

}  // namespace

const char* toString(CmaEsStopReason reason) {
  switch (reason) {
    case CmaEsStopReason::kNone: return "none";
    case CmaEsStopReason::kTargetCost: return "target_cost";
    case CmaEsStopReason::kMaxEvaluations: return "max_evaluations";
    case CmaEsStopReason::kMaxGenerations: return "max_generations";
    case CmaEsStopReason::kTolFun: return "tol_fun";
    case CmaEsStopReason::kTolX: return "tol_x";
    case CmaEsStopReason::kTolUpSigma: return "tol_up_sigma";
    case CmaEsStopReason::kConditionCov: return "condition_cov";
    case CmaEsStopReason::kNoEffectAxis: return "no_effect_axis";
    case CmaEsStopReason::kNoEffectCoord: return "no_effect_coord";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------------------------------------
// Construction

CmaEs::CmaEs(const CmaEsOptions& options, int n, int lambda, int mu)
    : options_(options), n_(n), lambda_(lambda), mu_(mu) {
  if (n < 1) throw std::invalid_argument("CmaEs: dimension must be >= 1");
  if (lambda < 2) throw std::invalid_argument("CmaEs: population_size must be >= 2");
  if (mu < 1 || mu > lambda) throw std::invalid_argument("CmaEs: parent_number must be in [1, population_size]");
  // Hansen 2016 Table 1, positive weights only: w_i ∝ ln(μ_w + ½) − ln i with μ_w = λ/2 (real) for
  // the default μ = ⌊λ/2⌋, i.e. ln((λ + 1)/2) − ln i as in the tutorial's eq. 49 and purecmaes.m (identical to
  // ln(μ + ½) − ln i for even λ), and μ_w = μ for any other parent number.
  const double mu_w = mu_ == lambda_ / 2 ? lambda_ / 2.0 : mu_;
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) weights_(i) = std::log(mu_w + 0.5) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mueff_ = 1.0 / weights_.squaredNorm();  // (Σw)²/Σw² with Σw = 1
  const double nd = n_;
  cs_ = (mueff_ + 2) / (nd + mueff_ + 5);
  ds_ = 1 + 2 * std::max(0.0, std::sqrt((mueff_ - 1) / (nd + 1)) - 1) + cs_;
  cc_ = (4 + mueff_ / nd) / (nd + 4 + 2 * mueff_ / nd);
  c1_ = 2 / ((nd + 1.3) * (nd + 1.3) + mueff_);
  cmu_ = std::min(1 - c1_, 2 * (mueff_ - 2 + 1 / mueff_) / ((nd + 2) * (nd + 2) + mueff_));
  chi_n_ = std::sqrt(nd) * (1 - 1 / (4 * nd) + 1 / (21 * nd * nd));
  eigen_gap_ = 1 / ((c1_ + cmu_) * nd * 10);
  history_length_ = 10 + static_cast<int>(std::ceil(30.0 * nd / lambda_));

  const auto& lb = options_.lower_bounds;
  const auto& ub = options_.upper_bounds;
  if (lb.size() != ub.size() || (lb.size() != 0 && lb.size() != n_))
    throw std::invalid_argument("CmaEs: lower_bounds and upper_bounds must both be empty or both of size n");
  bounded_ = lb.size() == n_;
  if (bounded_) {
    al_.setZero(n_);
    au_.setZero(n_);
    for (int i = 0; i < n_; ++i) {
      if (std::isnan(lb(i)) || std::isnan(ub(i)) || !(lb(i) < ub(i)) || lb(i) == INFINITY || ub(i) == -INFINITY)
        throw std::invalid_argument("CmaEs: bounds must satisfy lower < upper in every coordinate");
      const double half = std::isfinite(lb(i)) && std::isfinite(ub(i)) ? (ub(i) - lb(i)) / 2 : INFINITY;
      if (std::isfinite(lb(i))) al_(i) = std::min(half, (1 + std::abs(lb(i))) / 20);
      if (std::isfinite(ub(i))) au_(i) = std::min(half, (1 + std::abs(ub(i))) / 20);
    }
  }
}

CmaEs::CmaEs(const CmaEsOptions& options, const Eigen::VectorXd& x0)
    : CmaEs(options, static_cast<int>(x0.size()), resolvePopulationSize(options, x0.size()),
            options.parent_number > 0 ? options.parent_number : resolvePopulationSize(options, x0.size()) / 2) {
  if (!x0.allFinite()) throw std::invalid_argument("CmaEs: x0 must be finite");
  rng_.seed(options_.seed);
  if (options_.initial_stds.size() != 0) {
    const auto& s = options_.initial_stds;
    if (s.size() != n_ || !s.allFinite() || s.minCoeff() <= 0)
      throw std::invalid_argument("CmaEs: initial_stds must be empty or n finite positive values");
    sigma0_ = std::sqrt(s.squaredNorm() / n_);  // Hansen 2016: σ₀ = √(mean std²), D_i = std_i/σ₀
    D_ = s / sigma0_;
  } else {
    if (!(options_.initial_sigma > 0) || !std::isfinite(options_.initial_sigma))
      throw std::invalid_argument("CmaEs: initial_sigma must be positive");
    sigma0_ = options_.initial_sigma;
    D_.setOnes(n_);
  }
  sigma_ = sigma0_;
  B_.setIdentity(n_, n_);
  C_ = D_.array().square().matrix().asDiagonal();
  inv_sqrt_C_ = B_ * D_.cwiseInverse().asDiagonal() * B_.transpose();
  ps_.setZero(n_);
  pc_.setZero(n_);
  mean_ = x0;
  if (bounded_) {
    for (int i = 0; i < n_; ++i) {
      const double lb = options_.lower_bounds(i), ub = options_.upper_bounds(i);
      if (x0(i) < lb || x0(i) > ub) throw std::invalid_argument("CmaEs: x0 must lie inside the bounds");
      if (options_.bounds_handling == CmaEsBoundsHandling::kPiecewiseQuadratic)
        mean_(i) = pwqInverse(x0(i), lb, ub, al_(i), au_(i));
    }
  }
}

Eigen::VectorXd CmaEs::toFeasible(const Eigen::VectorXd& y) const {
  if (!bounded_) return y;
  Eigen::VectorXd x(y.size());
  for (int i = 0; i < n_; ++i) {
    const double lb = options_.lower_bounds(i), ub = options_.upper_bounds(i);
    x(i) = options_.bounds_handling == CmaEsBoundsHandling::kPiecewiseQuadratic
               ? pwqTransform(y(i), lb, ub, al_(i), au_(i))
               : reflectTransform(y(i), lb, ub);
  }
  return x;
}

// ---------------------------------------------------------------------------------------------------------------
// Ask / tell (Hansen 2016 §3–4 and Fig. 6 / purecmaes.m)

std::vector<Eigen::VectorXd> CmaEs::ask() {
  if (pending_.cols() != 0) throw std::logic_error("CmaEs::ask: the previous samples were not told yet");
  // z ~ N(0, I) by Box–Muller from 53-bit uniforms: u1 ∈ (0, 1], u2 ∈ [0, 1). Deviates fill Z column-major in
  // pairs (cos, sin); the sin of the last pair is dropped when n·λ is odd. No cached deviate, so the RNG alone is
  // the sampler state.
  Eigen::MatrixXd Z(n_, lambda_);
  double* z = Z.data();
  const Eigen::Index count = Z.size();
  constexpr double kInv53 = 1.0 / 9007199254740992.0;  // 2^-53
  for (Eigen::Index j = 0; j < count; j += 2) {
    const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * kInv53;
    const double u2 = static_cast<double>(rng_() >> 11) * kInv53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    z[j] = r * std::cos(2 * kPi * u2);
    if (j + 1 < count) z[j + 1] = r * std::sin(2 * kPi * u2);
  }
  // x_k = m + σ·B·D·z_k (eq. 38–39).
  pending_ = (B_ * D_.asDiagonal() * Z * sigma_).colwise() + mean_;
  std::vector<Eigen::VectorXd> xs(lambda_);
  for (int k = 0; k < lambda_; ++k) xs[k] = toFeasible(pending_.col(k));
  return xs;
}

void CmaEs::tell(const std::vector<double>& costs) {
  if (pending_.cols() != lambda_) throw std::logic_error("CmaEs::tell: no pending ask()");
  if (static_cast<int>(costs.size()) != lambda_)
    throw std::logic_error("CmaEs::tell: expected population_size costs");
  std::vector<double> f(costs);
  for (double& v : f)
    if (!std::isfinite(v)) v = std::numeric_limits<double>::infinity();  // NaN/±inf rank last
  evaluations_ += lambda_;
  ++generation_;

  std::vector<int> idx(lambda_);
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return f[a] < f[b]; });
  if (f[idx[0]] < best_cost_) {
    best_cost_ = f[idx[0]];
    best_x_ = toFeasible(pending_.col(idx[0]));
  }

  // Recombination m' = Σ w_i x_{i:λ} (eq. 41) and y_i = (x_{i:λ} − m)/σ.
  const Eigen::VectorXd old_mean = mean_;
  Eigen::MatrixXd Y(n_, mu_);
  mean_.setZero();
  for (int i = 0; i < mu_; ++i) {
    mean_ += weights_(i) * pending_.col(idx[i]);
    Y.col(i) = (pending_.col(idx[i]) - old_mean) / sigma_;
  }
  const Eigen::VectorXd dm = (mean_ - old_mean) / sigma_;

  // Cumulative step-size adaptation (eq. 43) and the stall indicator h_σ (p. 18, with g + 1 = generation_).
  ps_ = (1 - cs_) * ps_ + std::sqrt(cs_ * (2 - cs_) * mueff_) * (inv_sqrt_C_ * dm);
  const double ps_norm = ps_.norm();
  const bool hsig =
      ps_norm / std::sqrt(1 - std::pow(1 - cs_, 2.0 * generation_)) / chi_n_ < 1.4 + 2.0 / (n_ + 1);
  pc_ = (1 - cc_) * pc_ + (hsig ? std::sqrt(cc_ * (2 - cc_) * mueff_) : 0.0) * dm;

  // Rank-one + rank-μ update (eq. 47 without negative weights), then exact symmetry.
  const double c_old = 1 - c1_ - cmu_ + (hsig ? 0.0 : c1_ * cc_ * (2 - cc_));
  C_ = c_old * C_ + c1_ * (pc_ * pc_.transpose()) + cmu_ * (Y * weights_.asDiagonal() * Y.transpose());
  for (int j = 0; j < n_; ++j)
    for (int i = j + 1; i < n_; ++i) C_(i, j) = C_(j, i);

  sigma_ *= std::exp((cs_ / ds_) * (ps_norm / chi_n_ - 1));  // eq. 44

  bool eigen_ok = true;
  if (generation_ - eigen_generation_ > eigen_gap_) {  // lazy update, purecmaes: λ/((c1 + cμ)·n·10) evaluations
    eigen_generation_ = generation_;
    eigen_ok = updateEigensystemOk();
  }

  best_history_.push_back(f[idx[0]]);
  if (static_cast<int>(best_history_.size()) > history_length_) best_history_.erase(best_history_.begin());
  pending_.resize(0, 0);
  updateStopReason(f, eigen_ok);
}

bool CmaEs::updateEigensystemOk() {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C_);  // C = B·D²·Bᵀ, eigenvalues ascending
  if (es.info() != Eigen::Success || !es.eigenvalues().allFinite()) return false;
  Eigen::VectorXd ev = es.eigenvalues();
  const double max_ev = ev.maxCoeff();
  if (!(max_ev > 0)) return false;
  const bool positive = ev.minCoeff() > 0;
  ev = ev.cwiseMax(max_ev * 1e-300);  // keep D finite if C lost definiteness (reported as kConditionCov)
  B_ = es.eigenvectors();
  D_ = ev.cwiseSqrt();
  inv_sqrt_C_ = B_ * D_.cwiseInverse().asDiagonal() * B_.transpose();
  return positive;
}

void CmaEs::updateStopReason(const std::vector<double>& f, bool eigen_ok) {
  using R = CmaEsStopReason;
  const auto& o = options_;
  stop_reason_ = R::kNone;
  if (best_cost_ <= o.target_cost) stop_reason_ = R::kTargetCost;
  else if (o.max_evaluations > 0 && evaluations_ >= o.max_evaluations) stop_reason_ = R::kMaxEvaluations;
  else if (o.max_generations > 0 && generation_ >= o.max_generations) stop_reason_ = R::kMaxGenerations;
  if (stop_reason_ != R::kNone) return;

  const double d_max = D_.maxCoeff(), d_min = D_.minCoeff();
  if (!eigen_ok || !(d_max / d_min * (d_max / d_min) <= o.max_condition)) {
    stop_reason_ = R::kConditionCov;
    return;
  }
  if (o.tol_fun > 0 && static_cast<int>(best_history_.size()) >= history_length_) {
    const auto [hmin, hmax] = std::minmax_element(best_history_.begin(), best_history_.end());
    const auto [fmin, fmax] = std::minmax_element(f.begin(), f.end());
    const double range = std::max(*hmax, *fmax) - std::min(*hmin, *fmin);
    if (range < o.tol_fun) {  // false when some cost is not finite (inf − x or NaN)
      stop_reason_ = R::kTolFun;
      return;
    }
  }
  if (o.tol_x > 0) {
    bool small = true;
    for (int i = 0; i < n_ && small; ++i)
      small = sigma_ * std::max(std::abs(pc_(i)), std::sqrt(C_(i, i))) < o.tol_x;
    if (small) {
      stop_reason_ = R::kTolX;
      return;
    }
  }
  if (o.tol_up_sigma > 0 && sigma_ / sigma0_ > o.tol_up_sigma * d_max) {
    stop_reason_ = R::kTolUpSigma;
    return;
  }
  if (o.check_no_effect) {
    const int k = generation_ % n_;
    if ((mean_ + 0.1 * sigma_ * D_(k) * B_.col(k)) == mean_) {
      stop_reason_ = R::kNoEffectAxis;
      return;
    }
    for (int i = 0; i < n_; ++i)
      if (mean_(i) + 0.2 * sigma_ * std::sqrt(C_(i, i)) == mean_(i)) {
        stop_reason_ = R::kNoEffectCoord;
        return;
      }
  }
}

// ---------------------------------------------------------------------------------------------------------------
// State

CmaEsState CmaEs::getState() const {
  CmaEsState s;
  s.dimension = n_;
  s.population_size = lambda_;
  s.parent_number = mu_;
  s.generation = generation_;
  s.evaluations = evaluations_;
  s.eigen_generation = eigen_generation_;
  s.sigma = sigma_;
  s.initial_sigma = sigma0_;
  s.mean = mean_;
  s.path_sigma = ps_;
  s.path_c = pc_;
  s.C = C_;
  s.B = B_;
  s.D = D_;
  s.best_x = best_x_;
  s.best_cost = best_cost_;
  s.best_history = best_history_;
  s.pending = pending_;
  s.stop_reason = stop_reason_;
  std::ostringstream os;
  os << rng_;
  s.rng = os.str();
  return s;
}

CmaEs CmaEs::fromState(const CmaEsOptions& options, const CmaEsState& s) {
  CmaEs es(options, s.dimension, s.population_size, s.parent_number);
  const int n = s.dimension;
  const bool ok = s.mean.size() == n && s.path_sigma.size() == n && s.path_c.size() == n && s.D.size() == n &&
                  s.C.rows() == n && s.C.cols() == n && s.B.rows() == n && s.B.cols() == n &&
                  (s.best_x.size() == 0 || s.best_x.size() == n) &&
                  (s.pending.size() == 0 || (s.pending.rows() == n && s.pending.cols() == s.population_size)) &&
                  s.sigma > 0 && s.initial_sigma > 0 && s.generation >= 0 && s.evaluations >= 0;
  if (!ok) throw std::invalid_argument("CmaEs::fromState: inconsistent state");
  es.generation_ = s.generation;
  es.evaluations_ = s.evaluations;
  es.eigen_generation_ = s.eigen_generation;
  es.sigma_ = s.sigma;
  es.sigma0_ = s.initial_sigma;
  es.mean_ = s.mean;
  es.ps_ = s.path_sigma;
  es.pc_ = s.path_c;
  es.C_ = s.C;
  es.B_ = s.B;
  es.D_ = s.D;
  es.inv_sqrt_C_ = es.B_ * es.D_.cwiseInverse().asDiagonal() * es.B_.transpose();  // as updateEigensystemOk()
  es.best_x_ = s.best_x;
  es.best_cost_ = s.best_cost;
  es.best_history_ = s.best_history;
  if (s.pending.size() != 0) es.pending_ = s.pending;
  es.stop_reason_ = s.stop_reason;
  std::istringstream is(s.rng);
  is >> es.rng_;
  if (is.fail()) throw std::invalid_argument("CmaEs::fromState: bad RNG state");
  return es;
}

std::string CmaEs::serialize() const {
  const CmaEsState s = getState();
  std::ostringstream os;
  os << kStateHeader << ' ' << kStateVersion << '\n'
     << "dimension " << s.dimension << '\n'
     << "population_size " << s.population_size << '\n'
     << "parent_number " << s.parent_number << '\n'
     << "generation " << s.generation << '\n'
     << "evaluations " << s.evaluations << '\n'
     << "eigen_generation " << s.eigen_generation << '\n'
     << "sigma " << formatDouble(s.sigma) << '\n'
     << "initial_sigma " << formatDouble(s.initial_sigma) << '\n'
     << "best_cost " << formatDouble(s.best_cost) << '\n'
     << "stop_reason " << toString(s.stop_reason) << '\n';
  auto vec = [&](const char* key, const Eigen::VectorXd& v) {
    os << key << ' ' << v.size();
    writeValues(os, v.data(), v.size());
  };
  auto mat = [&](const char* key, const Eigen::MatrixXd& m) {  // column-major
    os << key << ' ' << m.rows() << ' ' << m.cols();
    writeValues(os, m.data(), m.size());
  };
  vec("mean", s.mean);
  vec("path_sigma", s.path_sigma);
  vec("path_c", s.path_c);
  vec("D", s.D);
  vec("best_x", s.best_x);
  os << "best_history " << s.best_history.size();
  writeValues(os, s.best_history.data(), static_cast<Eigen::Index>(s.best_history.size()));
  mat("C", s.C);
  mat("B", s.B);
  mat("pending", s.pending);
  os << "rng " << s.rng << '\n';
  return os.str();
}

CmaEs CmaEs::deserialize(const CmaEsOptions& options, const std::string& text) {
  std::map<std::string, std::string> lines;
  std::istringstream in(text);
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    const auto space = line.find(' ');
    const std::string key = line.substr(0, space);
    const std::string rest = space == std::string::npos ? "" : line.substr(space + 1);
    if (key == kStateHeader) {
      if (std::atoi(rest.c_str()) != kStateVersion) throw std::invalid_argument("CmaEs::deserialize: version");
      header = true;
    } else if (!key.empty()) {
      lines[key] = rest;
    }
  }
  if (!header) throw std::invalid_argument("CmaEs::deserialize: missing header");
  auto field = [&](const std::string& key) -> std::istringstream {
    const auto it = lines.find(key);
    if (it == lines.end()) throw std::invalid_argument("CmaEs::deserialize: missing " + key);
    return std::istringstream(it->second);
  };
  auto integer = [&](const std::string& key) {
    long long v = 0;
    if (!(field(key) >> v)) throw std::invalid_argument("CmaEs::deserialize: bad " + key);
    return v;
  };
  auto scalar = [&](const std::string& key) {
    std::string token;
    field(key) >> token;
    return parseDouble(token);
  };
  auto vec = [&](const std::string& key) {
    auto is = field(key);
    Eigen::Index count = -1;
    if (!(is >> count) || count < 0) throw std::invalid_argument("CmaEs::deserialize: bad " + key);
    const std::vector<double> v = readValues(is, count, key);
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), count));
  };
  auto mat = [&](const std::string& key) {
    auto is = field(key);
    Eigen::Index rows = -1, cols = -1;
    if (!(is >> rows >> cols) || rows < 0 || cols < 0) throw std::invalid_argument("CmaEs::deserialize: bad " + key);
    const std::vector<double> v = readValues(is, rows * cols, key);
    return Eigen::MatrixXd(Eigen::Map<const Eigen::MatrixXd>(v.data(), rows, cols));
  };
  CmaEsState s;
  s.dimension = static_cast<int>(integer("dimension"));
  s.population_size = static_cast<int>(integer("population_size"));
  s.parent_number = static_cast<int>(integer("parent_number"));
  s.generation = static_cast<int>(integer("generation"));
  s.evaluations = integer("evaluations");
  s.eigen_generation = static_cast<int>(integer("eigen_generation"));
  s.sigma = scalar("sigma");
  s.initial_sigma = scalar("initial_sigma");
  s.best_cost = scalar("best_cost");
  std::string reason;
  field("stop_reason") >> reason;
  bool known = false;
  for (CmaEsStopReason r : kAllReasons)
    if (reason == toString(r)) s.stop_reason = r, known = true;
  if (!known) throw std::invalid_argument("CmaEs::deserialize: bad stop_reason " + reason);
  s.mean = vec("mean");
  s.path_sigma = vec("path_sigma");
  s.path_c = vec("path_c");
  s.D = vec("D");
  s.best_x = vec("best_x");
  const Eigen::VectorXd history = vec("best_history");
  s.best_history.assign(history.data(), history.data() + history.size());
  s.C = mat("C");
  s.B = mat("B");
  s.pending = mat("pending");
  const auto rng = lines.find("rng");
  if (rng == lines.end()) throw std::invalid_argument("CmaEs::deserialize: missing rng");
  s.rng = rng->second;
  return fromState(options, s);
}

// ---------------------------------------------------------------------------------------------------------------
// Convenience loop with IPOP restarts (Auger & Hansen 2005; libcmaes ipopcmastrategy.cc)

CmaEsResult minimizeCmaEs(const std::function<double(const Eigen::VectorXd&)>& cost, const Eigen::VectorXd& x0,
                          const CmaEsOptions& options) {
  CmaEsResult result;
  CmaEsOptions run = options;
  for (int restart = 0;; ++restart) {
    run.seed = options.seed + static_cast<std::uint64_t>(restart);
    if (options.max_evaluations > 0) {
      run.max_evaluations = options.max_evaluations - result.evaluations;
      if (run.max_evaluations <= 0) break;
    }
    CmaEs es(run, x0);
    while (!es.shouldStop()) {
      const std::vector<Eigen::VectorXd> xs = es.ask();
      std::vector<double> costs(xs.size());
      for (size_t k = 0; k < xs.size(); ++k) costs[k] = cost(xs[k]);
      es.tell(costs);
    }
    result.evaluations += es.evaluations();
    result.generations += es.generation();
    result.restarts = restart;
    result.final_population_size = es.populationSize();
    result.stop_reason = es.stopReason();
    if (es.bestCost() < result.cost || result.x.size() == 0) {
      result.cost = es.bestCost();
      result.x = es.bestX().size() ? es.bestX() : es.feasibleMean();
    }
    const CmaEsStopReason r = es.stopReason();
    if (!options.ipop_restarts || restart >= options.max_restarts || r == CmaEsStopReason::kTargetCost ||
        r == CmaEsStopReason::kMaxEvaluations)
      break;
    const int lambda = es.populationSize();
    run.population_size =
        std::max(lambda + 1, static_cast<int>(std::lround(lambda * options.population_increase_factor)));
    if (options.parent_number > 0)
      run.parent_number = std::min(run.population_size,
                                   static_cast<int>(std::lround(es.parentNumber() * options.population_increase_factor)));
  }
  return result;
}

}  // namespace bioloco
