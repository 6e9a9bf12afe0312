// What one 30 Hz control frame of the walking biped did (rollout/walker.h): its fall check, its
// share of E_track and the figures of its physics steps.
#pragma once

#include <string>

namespace kw {

// What one control frame did.
struct WalkerFrame {
  bool fell = false;
  std::string fall_reason;
  double track_error = 0.0;  // E_track of this frame
  long torque_limit_hits = 0;
  double peak_torque = 0.0;
  int peak_torque_dof = -1;         // the MuJoCo DoF that carried it
  double peak_torque_time_s = 0.0;  // and the simulated time of that physics step
  int newton_iterations = 0;
  double control_ms = 0.0;  // wall time of the controller's target pose (the live latency)
  // with RolloutOptions::measure_floor_force: the largest floor force on the feet in any physics
  // step (N, normal, both feet) and the physics steps with neither foot touching
  double peak_floor_force = 0.0;
  int airborne_steps = 0;
  // and the physics steps with both feet touching, and the largest joint torque in steps with
  // both feet down and with one (N m): in double support the two prescribed legs close a loop
  // through the floor, and what they fight over is carried by the joints (docs/walking.md)
  int double_support_steps = 0;
  double peak_torque_double_support = 0.0, peak_torque_single_support = 0.0;
};

}  // namespace kw
