// kinectwalker robustness [--theta FILE | --params TABLE] [--reference FILE] [--P x,y,z]
//                         [--kt K] [--heading-gain G] [--threads N] [--json]
// The standard robustness suite (robustness/robustness_suite.h; docs/walking.md) for the walk and
// controller that `walk` would simulate with the same options.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/offline_setup.h"
#include "core/error.h"
#include "robustness/robustness_suite.h"

namespace kw::app {
namespace {

struct RobustnessArgs {
  WalkArgs walk;
  int threads = 0;  // ≤ 0: every hardware thread
  SuiteConfig config = default_suite_config();
};

void print_table(const SuiteSummary& s) {
  std::printf("%-28s %-10s %8s %8s %-7s %5s %8s %8s %6s  %s\n", "case", "group", "length_s",
              "walked_s", "fell", "pace", "peak_Nm", "p99_Nm", "hits", "fall / skip reason");
  for (const CaseResult& r : s.results)
    std::printf("%-28s %-10s %8.2f %8.2f %-7s %5.2f %8.0f %8.0f %6ld  %s\n", r.name.c_str(),
                r.group.c_str(), r.length_s, r.walked_s,
                r.skipped   ? "skip"
                : r.fell    ? "FELL"
                : r.stalled ? "STALLED"
                            : "no",
                r.pace, r.peak_torque_nm, r.p99_torque_nm, r.torque_limit_hits,
                r.skipped ? r.skip_reason.c_str() : r.fall_reason.c_str());
  std::printf(
      "\n%d cases: %d walked, %d fell, %d stalled, %d skipped; max push (N) forward %.0f, back "
      "%.0f, left %.0f, right %.0f; torque peak %.0f N m, p99 %.0f N m (walked cases: %.0f, "
      "%.0f), %ld limit hits; %.1f s on %d threads\n",
      s.cases, s.walked, s.fell, s.stalled, s.skipped, s.max_push_n.at("forward"),
      s.max_push_n.at("back"), s.max_push_n.at("left"), s.max_push_n.at("right"), s.peak_torque_nm,
      s.p99_torque_nm, s.walked_peak_torque_nm, s.walked_p99_torque_nm, s.torque_limit_hits,
      s.seconds, s.threads);
}

void run_robustness(const RobustnessArgs& a) {
  // the suite's pushes are its own named perturbations; a trace from parallel cases is not one
  // file
  if (!a.walk.push.empty())
    throw InputError("--push", 0, "the suite applies its own pushes; --push is for walk");
  if (!a.walk.trace.empty()) throw InputError("--trace", 0, "the suite writes no trace");
  WalkSetup w = make_walk_setup(a.walk);
  const SuiteWorld world = make_suite_world(w, a.walk);

  const std::vector<SuiteCase> cases = make_suite_cases(a.config);
  const SuiteSummary s = run_suite(world, cases, a.threads);
  if (!a.walk.json) {
    std::printf("robustness suite: %s, P=(%g, %g, %g)%s, θ %s%s, controller %s\n\n",
                w.reference_name.c_str(), w.p.x, w.p.y, w.p.z, a.walk.mirror ? ", mirrored" : "",
                !a.walk.params.empty()  ? ("table " + a.walk.params).c_str()
                : !w.theta_file.empty() ? w.theta_file.c_str()
                                        : "baseline",
                a.walk.zero_feedback ? " (feedback zeroed)" : "",
                to_json(controller_block_of(w.rollout)).dump().c_str());
    print_table(s);
    return;
  }
  nlohmann::json j = suite_json(s);
  j["reference"] = w.reference_name;
  j["P"] = {w.p.x, w.p.y, w.p.z};
  j["mirror"] = a.walk.mirror;
  j["theta"] = to_json(w.theta);
  j["theta_file"] = theta_file_json(w);
  j["params"] = a.walk.params.empty() ? nlohmann::json(nullptr) : nlohmann::json(a.walk.params);
  j["controller"] = to_json(controller_block_of(w.rollout));
  j["floor"] = floor_json(world.world);
  std::cout << j.dump() << "\n";
}

}  // namespace

void add_robustness_command(CLI::App& app) {
  auto args = std::make_shared<RobustnessArgs>();
  auto* cmd = app.add_subcommand(
      "robustness",
      "the standard robustness suite: long walk, offsets, pushes, contacts, upper body, CMU walk");
  add_walk_options(cmd, args->walk);
  cmd->add_option("--threads", args->threads, "cases in parallel (default: every core)");
  cmd->add_option("--cmu", args->config.cmu_reference_file,
                  "the CMU walk for the reference case (default: the shared data folder's)");
  cmd->add_option("--performance", args->config.performance_file,
                  "the performance that drives the upper body (default: "
                  "data/performances/mixed.csv)");
  cmd->add_flag("--json", args->walk.json, "print only the JSON summary line");
  cmd->callback([args] { run_robustness(*args); });
}

}  // namespace kw::app
