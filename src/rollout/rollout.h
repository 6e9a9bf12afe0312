// A rollout: the walking controller driving the simulated biped for a span of time
// (docs/design.md §5, §6): target poses at 30 Hz, desired accelerations and hybrid-dynamics torques
// at 900 Hz. The only outside forces are named pushes. The one loop behind `walk`, the objective
// and the benchmarks.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controller/walking_controller.h"
#include "rollout/leg_compliance.h"
#include "rollout/push.h"
#include "rollout/tracking_error.h"
#include "rollout/walker_frame.h"
#include "sim/fall_detector.h"
#include "sim/hybrid_dynamics.h"
#include "sim/joint_tracking.h"

namespace kw {

struct RolloutOptions {
  double seconds = 10.0;  // simulated time
  int start_frame = 0;    // reference frame to start from
  ControllerSettings controller;
  TrackingGains gains = default_tracking_gains();
  HybridDynamicsOptions hybrid = default_hybrid_dynamics_options();
  LegComplianceSettings compliance;  // legs on the floor compliant (off by default)
  FallOptions fall = default_fall_options();
  TrackingErrorWeights weights;
  PushSchedule push;  // none by default
  // the target moves on within a 30 Hz frame with its feed-forward acceleration as well as its
  // rate, q(τ) = q · Exp(ω τ + ½ ω̇ τ²) with rate ω + ω̇ τ, and so reaches the next target at the
  // frame's end; with the rate alone (false, legacy) it falls ½ ω̇ dt² short and its rate lags
  // what ω̇ prescribes by ω̇ τ: a 30 Hz sawtooth in the desired accelerations (docs/walking.md,
  // "The target within a frame")
  bool quadratic_target = false;
  int record_every_frames = 0;       // keep qpos every this many 30 Hz frames (0: none)
  bool measure_floor_force = false;  // the feet's floor force and flight in every physics step
  // called after every 30 Hz frame with the simulation, the controller and what the frame did
  // (logs, viewers)
  std::function<void(const Simulation&, const WalkingController&, const WalkerFrame&)> on_frame;
};

struct RolloutResult {
  bool fell = false;
  double fall_time_s = -1.0;  // simulated time of the fall, -1 if none
  std::string fall_reason;
  double seconds = 0.0;               // simulated time actually run
  double distance_m = 0.0;            // pelvis travel along the start heading
  double reference_distance_m = 0.0;  // the reference's over the same frames
  double track_error = 0.0;           // E_track summed over the frames run
  long physics_steps = 0;
  long torque_limit_hits = 0;  // joint-steps whose torque was clamped
  int max_newton_iterations = 0;
  double peak_torque = 0.0;         // largest joint torque component applied, N m
  int peak_torque_dof = -1;         // the MuJoCo DoF that carried it (-1: no step taken)
  double peak_torque_time_s = 0.0;  // and when, simulated time
  // with measure_floor_force: the largest normal floor force on the feet, N, and the physics
  // steps with neither foot on the floor
  double peak_floor_force = 0.0;
  long airborne_steps = 0;
  // and the steps with both feet down, the largest joint torque with two and with one (N m)
  long double_support_steps = 0;
  double peak_torque_double_support = 0.0, peak_torque_single_support = 0.0;
  double wall_s = 0.0;
  std::vector<std::vector<double>> qpos;  // recorded frames (record_every_frames)
};

RolloutResult run_rollout(const Skeleton& skeleton, const mjModel* model,
                          std::shared_ptr<const ReferenceMotion> reference, const Theta& theta,
                          const RolloutOptions& options = {});

}  // namespace kw
