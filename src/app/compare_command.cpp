// kinectwalker compare [--params TABLE] [--json] [--threads N] [--test-set full|quick]
//                      [--half-seconds S] [--reference FILE] [--baseline-theta FILE|legacy]
// The comparison of Lee & Kwon 2017 §7: over a test set of P, including points between the grid
// points, the parameterised controller (θ blended from the table, params/idw.h) against the
// baseline θ (the default θ file unless named), each on the 20 s evaluation of the reference
// modulated by P. Per controller: the success rate (the whole evaluation without a fall), the
// mean walked time and the mean E.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/offline_setup.h"
#include "character/character.h"
#include "core/error.h"
#include "optimize/parallel_evaluation.h"
#include "params/idw.h"
#include "params/theta_file.h"

namespace kw::app {
namespace {

struct CompareArgs {
  std::string params;
  bool json = false;
  int threads = 0;                // 0: all cores
  std::string test_set = "full";  // full: 5×5×9 + the paper's two examples; quick: 2×2×3 + 2
  double half_seconds = 10.0;     // the evaluation's halves (10 s: the paper's 20 s)
  std::string reference;          // base walk; empty: the shipped one
  std::string baseline_theta;     // θ file for the baseline side; empty: the default θ file
};

// the baseline side's θ file: the default's unless named; "legacy": the hand-tuned baseline θ
// under the legacy controller (an empty file)
ThetaFile baseline_theta_file(const std::string& name) {
  if (name == "legacy") return {};
  return read_theta_file(name.empty() ? default_theta_path() : name);
}

// n values evenly spaced over [lo, hi], both ends included
std::vector<double> spaced(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(n == 1 ? lo : lo + (hi - lo) * i / (n - 1));
  return v;
}

// The test set over the paper's ranges (docs/design.md §7): a regular grid that puts points
// between the optimised ones, plus the paper's two examples P = (0.05, −0.05, −0.15) and
// (0.05, −0.05, 0.05).
std::vector<ModulationParams> test_set(const std::string& name) {
  std::vector<double> xs, ys, zs;
  if (name == "full") {
    xs = spaced(0.0, 0.2, 5), ys = spaced(-0.2, 0.0, 5), zs = spaced(-0.2, 0.2, 9);
  } else if (name == "quick") {
    xs = {0.05, 0.15}, ys = {-0.15, -0.05}, zs = {-0.15, 0.0, 0.15};
  } else {
    throw InputError("--test-set", 0, "expected full or quick, got '" + name + "'");
  }
  std::vector<ModulationParams> set;
  for (double x : xs)
    for (double y : ys)
      for (double z : zs) set.push_back({x, y, z});
  set.push_back({0.05, -0.05, -0.15});
  set.push_back({0.05, -0.05, 0.05});
  return set;
}

struct Outcome {
  double E = 0.0;
  bool fell = false;
  double walked_s = 0.0;  // simulated time before a fall (both halves)
};

nlohmann::json outcome_json(const Outcome& o) {
  return {{"E", o.E}, {"fell", o.fell}, {"walked_s", o.walked_s}};
}

struct Summary {
  double success_rate = 0.0, mean_walked_s = 0.0, mean_E = 0.0;
};

Summary summarise(const std::vector<Outcome>& v) {
  Summary s;
  for (const Outcome& o : v) {
    s.success_rate += !o.fell;
    s.mean_walked_s += o.walked_s;
    s.mean_E += o.E;
  }
  const double n = std::max<size_t>(1, v.size());
  return {s.success_rate / n, s.mean_walked_s / n, s.mean_E / n};
}

// The two controllers compared, each under the settings its θ belongs to: the table's
// controller block, the baseline θ file's.
struct Sides {
  ParamTable table;
  ThetaFile baseline_file;  // the baseline θ, the default controller
  ObjectiveOptions table_objective, baseline_objective;
};

Sides read_sides(const ObjectiveProblem& problem, ParamTable table, const CompareArgs& a) {
  Sides s{std::move(table), {}, problem.objective, problem.objective};
  apply_controller_block(s.table.controller, s.table_objective.rollout);
  s.baseline_file = baseline_theta_file(a.baseline_theta);
  apply_controller_block(s.baseline_file.controller, s.baseline_objective.rollout);
  return s;
}

// each side's outcome at each P of `set`
struct Outcomes {
  std::vector<Outcome> baseline, parameterized;
};

Outcomes evaluate_sides(const ObjectiveProblem& problem, const Sides& sides,
                        const std::vector<ModulationParams>& set, int threads) {
  const int n = static_cast<int>(set.size());
  // the reference for each P, then both controllers on it: every rollout is one task
  std::vector<std::unique_ptr<ReferenceMotion>> refs(set.size());
  parallel_for(n, threads, [&](int i) {
    refs[i] = std::make_unique<ReferenceMotion>(
        reference_for(problem.skeleton, problem.base_walk, set[i]));
  });
  std::vector<Theta> blended;
  for (const ModulationParams& p : set) blended.push_back(blend_theta(sides.table, p));
  Outcomes out{std::vector<Outcome>(set.size()), std::vector<Outcome>(set.size())};
  parallel_for(2 * n, threads, [&](int task) {
    const int i = task / 2;
    const bool with_table = task % 2 == 1;
    const ObjectiveResult r =
        evaluate_objective(problem.skeleton, problem.model.get(), *refs[i],
                           with_table ? blended[i] : sides.baseline_file.theta,
                           with_table ? sides.table_objective : sides.baseline_objective);
    Outcome o{r.E, r.fell(), 0.0};
    for (const RolloutResult& h : r.halves) o.walked_s += h.seconds;
    (with_table ? out.parameterized : out.baseline)[i] = o;
  });
  return out;
}

// one line per P, then the success rates
void print_comparison(const std::vector<ModulationParams>& set, const Outcomes& o, const Summary& b,
                      const Summary& p) {
  std::printf("%-24s %-28s %-28s\n", "P", "baseline: E, walked", "parameterized: E, walked");
  for (size_t i = 0; i < set.size(); ++i)
    std::printf("(%5.2f, %5.2f, %5.2f)     %8.1f %5.1f s %-12s %8.1f %5.1f s %s\n", set[i].x,
                set[i].y, set[i].z, o.baseline[i].E, o.baseline[i].walked_s,
                o.baseline[i].fell ? "FELL" : "", o.parameterized[i].E, o.parameterized[i].walked_s,
                o.parameterized[i].fell ? "FELL" : "");
  std::printf("success rate: baseline %.1f %%, parameterized %.1f %% over %zu points\n",
              100 * b.success_rate, 100 * p.success_rate, set.size());
}

nlohmann::json comparison_json(const CompareArgs& a, const Sides& sides,
                               const std::vector<ModulationParams>& set, const Outcomes& o,
                               const Summary& b, const Summary& p) {
  nlohmann::json per_point = nlohmann::json::array();
  for (size_t i = 0; i < set.size(); ++i)
    per_point.push_back({{"P", {set[i].x, set[i].y, set[i].z}},
                         {"baseline", outcome_json(o.baseline[i])},
                         {"parameterized", outcome_json(o.parameterized[i])}});
  return {{"params", a.params.empty() ? default_param_table_path() : a.params},
          {"baseline", a.baseline_theta == "legacy" ? "baseline θ"
                       : a.baseline_theta.empty()   ? default_theta_path()
                                                    : a.baseline_theta},
          {"parameterized_controller", to_json(controller_block_of(sides.table_objective.rollout))},
          {"baseline_controller", to_json(controller_block_of(sides.baseline_objective.rollout))},
          {"test_set", a.test_set},
          {"points", set.size()},
          {"evaluation_s", 2 * a.half_seconds},
          {"baseline_success_rate", b.success_rate},
          {"parameterized_success_rate", p.success_rate},
          {"baseline_mean_walked_s", b.mean_walked_s},
          {"parameterized_mean_walked_s", p.mean_walked_s},
          {"baseline_mean_E", b.mean_E},
          {"parameterized_mean_E", p.mean_E},
          {"per_point", per_point}};
}

void run_compare(const CompareArgs& a) {
  if (!(a.half_seconds > 0)) throw InputError("--half-seconds", 0, "must be positive");
  ParamTable table = read_param_table_for(a.params.empty() ? default_param_table_path() : a.params,
                                          make_character());
  // the test set's references are modulations of the walk the table was optimised on
  const GridWorld world = make_table_grid_world(table, a.reference, a.half_seconds);
  const Sides sides = read_sides(world.problem, std::move(table), a);
  const std::vector<ModulationParams> set = test_set(a.test_set);
  const Outcomes o = evaluate_sides(world.problem, sides, set, resolve_thread_count(a.threads));
  const Summary b = summarise(o.baseline), p = summarise(o.parameterized);
  if (!a.json) print_comparison(set, o, b, p);
  std::cout << comparison_json(a, sides, set, o, b, p).dump() << "\n";
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd =
      app.add_subcommand("compare", "parameterised controller vs baseline over a test set of P");
  cmd->add_option(
      "--params", args->params,
      "parameter table (kw optimize; default: the shipped " + default_param_table_path() + ")");
  cmd->add_flag("--json", args->json, "print only the JSON result line");
  cmd->add_option("--threads", args->threads, "evaluation threads (default: all cores)");
  cmd->add_option("--test-set", args->test_set,
                  "full: 5x5x9 grid + the paper's 2 examples (227 P); quick: 2x2x3 + 2 (14 P)");
  cmd->add_option("--half-seconds", args->half_seconds,
                  "seconds per half of the evaluation (default 10: the 20 s evaluation)");
  cmd->add_option("--reference", args->reference, "base walk, BVH (default data/base_walk.bvh)");
  cmd->add_option(
      "--baseline-theta", args->baseline_theta,
      "θ file for the baseline side, with its controller (default: " + default_theta_path() +
          "; legacy: the hand-tuned baseline θ under the legacy controller)");
  cmd->callback([args] { run_compare(*args); });
}

}  // namespace kw::app
