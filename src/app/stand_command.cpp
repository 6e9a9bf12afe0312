// kinectwalker stand [--theta FILE] [--seconds S] [--kt K] [--shin-blend B] [--hip-weight W]
//                    [--threads N] [--json]
// Standing before walking (rollout/standing.h; docs/walking.md, "Standing"): the standing pose
// held still for S seconds (default 60), then chest pushes of 50–350 N × 0.2 s in each direction,
// each on a fresh stand, with the largest survived per direction.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <set>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/offline_setup.h"
#include "core/error.h"
#include "optimize/parallel_evaluation.h"
#include "rollout/standing.h"

namespace kw::app {
namespace {

struct StandArgs {
  WalkArgs walk;
  int threads = 0;
  std::optional<double> shin_blend;  // StandingOptions::shin_blend (default: the walk's)
  double hip_weight = 1.0;           // StandingOptions::hip_weight
};

struct PushRun {
  std::string direction;
  Vec3 unit;
  double force_n;
  StandingResult result;
};

const double kPushForcesN[] = {50.0, 100.0, 150.0, 200.0, 250.0, 300.0, 350.0};
constexpr double kPushStartS = 1.0, kPushSeconds = 0.2, kPushStandS = 5.0;

nlohmann::json result_json(const StandingResult& r) {
  return {{"fell", r.fell},
          {"fall_time_s", r.fall_time_s},
          {"fall_reason", r.fall_reason},
          {"seconds", r.seconds},
          {"max_cm_drift_m", r.max_cm_drift_m},
          {"final_cm_drift_m", r.final_cm_drift_m},
          {"final_cm_speed_mps", r.final_cm_speed_mps},
          {"peak_torque_nm", r.peak_torque_nm},
          {"torque_limit_hits", r.torque_limit_hits}};
}

// every push of the sweep, run in parallel, each from a fresh stand
std::vector<PushRun> run_pushes(const WalkSetup& w, const Pose& pose, const StandingOptions& base,
                                int threads) {
  std::vector<PushRun> runs;
  const std::pair<const char*, Vec3> dirs[] = {
      {"forward", kForward}, {"back", -kForward}, {"left", kLeft}, {"right", -kLeft}};
  for (const auto& [name, unit] : dirs)
    for (double f : kPushForcesN) runs.push_back({name, unit, f, {}});
  evaluate_in_parallel(static_cast<int>(runs.size()), resolve_thread_count(threads), [&](int i) {
    StandingOptions o = base;
    o.seconds = kPushStandS;
    o.push = {runs[i].force_n, kPushSeconds, 1e9, kPushStartS, runs[i].unit};
    runs[i].result = run_standing(w.skeleton, w.model.get(), pose, w.theta, o);
    return 0.0;
  });
  return runs;
}

void run_stand(const StandArgs& a) {
  if (!a.walk.push.empty()) throw InputError("--push", 0, "stand applies its own pushes");
  const WalkSetup w = make_walk_setup(a.walk);
  StandingOptions o;
  o.seconds = a.walk.seconds > 0 ? a.walk.seconds : 60.0;
  o.gains = w.rollout.gains;
  o.hybrid = w.rollout.hybrid;
  o.fall = w.rollout.fall;
  o.shin_blend = a.shin_blend.value_or(w.rollout.controller.stance_ankle_shin_blend);
  o.hip_weight = a.hip_weight;
  const Pose pose = standing_pose(w.skeleton);
  const StandingResult still = run_standing(w.skeleton, w.model.get(), pose, w.theta, o);
  const std::vector<PushRun> pushes = run_pushes(w, pose, o, a.threads);
  nlohmann::json j = result_json(still);
  nlohmann::json max_push = nlohmann::json::object(), list = nlohmann::json::array();
  std::set<std::string> fallen;  // directions where a force of the sweep (ascending) fell
  for (const PushRun& p : pushes) {
    // the largest force that it and every smaller one of the sweep survived
    if (!max_push.contains(p.direction)) max_push[p.direction] = 0.0;
    if (p.result.fell) fallen.insert(p.direction);
    if (!fallen.contains(p.direction)) max_push[p.direction] = p.force_n;
    nlohmann::json e = result_json(p.result);
    e["direction"] = p.direction;
    e["force_N"] = p.force_n;
    list.push_back(e);
  }
  j["pushes"] = list;
  j["max_push_N"] = max_push;
  j["push_duration_s"] = kPushSeconds;
  j["shin_blend"] = o.shin_blend;
  j["hip_weight"] = o.hip_weight;
  j["theta_file"] = theta_file_json(w);
  j["controller"] = to_json(controller_block_of(w.rollout));
  if (a.walk.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf(
      "standing %.1f s: %s, CM drift max %.3f m, final %.3f m at %.3f m/s, torque peak "
      "%.0f N m\n",
      still.seconds, still.fell ? ("FELL: " + still.fall_reason).c_str() : "no fall",
      still.max_cm_drift_m, still.final_cm_drift_m, still.final_cm_speed_mps, still.peak_torque_nm);
  for (const PushRun& p : pushes)
    std::printf("push %-8s %4.0f N: %s\n", p.direction.c_str(), p.force_n,
                p.result.fell ? ("fell at " + std::to_string(p.result.fall_time_s) + " s").c_str()
                              : "stood");
  std::printf("max push (N): forward %.0f, back %.0f, left %.0f, right %.0f\n",
              max_push["forward"].get<double>(), max_push["back"].get<double>(),
              max_push["left"].get<double>(), max_push["right"].get<double>());
}

}  // namespace

void add_stand_command(CLI::App& app) {
  auto args = std::make_shared<StandArgs>();
  auto* cmd = app.add_subcommand(
      "stand", "standing before walking: the stance rules hold a standing pose, then chest pushes");
  add_walk_options(cmd, args->walk);
  cmd->add_option("--seconds", args->walk.seconds, "seconds to stand still (default 60)");
  cmd->add_option("--threads", args->threads, "push runs in parallel (default: every core)");
  cmd->add_option("--shin-blend", args->shin_blend,
                  "the feet realised under a shin this far from the simulated toward the target "
                  "one (default: the walk's 0.5)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--hip-weight", args->hip_weight,
                  "rule 2's weight: 1 (the walk's) the hips servo the pelvis alone, 0 they hold "
                  "the thighs at their target (default 1)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--json", args->walk.json, "print only the JSON line");
  cmd->callback([args] { run_stand(*args); });
}

}  // namespace kw::app
