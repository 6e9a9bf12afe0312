// Tests for the CMA-ES (optimize/cmaes.h): convergence on the standard 10-D test functions with
// evaluation budgets from Hansen's published performance, determinism for a seed, bit-identical
// resume from a json checkpoint, bounds and stopping criteria.
#include "optimize/cmaes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "core/error.h"

namespace kw {
namespace {

using Objective = std::function<double(const Eigen::VectorXd&)>;

double sphere(const Eigen::VectorXd& x) {
  return x.squaredNorm();
}

// axis-parallel ellipsoid with condition 1e6: f = Σ 10^(6·i/(n−1)) x_i²
double ellipsoid(const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size();
  double f = 0;
  for (Eigen::Index i = 0; i < n; ++i) f += std::pow(1e6, double(i) / double(n - 1)) * x[i] * x[i];
  return f;
}

double rosenbrock(const Eigen::VectorXd& x) {
  double f = 0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
    f += 100 * std::pow(x[i] * x[i] - x[i + 1], 2) + std::pow(1 - x[i], 2);
  return f;
}

// one generation: evaluate what ask() gives and tell it back
void step(Cmaes& es, const Objective& f) {
  const std::vector<Eigen::VectorXd>& xs = es.ask();
  std::vector<double> fitness;
  for (const Eigen::VectorXd& x : xs) fitness.push_back(f(x));
  es.tell(fitness);
}

void run(Cmaes& es, const Objective& f) {
  while (!es.done()) step(es, f);
}

CmaesOptions options(int lambda, double sigma0, double stop_fitness, std::uint64_t seed = 1) {
  CmaesOptions o;
  o.lambda = lambda;
  o.sigma0 = sigma0;
  o.stop_fitness = stop_fitness;
  o.seed = seed;
  o.max_iterations = 5000;
  return o;
}

TEST(Cmaes, DefaultOptionsAreDocumentedValues) {
  const CmaesOptions o;
  EXPECT_EQ(o.lambda, 24);
  Cmaes es(Eigen::VectorXd::Zero(10), o);
  EXPECT_EQ(es.lambda(), 24);
  EXPECT_EQ(es.ask().size(), 24u);
}

TEST(Cmaes, SphereReaches1e10Within2000Evaluations) {
  // λ = 10, σ0 = 1, from 3·1 (f = 90)
  Cmaes es(Eigen::VectorXd::Constant(10, 3.0), options(10, 1.0, 1e-10));
  run(es, sphere);
  EXPECT_EQ(es.stop_reason(), "stop_fitness");
  EXPECT_LT(es.best_fitness(), 1e-10);
  EXPECT_LE(es.evaluations(), 2000);
  EXPECT_NEAR(sphere(es.best_x()), es.best_fitness(), 0.0);
  std::printf("sphere: %ld evaluations, f = %.3g\n", es.evaluations(), es.best_fitness());
}

TEST(Cmaes, EllipsoidCondition1e6Converges) {
  // λ = 10, σ0 = 1, from 1·1; CMA-ES needs ~6e3 evaluations after learning C
  Cmaes es(Eigen::VectorXd::Constant(10, 1.0), options(10, 1.0, 1e-8));
  run(es, ellipsoid);
  EXPECT_EQ(es.stop_reason(), "stop_fitness");
  EXPECT_LT(es.best_fitness(), 1e-8);
  EXPECT_LE(es.evaluations(), 12000);
  // the learnt covariance follows the inverse hessian: condition of C near 1e6
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(es.covariance());
  EXPECT_GT(eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff(), 1e4);
  std::printf("ellipsoid: %ld evaluations, f = %.3g\n", es.evaluations(), es.best_fitness());
}

TEST(Cmaes, RosenbrockFromZeroReaches1e6) {
  // λ = 10, σ0 = 0.5, from 0; published CMA-ES cost is ~1e4 evaluations for n = 10
  Cmaes es(Eigen::VectorXd::Zero(10), options(10, 0.5, 1e-6));
  run(es, rosenbrock);
  EXPECT_EQ(es.stop_reason(), "stop_fitness");
  EXPECT_LT(es.best_fitness(), 1e-6);
  EXPECT_LE(es.evaluations(), 20000);
  EXPECT_LT((es.best_x() - Eigen::VectorXd::Ones(10)).norm(), 1e-2);
  std::printf("rosenbrock: %ld evaluations, f = %.3g\n", es.evaluations(), es.best_fitness());
}

TEST(Cmaes, SameSeedGivesIdenticalSequence) {
  Cmaes a(Eigen::VectorXd::Constant(10, 3.0), options(10, 1.0, -1, 7));
  Cmaes b(Eigen::VectorXd::Constant(10, 3.0), options(10, 1.0, -1, 7));
  Cmaes other(Eigen::VectorXd::Constant(10, 3.0), options(10, 1.0, -1, 8));
  for (int g = 0; g < 50; ++g) {
    const std::vector<Eigen::VectorXd> xa = a.ask(), xb = b.ask();
    for (size_t k = 0; k < xa.size(); ++k) ASSERT_EQ(xa[k], xb[k]) << "generation " << g;
    step(a, rosenbrock);
    step(b, rosenbrock);
    step(other, rosenbrock);
  }
  EXPECT_EQ(a.mean(), b.mean());
  EXPECT_EQ(a.sigma(), b.sigma());
  EXPECT_NE(a.mean(), other.mean());
}

TEST(Cmaes, JsonCheckpointResumesBitIdentically) {
  CmaesOptions o = options(10, 0.5, -1, 3);
  o.lower = Eigen::VectorXd::Constant(10, -0.5);
  o.upper = Eigen::VectorXd::Constant(10, 2.0);
  Cmaes original(Eigen::VectorXd::Zero(10), o);
  for (int g = 0; g < 40; ++g) step(original, rosenbrock);

  // after a tell, through text (as a checkpoint file would be)
  Cmaes resumed = Cmaes::from_json(nlohmann::json::parse(original.to_json().dump()));
  EXPECT_EQ(resumed.iteration(), original.iteration());
  EXPECT_EQ(resumed.evaluations(), original.evaluations());
  for (int g = 0; g < 40; ++g) {
    const std::vector<Eigen::VectorXd> xa = original.ask(), xb = resumed.ask();
    for (size_t k = 0; k < xa.size(); ++k) ASSERT_EQ(xa[k], xb[k]) << "generation " << g;
    step(original, rosenbrock);
    step(resumed, rosenbrock);
  }
  EXPECT_EQ(original.mean(), resumed.mean());
  EXPECT_EQ(original.sigma(), resumed.sigma());
  EXPECT_EQ(original.covariance(), resumed.covariance());
  EXPECT_EQ(original.best_fitness(), resumed.best_fitness());

  // between ask and tell: the pending generation travels too
  const std::vector<Eigen::VectorXd> pending = original.ask();
  Cmaes mid = Cmaes::from_json(nlohmann::json::parse(original.to_json().dump()));
  const std::vector<Eigen::VectorXd> restored = mid.ask();
  ASSERT_EQ(restored.size(), pending.size());
  for (size_t k = 0; k < pending.size(); ++k) EXPECT_EQ(restored[k], pending[k]);
  step(original, rosenbrock);
  step(mid, rosenbrock);
  EXPECT_EQ(original.mean(), mid.mean());
  EXPECT_EQ(original.to_json(), mid.to_json());
}

TEST(Cmaes, FromJsonRefusesOtherFormats) {
  Cmaes es(Eigen::VectorXd::Zero(3), CmaesOptions{});
  nlohmann::json j = es.to_json();
  j["version"] = 2;
  EXPECT_THROW(Cmaes::from_json(j), InputError);
  j = es.to_json();
  j["format"] = "something-else";
  EXPECT_THROW(Cmaes::from_json(j), InputError);
  j = es.to_json();
  j.erase("p_c");
  EXPECT_THROW(Cmaes::from_json(j), InputError);
}

// fuzz_checkpoint's finding: integers that are no integers or out of their type's range (a seed
// of 20 digits parses as a double) are refused, not converted
TEST(Cmaes, FromJsonRefusesIntegersOutOfRange) {
  Cmaes es(Eigen::VectorXd::Zero(3), CmaesOptions{});
  for (const char* field : {"seed", "lambda", "max_iterations"}) {
    for (const nlohmann::json& bad :
         {nlohmann::json::parse("60451216379200822465"), nlohmann::json(6.0)}) {
      nlohmann::json j = es.to_json();
      j["options"][field] = bad;
      EXPECT_THROW(Cmaes::from_json(j), InputError) << field << " = " << bad.dump();
    }
  }
  nlohmann::json j = es.to_json();
  j["options"]["seed"] = -1;
  EXPECT_THROW(Cmaes::from_json(j), InputError);
  j = es.to_json();
  j["iteration"] = 1e12;
  EXPECT_THROW(Cmaes::from_json(j), InputError);
  j = es.to_json();
  j["options"]["seed"] = 18446744073709551615ull;  // the largest seed is fine
  EXPECT_EQ(Cmaes::from_json(j).to_json()["options"]["seed"], 18446744073709551615ull);
}

TEST(Cmaes, BoundsRespectedByEveryCandidate) {
  // optimum (5, …) lies outside the box [−1, 2]ⁿ: the solution is the corner 2·1
  CmaesOptions o = options(10, 1.0, -1);
  o.lower = Eigen::VectorXd::Constant(10, -1.0);
  o.upper = Eigen::VectorXd::Constant(10, 2.0);
  o.max_iterations = 300;
  Cmaes es(Eigen::VectorXd::Zero(10), o);
  const auto shifted = [](const Eigen::VectorXd& x) {
    return (x - Eigen::VectorXd::Constant(x.size(), 5.0)).squaredNorm();
  };
  while (!es.done()) {
    for (const Eigen::VectorXd& x : es.ask()) {
      ASSERT_TRUE((x.array() >= -1.0).all() && (x.array() <= 2.0).all());
    }
    step(es, shifted);
  }
  EXPECT_LT((es.best_x() - Eigen::VectorXd::Constant(10, 2.0)).norm(), 1e-4);
  std::printf("bounds: %ld evaluations, |best_x - 2| = %.3g\n", es.evaluations(),
              (es.best_x() - Eigen::VectorXd::Constant(10, 2.0)).norm());
  // the penalty keeps the mean near the box rather than drifting towards 5
  EXPECT_LT((es.mean().array() - 2.0).abs().maxCoeff(), 1e-3);
}

TEST(Cmaes, StopFitnessAndMaxIterationsStop) {
  Cmaes es(Eigen::VectorXd::Constant(10, 3.0), options(10, 1.0, 1e-3));
  run(es, sphere);
  EXPECT_TRUE(es.done());
  EXPECT_EQ(es.stop_reason(), "stop_fitness");
  EXPECT_LT(es.best_fitness(), 1e-3);
  // it stopped at the first generation below the target, far above the 1e-10 run
  EXPECT_GT(es.best_fitness(), 1e-6);

  CmaesOptions o = options(10, 1.0, -1);
  o.max_iterations = 17;
  Cmaes limited(Eigen::VectorXd::Constant(10, 3.0), o);
  EXPECT_FALSE(limited.done());
  EXPECT_EQ(limited.stop_reason(), "");
  run(limited, sphere);
  EXPECT_EQ(limited.stop_reason(), "max_iterations");
  EXPECT_EQ(limited.iteration(), 17);
  EXPECT_EQ(limited.evaluations(), 170);
}

TEST(Cmaes, TolXStopsAConvergedRun) {
  CmaesOptions o = options(10, 1.0, -INFINITY);
  o.tol_x = 1e-8;
  o.tol_fun = 0;
  Cmaes es(Eigen::VectorXd::Constant(10, 3.0), o);
  run(es, sphere);
  EXPECT_EQ(es.stop_reason(), "tol_x");
  EXPECT_LT(es.sigma(), 1e-7);
}

TEST(Cmaes, InvalidOptionsThrow) {
  CmaesOptions o;
  o.lambda = 1;
  EXPECT_THROW(Cmaes(Eigen::VectorXd::Zero(3), o), std::invalid_argument);
  o = CmaesOptions{};
  o.sigma0 = 0;
  EXPECT_THROW(Cmaes(Eigen::VectorXd::Zero(3), o), std::invalid_argument);
  o = CmaesOptions{};
  o.lower = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(Cmaes(Eigen::VectorXd::Zero(3), o), std::invalid_argument);
  Cmaes es(Eigen::VectorXd::Zero(3), CmaesOptions{});
  EXPECT_THROW(es.tell(std::vector<double>(24, 0.0)), std::logic_error);
  es.ask();
  EXPECT_THROW(es.tell(std::vector<double>(3, 0.0)), std::logic_error);
}

}  // namespace
}  // namespace kw
