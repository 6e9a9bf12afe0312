#include "optimize/robustness_pass.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "core/json_fields.h"
#include "optimize/cmaes.h"
#include "optimize/grid_schedule.h"

namespace kw {

namespace jf = json_fields;

namespace {

// a sum that is not finite (a diverged rollout is a fall, so it should not happen) ranks last
constexpr double kWorstE = 1e12;

}  // namespace

nlohmann::json to_json(const RobustnessSettings& s) {
  nlohmann::json offsets = nlohmann::json::array();
  for (const ModulationParams& o : s.offsets) offsets.push_back(to_json(o));
  return {{"offsets", offsets},
          {"lambda", s.lambda},
          {"sigma0", s.sigma0},
          {"iterations", s.iterations},
          // JSON has no infinity: every point is written as null
          {"radius_m", std::isfinite(s.radius_m) ? nlohmann::json(s.radius_m) : nlohmann::json()},
          {"theta_lower", s.theta_lower},
          {"theta_upper", s.theta_upper},
          {"failure_E", s.failure_E},
          {"seed", s.seed}};
}

nlohmann::json to_json(const RefinedPoint& p) {
  return {{"grid_index", p.grid_index},
          {"E_robust_before", p.E_robust_before},
          {"E_robust_after", p.E_robust_after},
          {"replaced", p.replaced},
          {"iterations", p.iterations},
          {"evaluations", p.evaluations},
          {"seconds", p.seconds}};
}

RefinedPoint refined_point_from_json(const nlohmann::json& j, const std::string& source,
                                     const std::string& path) {
  const jf::Where w{source, path};
  RefinedPoint p;
  p.grid_index =
      static_cast<int>(jf::integer(jf::member(j, w, "grid_index"), w / "grid_index", 0, 1L << 30));
  p.E_robust_before = jf::finite_number(jf::member(j, w, "E_robust_before"), w / "E_robust_before");
  p.E_robust_after = jf::finite_number(jf::member(j, w, "E_robust_after"), w / "E_robust_after");
  p.replaced = jf::boolean(jf::member(j, w, "replaced"), w / "replaced");
  p.iterations =
      static_cast<int>(jf::integer(jf::member(j, w, "iterations"), w / "iterations", 0, 1L << 30));
  p.evaluations = jf::integer(jf::member(j, w, "evaluations"), w / "evaluations", 0, 1L << 50);
  p.seconds = jf::finite_number(jf::member(j, w, "seconds"), w / "seconds");
  return p;
}

std::vector<double> robust_scores(GenerationEvaluator& evaluator, const ModulationParams& p,
                                  const std::vector<ModulationParams>& offsets,
                                  const std::vector<Theta>& candidates) {
  std::vector<double> sum = evaluator.evaluate(p, candidates);
  for (const ModulationParams& o : offsets) {
    const std::vector<double> e = evaluator.evaluate({p.x + o.x, p.y + o.y, p.z + o.z}, candidates);
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += e[i];
  }
  for (double& s : sum)
    if (!std::isfinite(s)) s = kWorstE;
  return sum;
}

std::vector<int> robustness_order(const ParamTable& table, double radius_m) {
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(table.points.size()); ++i) {
    const TablePoint& t = table.points[i];
    if (t.success && t.effective_P.vec().norm() <= radius_m) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return table.points[a].effective_P.vec().norm() < table.points[b].effective_P.vec().norm();
  });
  return order;
}

RefinedPoint refine_point(TablePoint& point, GenerationEvaluator& evaluator,
                          const RobustnessSettings& s,
                          const std::function<void(const RobustnessProgress&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto since_start = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const ModulationParams p = point.effective_P;
  const std::array<double, Theta::kSize> start = point.theta.to_array();
  CmaesOptions o;
  o.lambda = s.lambda;
  o.sigma0 = s.sigma0;
  o.lower = Eigen::VectorXd::Constant(Theta::kSize, s.theta_lower);
  o.upper = Eigen::VectorXd::Constant(Theta::kSize, s.theta_upper);
  o.seed = stage_seed(s.seed, point.grid_index, 0);
  o.max_iterations = s.iterations;
  Eigen::VectorXd mean0(Theta::kSize);
  for (int i = 0; i < Theta::kSize; ++i)
    mean0[i] = std::clamp(start[i], s.theta_lower, s.theta_upper);
  Cmaes cma(mean0, o);

  RefinedPoint r;
  r.grid_index = point.grid_index;
  double best = std::numeric_limits<double>::infinity();
  Theta best_theta = point.theta;
  while (!cma.done()) {
    const double g0 = since_start();
    std::vector<Theta> batch;
    for (const Eigen::VectorXd& x : cma.ask()) batch.push_back(theta_of(x));
    const size_t n = batch.size();  // the generation's candidates (ask()'s are gone after tell())
    // θ* itself with the first generation: the score to beat
    if (cma.iteration() == 0) batch.push_back(point.theta);
    const std::vector<double> E = robust_scores(evaluator, p, s.offsets, batch);
    cma.tell(std::vector<double>(E.begin(), E.begin() + static_cast<long>(n)));
    if (cma.iteration() == 1) r.E_robust_before = E.back();
    for (size_t i = 0; i < n; ++i)
      if (E[i] < best) {
        best = E[i];
        best_theta = batch[i];
      }
    r.evaluations += static_cast<long>(batch.size() * (1 + s.offsets.size()));
    if (progress)
      progress({point.grid_index, cma.iteration(), std::min(best, r.E_robust_before),
                r.E_robust_before, since_start() - g0, static_cast<int>(batch.size())});
  }
  r.iterations = cma.iteration();
  r.E_robust_after = r.E_robust_before;
  if (best < r.E_robust_before) {
    // the new θ must still walk P itself
    const double E_p = evaluator.evaluate(p, {best_theta})[0];
    ++r.evaluations;
    if (std::isfinite(E_p) && E_p <= s.failure_E) {
      point.theta = best_theta;
      point.E = E_p;
      r.E_robust_after = best;
      r.replaced = true;
    }
  }
  r.seconds = since_start();
  if (r.replaced) {
    // the table's θ now comes from this run: its attempt, at the last stage's P
    PointAttempt a;
    a.stage = point.stage;
    a.P = p;
    a.E = point.E;
    a.success = point.success;
    a.iterations = r.iterations;
    a.evaluations = r.evaluations;
    a.seconds = r.seconds;
    a.robustness_pass = true;
    point.attempts.push_back(a);
  }
  return r;
}

}  // namespace kw
