// Standing before walking (issue 17, "stand first"; docs/walking.md, "Standing"): the tracking
// scheme of the walk holds a standing pose on both feet and balances with the walking
// controller's stance rules applied to both legs (docs/design.md §5): each hip servoes the
// pelvis to its upright target under the simulated thigh (rule 2), each foot tilts against the
// centre of mass's drift over the feet and its velocity (rule 6, θ's K_stb_pos and K_stb_vel),
// realised under a shin halfway between the simulated and the target one. The root is free;
// nothing but the joint torques and the floor moves the body, pushes aside.
#pragma once

#include <string>

#include "controller/theta.h"
#include "rollout/push.h"
#include "sim/fall_detector.h"
#include "sim/hybrid_dynamics.h"
#include "sim/joint_tracking.h"

namespace kw {

struct StandingOptions {
  double seconds = 60.0;  // simulated time
  TrackingGains gains = default_tracking_gains();
  HybridDynamicsOptions hybrid = default_hybrid_dynamics_options();
  FallOptions fall = default_fall_options();
  PushSchedule push;  // at the chest; none by default
  // the feet's targets are realised under a shin this far from the simulated toward the target
  // one (ControllerSettings::stance_ankle_shin_blend, the walk's 0.5)
  double shin_blend = 0.5;
  // rule 2's weight: the thigh's world target moves this far from the target toward the
  // simulated thigh (1: the walk's, the hip servoes the pelvis alone)
  double hip_weight = 1.0;
};

struct StandingResult {
  bool fell = false;
  double fall_time_s = -1.0;  // -1 if none
  std::string fall_reason;
  double seconds = 0.0;             // simulated time run
  double max_cm_drift_m = 0.0;      // largest horizontal distance of the CM from its start
  double final_cm_drift_m = 0.0;    // at the end
  double final_cm_speed_mps = 0.0;  // horizontal, over the last frame
  double peak_torque_nm = 0.0;
  long torque_limit_hits = 0;
};

// The character's rest pose with its lowest sole corner on the floor: legs straight, feet flat
// under the hips, arms down.
Pose standing_pose(const Skeleton& skeleton);

// Holds `pose` (both feet on the floor) for options.seconds with the balance rules above and
// feedback gains from `theta`; ends at a fall.
StandingResult run_standing(const Skeleton& skeleton, const mjModel* model, const Pose& pose,
                            const Theta& theta, const StandingOptions& options);

}  // namespace kw
