#include "optimize/cmaes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/error.h"

namespace kw {

namespace {

constexpr const char* kFormat = "kw-cmaes";
constexpr int kVersion = 1;
// stop when the covariance is this ill-conditioned (Hansen's ConditionCov)
constexpr double kMaxCondition = 1e14;

// json has no infinity or NaN: store those as strings so best_fitness = +inf round-trips
nlohmann::json number_to_json(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

double number_from_json(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  return std::numeric_limits<double>::quiet_NaN();
}

nlohmann::json vector_to_json(const Eigen::VectorXd& v) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(number_to_json(v[i]));
  return j;
}

// An integer field within T's range: nlohmann's get<T>() of a JSON number outside it (a float
// such as 6e19, from a digit string too long for 64 bits) is undefined behaviour (fuzz_checkpoint)
template <typename T>
T integer_from_json(const nlohmann::json& j, const char* name) {
  const auto in_range = [](auto v) {
    return std::cmp_greater_equal(v, std::numeric_limits<T>::min()) &&
           std::cmp_less_equal(v, std::numeric_limits<T>::max());
  };
  if (j.is_number_unsigned() && in_range(j.get<std::uint64_t>()))
    return static_cast<T>(j.get<std::uint64_t>());
  if (j.is_number_integer() && !j.is_number_unsigned() && in_range(j.get<std::int64_t>()))
    return static_cast<T>(j.get<std::int64_t>());
  throw std::out_of_range(std::string(name) + ": not an integer in range");
}

Eigen::VectorXd vector_from_json(const nlohmann::json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = number_from_json(j.at(i));
  return v;
}

nlohmann::json matrix_to_json(const Eigen::MatrixXd& m) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) j.push_back(vector_to_json(m.row(r).transpose()));
  return j;
}

Eigen::MatrixXd matrix_from_json(const nlohmann::json& j, Eigen::Index n) {
  if (static_cast<Eigen::Index>(j.size()) != n) throw std::out_of_range("matrix rows");
  Eigen::MatrixXd m(n, n);
  for (Eigen::Index r = 0; r < n; ++r) {
    const Eigen::VectorXd row = vector_from_json(j.at(r));
    if (row.size() != n) throw std::out_of_range("matrix columns");
    m.row(r) = row.transpose();
  }
  return m;
}

// nan is the worst fitness, so a failed evaluation never ranks as good
double sanitize(double f) {
  return std::isnan(f) ? std::numeric_limits<double>::infinity() : f;
}

}  // namespace

Cmaes::Cmaes(Eigen::VectorXd mean0, CmaesOptions options)
    : options_(std::move(options)), mean_(std::move(mean0)), rng_(options_.seed) {
  const Eigen::Index n = mean_.size();
  // reject bad settings here so the update can assume valid data
  if (n < 1) throw std::invalid_argument("Cmaes: mean0 is empty");
  if (!mean_.allFinite()) throw std::invalid_argument("Cmaes: mean0 is not finite");
  if (options_.lambda < 2) throw std::invalid_argument("Cmaes: lambda must be >= 2");
  if (!(options_.sigma0 > 0) || !std::isfinite(options_.sigma0))
    throw std::invalid_argument("Cmaes: sigma0 must be positive and finite");
  if (options_.max_iterations < 0) throw std::invalid_argument("Cmaes: max_iterations < 0");
  if (!(options_.bound_penalty >= 0)) throw std::invalid_argument("Cmaes: bound_penalty < 0");
  for (const Eigen::VectorXd* b : {&options_.lower, &options_.upper})
    if (b->size() != 0 && b->size() != n)
      throw std::invalid_argument("Cmaes: bounds must be empty or of the size of mean0");
  if (options_.lower.size() == 0) options_.lower = Eigen::VectorXd::Constant(n, -INFINITY);
  if (options_.upper.size() == 0) options_.upper = Eigen::VectorXd::Constant(n, INFINITY);
  if ((options_.lower.array() > options_.upper.array()).any())
    throw std::invalid_argument("Cmaes: lower bound above upper bound");

  set_strategy_parameters();
  sigma_ = options_.sigma0;
  C_ = Eigen::MatrixXd::Identity(n, n);
  B_ = Eigen::MatrixXd::Identity(n, n);
  D_ = Eigen::VectorXd::Ones(n);
  p_sigma_ = Eigen::VectorXd::Zero(n);
  p_c_ = Eigen::VectorXd::Zero(n);
  best_x_ = mean_.cwiseMax(options_.lower).cwiseMin(options_.upper);
}

void Cmaes::set_strategy_parameters() {
  const double n = static_cast<double>(mean_.size());
  const int lambda = options_.lambda;
  // log-linear positive weights w_i ∝ ln((λ+1)/2) − ln i, i = 1..μ, summing to one (eq. 49)
  mu_ = lambda / 2;
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) weights_[i] = std::log((lambda + 1) / 2.0) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mu_eff_ = 1.0 / weights_.squaredNorm();
  // step-size control (eq. 55)
  c_sigma_ = (mu_eff_ + 2) / (n + mu_eff_ + 5);
  d_sigma_ = 1 + 2 * std::max(0.0, std::sqrt((mu_eff_ - 1) / (n + 1)) - 1) + c_sigma_;
  // covariance adaptation (eqs. 56–58, α_μ = 2)
  c_c_ = (4 + mu_eff_ / n) / (n + 4 + 2 * mu_eff_ / n);
  c_1_ = 2 / ((n + 1.3) * (n + 1.3) + mu_eff_);
  c_mu_ = std::min(1 - c_1_, 2 * (mu_eff_ - 2 + 1 / mu_eff_) / ((n + 2) * (n + 2) + mu_eff_));
  // E‖N(0, I)‖
  chi_n_ = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
}

double Cmaes::standard_normal() {
  // box–muller from 53-bit uniforms; u1 in (0, 1) so the log is finite
  const double u1 = (static_cast<double>(rng_() >> 11) + 0.5) * 0x1p-53;
  const double u2 = static_cast<double>(rng_() >> 11) * 0x1p-53;
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

const std::vector<Eigen::VectorXd>& Cmaes::ask() {
  if (asked_) return candidates_;
  const Eigen::Index n = mean_.size();
  raw_.assign(options_.lambda, Eigen::VectorXd(n));
  candidates_.assign(options_.lambda, Eigen::VectorXd(n));
  for (int k = 0; k < options_.lambda; ++k) {
    // x_k = m + σ·B·D·z_k, z_k ~ N(0, I)  (eqs. 38–40)
    Eigen::VectorXd z(n);
    for (Eigen::Index i = 0; i < n; ++i) z[i] = standard_normal();
    raw_[k] = mean_ + sigma_ * (B_ * D_.cwiseProduct(z));
    // evaluate inside the box, keep the raw sample for the update
    candidates_[k] = raw_[k].cwiseMax(options_.lower).cwiseMin(options_.upper);
  }
  asked_ = true;
  return candidates_;
}

void Cmaes::tell(const std::vector<double>& fitness) {
  if (!asked_) throw std::logic_error("Cmaes::tell without a pending ask()");
  if (static_cast<int>(fitness.size()) != options_.lambda)
    throw std::logic_error("Cmaes::tell: expected lambda fitness values");
  const int lambda = options_.lambda;
  const Eigen::Index n = mean_.size();
  std::vector<double> f(fitness.begin(), fitness.end());
  std::transform(f.begin(), f.end(), f.begin(), sanitize);

  // remember the best bounded candidate on the true fitness
  const int gen_best = static_cast<int>(std::min_element(f.begin(), f.end()) - f.begin());
  if (f[gen_best] < best_fitness_) {
    best_fitness_ = f[gen_best];
    best_x_ = candidates_[gen_best];
  }

  // penalise the distance of the raw sample from the box, scaled to the current fitness spread
  std::vector<double> ranked_f = f;
  std::vector<double> distance2(lambda);
  bool any_outside = false;
  for (int k = 0; k < lambda; ++k) {
    distance2[k] = (raw_[k] - candidates_[k]).squaredNorm();
    any_outside = any_outside || distance2[k] > 0;
  }
  if (any_outside && options_.bound_penalty > 0) {
    std::vector<double> finite;
    for (double v : f)
      if (std::isfinite(v)) finite.push_back(v);
    double iqr = 0;
    if (finite.size() >= 2) {
      std::sort(finite.begin(), finite.end());
      const size_t m = finite.size() - 1;
      iqr = finite[(3 * m) / 4] - finite[m / 4];
    }
    // a flat or failed generation still needs a pull back into the box
    if (!(iqr > 0) || !std::isfinite(iqr)) iqr = 1.0;
    const double gamma = options_.bound_penalty * iqr / (sigma_ * sigma_ * C_.diagonal().mean());
    for (int k = 0; k < lambda; ++k) ranked_f[k] += gamma * distance2[k];
  }

  // rank; ties keep sample order so the result is deterministic
  std::vector<int> order(lambda);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return ranked_f[a] < ranked_f[b]; });

  // selection and recombination: y_w = Σ w_i y_{i:λ}, m ← m + σ·y_w  (eqs. 41–42, c_m = 1)
  const Eigen::VectorXd old_mean = mean_;
  Eigen::MatrixXd Y(n, mu_);
  for (int i = 0; i < mu_; ++i) Y.col(i) = (raw_[order[i]] - old_mean) / sigma_;
  const Eigen::VectorXd y_w = Y * weights_;
  mean_ = old_mean + sigma_ * y_w;

  // step-size path with C^{-1/2} y_w = B·D⁻¹·Bᵀ·y_w  (eq. 43)
  const Eigen::VectorXd c_inv_sqrt_y = B_ * (B_.transpose() * y_w).cwiseQuotient(D_);
  p_sigma_ =
      (1 - c_sigma_) * p_sigma_ + std::sqrt(c_sigma_ * (2 - c_sigma_) * mu_eff_) * c_inv_sqrt_y;

  // stall the rank-one path while ‖p_σ‖ is large, i.e. σ is about to grow (h_σ)
  const double ps_norm = p_sigma_.norm();
  const double ps_unbiased =
      ps_norm / std::sqrt(1 - std::pow(1 - c_sigma_, 2.0 * (iteration_ + 1)));
  const bool h_sigma = ps_unbiased < (1.4 + 2 / (static_cast<double>(n) + 1)) * chi_n_;
  p_c_ = (1 - c_c_) * p_c_ + (h_sigma ? std::sqrt(c_c_ * (2 - c_c_) * mu_eff_) : 0.0) * y_w;

  // rank-one + rank-μ update (eq. 47 with positive weights, Σw = 1)
  const double delta_h = h_sigma ? 0.0 : c_c_ * (2 - c_c_);
  C_ = (1 + c_1_ * delta_h - c_1_ - c_mu_) * C_ + c_1_ * p_c_ * p_c_.transpose() +
       c_mu_ * Y * weights_.asDiagonal() * Y.transpose();

  // cumulative step-size adaptation (eq. 44)
  sigma_ *= std::exp((c_sigma_ / d_sigma_) * (ps_norm / chi_n_ - 1));

  asked_ = false;
  raw_.clear();
  candidates_.clear();
  ++iteration_;
  evaluations_ += lambda;
  decompose_covariance();

  // keep the recent generation bests for tol_fun
  const size_t history = 10 + static_cast<size_t>(std::ceil(30.0 * n / lambda));
  best_history_.push_back(f[gen_best]);
  if (best_history_.size() > history) best_history_.erase(best_history_.begin());

  // stopping criteria, the first that holds names the reason
  if (!stop_reason_.empty()) return;
  if (best_fitness_ < options_.stop_fitness) {
    stop_reason_ = "stop_fitness";
  } else if (options_.max_iterations > 0 && iteration_ >= options_.max_iterations) {
    stop_reason_ = "max_iterations";
  } else if (!mean_.allFinite() || !std::isfinite(sigma_) || !C_.allFinite()) {
    stop_reason_ = "numerical";
  } else if (D_.minCoeff() <= 0 ||
             (D_.maxCoeff() / D_.minCoeff()) * (D_.maxCoeff() / D_.minCoeff()) > kMaxCondition) {
    stop_reason_ = "condition";
  } else {
    const auto [gen_lo, gen_hi] = std::minmax_element(f.begin(), f.end());
    const auto [hist_lo, hist_hi] = std::minmax_element(best_history_.begin(), best_history_.end());
    if (best_history_.size() == history && *gen_hi - *gen_lo < options_.tol_fun &&
        *hist_hi - *hist_lo < options_.tol_fun) {
      stop_reason_ = "tol_fun";
    } else if ((sigma_ * p_c_.cwiseAbs().cwiseMax(C_.diagonal().cwiseSqrt()).array() <
                options_.tol_x)
                   .all()) {
      stop_reason_ = "tol_x";
    }
  }
}

void Cmaes::decompose_covariance() {
  // enforce symmetry so rounding does not accumulate, then C = B·D²·Bᵀ
  C_ = 0.5 * (C_ + C_.transpose()).eval();
  if (!C_.allFinite()) return;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(C_);
  if (solver.info() != Eigen::Success) return;
  B_ = solver.eigenvectors();
  // a tiny negative eigenvalue from rounding becomes zero; the condition check then stops the run
  D_ = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

nlohmann::json Cmaes::to_json() const {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["options"] = {{"lambda", options_.lambda},
                  {"sigma0", number_to_json(options_.sigma0)},
                  {"lower", vector_to_json(options_.lower)},
                  {"upper", vector_to_json(options_.upper)},
                  {"bound_penalty", number_to_json(options_.bound_penalty)},
                  {"seed", options_.seed},
                  {"max_iterations", options_.max_iterations},
                  {"stop_fitness", number_to_json(options_.stop_fitness)},
                  {"tol_fun", number_to_json(options_.tol_fun)},
                  {"tol_x", number_to_json(options_.tol_x)}};
  j["mean"] = vector_to_json(mean_);
  j["sigma"] = number_to_json(sigma_);
  j["C"] = matrix_to_json(C_);
  j["B"] = matrix_to_json(B_);
  j["D"] = vector_to_json(D_);
  j["p_sigma"] = vector_to_json(p_sigma_);
  j["p_c"] = vector_to_json(p_c_);
  j["asked"] = asked_;
  j["raw"] = nlohmann::json::array();
  j["candidates"] = nlohmann::json::array();
  for (const Eigen::VectorXd& x : raw_) j["raw"].push_back(vector_to_json(x));
  for (const Eigen::VectorXd& x : candidates_) j["candidates"].push_back(vector_to_json(x));
  j["iteration"] = iteration_;
  j["evaluations"] = evaluations_;
  j["best_x"] = vector_to_json(best_x_);
  j["best_fitness"] = number_to_json(best_fitness_);
  j["best_history"] = nlohmann::json::array();
  for (double v : best_history_) j["best_history"].push_back(number_to_json(v));
  j["stop_reason"] = stop_reason_;
  std::ostringstream rng;
  rng << rng_;
  j["rng"] = rng.str();
  return j;
}

Cmaes Cmaes::from_json(const nlohmann::json& j) {
  const std::string source = "cmaes checkpoint";
  if (!j.is_object() || j.value("format", std::string()) != kFormat)
    throw InputError(source, 0, std::string("format is not \"") + kFormat + "\"");
  if (j.value("version", -1) != kVersion)
    throw InputError(source, 0, "unsupported version (expected " + std::to_string(kVersion) + ")");
  Cmaes c;
  try {
    const nlohmann::json& o = j.at("options");
    c.options_.lambda = integer_from_json<int>(o.at("lambda"), "lambda");
    c.options_.sigma0 = number_from_json(o.at("sigma0"));
    c.options_.lower = vector_from_json(o.at("lower"));
    c.options_.upper = vector_from_json(o.at("upper"));
    c.options_.bound_penalty = number_from_json(o.at("bound_penalty"));
    c.options_.seed = integer_from_json<std::uint64_t>(o.at("seed"), "seed");
    c.options_.max_iterations = integer_from_json<int>(o.at("max_iterations"), "max_iterations");
    c.options_.stop_fitness = number_from_json(o.at("stop_fitness"));
    c.options_.tol_fun = number_from_json(o.at("tol_fun"));
    c.options_.tol_x = number_from_json(o.at("tol_x"));

    c.mean_ = vector_from_json(j.at("mean"));
    const Eigen::Index n = c.mean_.size();
    if (n < 1 || c.options_.lambda < 2) throw std::out_of_range("mean or lambda");
    c.set_strategy_parameters();
    c.sigma_ = number_from_json(j.at("sigma"));
    c.C_ = matrix_from_json(j.at("C"), n);
    c.B_ = matrix_from_json(j.at("B"), n);
    c.D_ = vector_from_json(j.at("D"));
    c.p_sigma_ = vector_from_json(j.at("p_sigma"));
    c.p_c_ = vector_from_json(j.at("p_c"));
    c.best_x_ = vector_from_json(j.at("best_x"));
    for (const Eigen::VectorXd* v :
         {&c.options_.lower, &c.options_.upper, &c.D_, &c.p_sigma_, &c.p_c_, &c.best_x_})
      if (v->size() != n) throw std::out_of_range("vector size");
    c.asked_ = j.at("asked").get<bool>();
    for (const nlohmann::json& x : j.at("raw")) c.raw_.push_back(vector_from_json(x));
    for (const nlohmann::json& x : j.at("candidates")) c.candidates_.push_back(vector_from_json(x));
    const size_t pending = c.asked_ ? static_cast<size_t>(c.options_.lambda) : 0;
    if (c.raw_.size() != pending || c.candidates_.size() != pending)
      throw std::out_of_range("pending generation");
    for (size_t k = 0; k < pending; ++k)
      if (c.raw_[k].size() != n || c.candidates_[k].size() != n)
        throw std::out_of_range("pending sample size");
    c.iteration_ = integer_from_json<int>(j.at("iteration"), "iteration");
    c.evaluations_ = integer_from_json<long>(j.at("evaluations"), "evaluations");
    c.best_fitness_ = number_from_json(j.at("best_fitness"));
    for (const nlohmann::json& v : j.at("best_history"))
      c.best_history_.push_back(number_from_json(v));
    c.stop_reason_ = j.at("stop_reason").get<std::string>();
    std::istringstream rng(j.at("rng").get<std::string>());
    rng >> c.rng_;
    if (!rng) throw std::out_of_range("rng state");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(source, 0, std::string("missing or ill-formed field: ") + e.what());
  }
  return c;
}

}  // namespace kw
