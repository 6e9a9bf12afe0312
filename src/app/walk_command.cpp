// kinectwalker walk [--reference FILE] [--P x,y,z] [--theta FILE|--params TABLE|--baseline]
//                   [--seconds S] [--mirror] [--push FORCE_N,DURATION_S,EVERY_S] [--push-dir x,y]
//                   [--json]
// Simulates the walking controller; without --seconds it runs the 20 s objective evaluation
// (reference + mirror, docs/design.md §8).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/walk_setup.h"
#include "rollout/objective.h"

namespace kw::app {
namespace {

// where the peak joint torque was: the DoF (mujoco_model.h dof_name) and the time
nlohmann::json peak_torque_at_json(const RolloutResult& r, const mjModel* m) {
  if (r.peak_torque_dof < 0) return nullptr;
  return {{"dof", dof_name(m, r.peak_torque_dof)}, {"time_s", r.peak_torque_time_s}};
}

nlohmann::json half_json(const RolloutResult& r, double weight_n, const mjModel* m) {
  const double steps = std::max<long>(1, r.physics_steps);
  return {{"fell", r.fell},
          {"fall_time_s", r.fell ? nlohmann::json(r.fall_time_s) : nlohmann::json(nullptr)},
          {"fall_reason", r.fall_reason},
          {"seconds", r.seconds},
          {"distance_m", r.distance_m},
          {"reference_distance_m", r.reference_distance_m},
          {"E_track", r.track_error},
          {"torque_limit_hits", r.torque_limit_hits},
          {"peak_torque_nm", r.peak_torque},
          {"peak_torque_at", peak_torque_at_json(r, m)},
          {"peak_floor_force_bw", r.peak_floor_force / weight_n},
          {"airborne_share", r.airborne_steps / steps},
          {"double_support_share", r.double_support_steps / steps},
          {"peak_torque_double_support_nm", r.peak_torque_double_support},
          {"peak_torque_single_support_nm", r.peak_torque_single_support},
          {"wall_s", r.wall_s}};
}

// the result line's numbers and the wall clock they took
struct WalkOutcome {
  nlohmann::json j;
  double wall_s = 0.0, simulated_s = 0.0;
  long steps = 0;
};

// --seconds: one rollout of that length
WalkOutcome walk_for_seconds(const WalkSetup& w, double seconds, double weight_n) {
  RolloutOptions o = w.rollout;
  o.seconds = seconds;
  const RolloutResult r = run_rollout(w.skeleton, w.model.get(), w.reference, w.theta, o);
  WalkOutcome out{half_json(r, weight_n, w.model.get()), r.wall_s, r.seconds, r.physics_steps};
  out.j["E_track"] = r.track_error;
  return out;
}

// the 20 s objective evaluation: reference, then mirror (docs/design.md §8)
WalkOutcome walk_objective(const WalkSetup& w, double weight_n) {
  ObjectiveOptions o;
  o.rollout = w.rollout;
  const ObjectiveResult r = evaluate_objective(w.skeleton, w.model.get(), *w.reference, w.theta, o);
  const RolloutResult& first = r.halves[0].fell ? r.halves[0] : r.halves[1];
  WalkOutcome out;
  out.j = {
      {"fell", r.fell()},
      {"fall_time_s",
       r.fell() ? nlohmann::json(first.fall_time_s + (r.halves[0].fell ? 0.0 : r.halves[0].seconds))
                : nlohmann::json(nullptr)},
      {"seconds", r.halves[0].seconds + r.halves[1].seconds},
      {"distance_m", r.halves[0].distance_m + r.halves[1].distance_m},
      {"reference_distance_m", r.halves[0].reference_distance_m + r.halves[1].reference_distance_m},
      {"E", r.E},
      {"E_balance", r.E_balance},
      {"E_track", r.E_track},
      {"E_param", r.E_param},
      {"torque_limit_hits", r.halves[0].torque_limit_hits + r.halves[1].torque_limit_hits},
      {"peak_floor_force_bw",
       std::max(r.halves[0].peak_floor_force, r.halves[1].peak_floor_force) / weight_n},
      {"halves",
       {half_json(r.halves[0], weight_n, w.model.get()),
        half_json(r.halves[1], weight_n, w.model.get())}}};
  for (const RolloutResult& h : r.halves) {
    out.wall_s += h.wall_s;
    out.simulated_s += h.seconds;
    out.steps += h.physics_steps;
  }
  return out;
}

// what was walked: speed, reference, P, θ, controller, table and push
void add_walk_context(nlohmann::json& j, const WalkOutcome& o, const WalkSetup& w,
                      const WalkArgs& a) {
  j["sim_steps_per_s"] = o.wall_s > 0 ? o.steps / o.wall_s : 0.0;
  j["realtime_factor"] = o.wall_s > 0 ? o.simulated_s / o.wall_s : 0.0;
  j["wall_s"] = o.wall_s;
  j["reference"] = w.reference_name;
  j["P"] = {w.p.x, w.p.y, w.p.z};
  j["theta"] = to_json(w.theta);
  j["theta_file"] = theta_file_json(w);
  j["controller"] = to_json(controller_block_of(w.rollout));
  j["floor"] = floor_json(w.world);
  if (!a.params.empty()) j["params"] = a.params;
  if (w.rollout.push.active())
    j["push"] = {{"force_n", w.rollout.push.force_n},
                 {"duration_s", w.rollout.push.duration_s},
                 {"every_s", w.rollout.push.every_s},
                 {"first_s", w.rollout.push.first_s},
                 {"direction", {w.rollout.push.direction.x(), w.rollout.push.direction.y()}}};
}

// the human-readable line above the JSON one
void print_walk_line(const WalkSetup& w, const nlohmann::json& j) {
  std::printf("walk %s, P=(%.2f, %.2f, %.2f): %s after %.2f s, %.2f m of %.2f m",
              w.reference_name.c_str(), w.p.x, w.p.y, w.p.z,
              j["fell"].get<bool>() ? "FELL" : "walking", j["seconds"].get<double>(),
              j["distance_m"].get<double>(), j["reference_distance_m"].get<double>());
  if (j.contains("E")) std::printf(", E = %.1f", j["E"].get<double>());
  std::printf(", %.1fx real time\n", j["realtime_factor"].get<double>());
}

void run_walk(const WalkArgs& a) {
  WalkSetup w = make_walk_setup(a);
  w.rollout.measure_floor_force = true;
  const double weight_n = mj_getTotalmass(w.model.get()) * 9.81;
  WalkOutcome o =
      a.seconds > 0 ? walk_for_seconds(w, a.seconds, weight_n) : walk_objective(w, weight_n);
  add_walk_context(o.j, o, w, a);
  if (!a.json) print_walk_line(w, o.j);
  std::cout << o.j.dump() << "\n";
}

}  // namespace

void add_walk_command(CLI::App& app) {
  auto args = std::make_shared<WalkArgs>();
  auto* cmd = app.add_subcommand("walk", "simulate the walking controller on a reference walk");
  add_walk_options(cmd, *args);
  cmd->add_option("--seconds", args->seconds,
                  "simulate this long (default: the 20 s objective evaluation)");
  cmd->add_flag("--json", args->json, "print only the JSON result line");
  cmd->callback([args] { run_walk(*args); });
}

}  // namespace kw::app
