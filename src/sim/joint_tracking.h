// Desired joint accelerations that servo the simulated character toward a target pose
// (docs/design.md §6; Lee, Kim & Lee 2010, §5):
//
//   q̈_d = Kt · log(R_simᵀ R_target) + Dt · (ω_target − ω_sim) + ω̇_target
//
// per internal joint, in the joint's child frame, which is the frame of MuJoCo's qvel for a ball
// joint; a hinge uses the same law on its angle. The result is what the hybrid dynamics
// (hybrid_dynamics.h) prescribes; it is not a torque.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "kinematics/pose.h"
#include "sim/simulation.h"

namespace kw {

struct TrackingGains {
  // stiffness Kt, 1/s² (rad/s² per rad of error). The 2010 model used 20–40 (docs/design.md §6);
  // on this character the walk needs 120: at 30 the joints lag the stance and swing motion so
  // far that no θ found by search walks more than ~3 s (docs/walking.md)
  double kt = 120.0;
  // damping Dt, 1/s; 2·√Kt makes each joint's error dynamics critically damped (2·√120 ≈ 21.9).
  // Set it with critically_damped() when changing kt.
  double dt = 21.908902300206645;
  // optional per skeleton body multiplier of the stiffness (empty: 1 everywhere); the damping of
  // that body is multiplied by its square root, so the damping ratio stays the same
  std::vector<double> body_scale;

  // gains with stiffness `kt` and damping 2·√kt
  static TrackingGains critically_damped(double kt);
};

inline TrackingGains default_tracking_gains() {
  return {};
}

// What to track: a pose and the rates of its joints' local rotations. ω and ω̇ are per skeleton
// body, the body-frame angular velocity and acceleration of its rotation relative to the parent
// (for the root, relative to the world), expressed in that body's target frame; that is
// d/dt q = ½ q ⊗ (0, ω). For a hinge only the component along its axis is used.
struct TrackingTarget {
  Pose pose;
  std::vector<Vec3> angular_velocity;      // rad/s
  std::vector<Vec3> angular_acceleration;  // rad/s²
};

// The tracking target at `cur` from three consecutive target poses `dt` seconds apart (the 30 Hz
// target poses, docs/design.md §6), by central differences of the local rotations:
//   ω = (log(cur⁻¹ next) + log(prev⁻¹ cur)) / (2 dt),  ω̇ = (log(cur⁻¹ next) − log(prev⁻¹ cur)) /
//   dt².
// Both logs are the same vector in prev's, cur's and next's frames along a constant-rate rotation,
// so the result is in cur's frame. For the first frame of a motion pass prev = cur.
TrackingTarget make_tracking_target(const Skeleton& skeleton, const Pose& prev, const Pose& cur,
                                    const Pose& next, double dt);

// `frame` moved on `tau` seconds into its frame, into `at` (its storage reused): at the frame's
// rate, q(τ) = q · Exp(ω τ) with rate ω; or, `quadratic`, with its acceleration as well,
// q(τ) = q · Exp(ω τ + ½ ω̇ τ²) with rate ω + ω̇ τ, which for central-difference rates reaches the
// next pose at τ = dt. ω̇ and the root position stay as they are.
void advance_tracking_target(const TrackingTarget& frame, double tau, bool quadratic,
                             TrackingTarget& at);

// A target that holds `pose` still (zero rates).
TrackingTarget static_tracking_target(const Pose& pose);

// Desired accelerations for every DoF of `sim`'s model into `qacc_desired` (resized to nv if
// needed, so a preallocated vector never allocates): internal joints from the law above, the
// root's six entries and any DoF that is not the character's zero (unused by the hybrid dynamics).
// Ball joints: error mju_subQuat(q_target, q_sim), which is in qvel's (the current child) frame;
// target ω, ω̇ are rotated from the target child frame into the current one by q_simᵀ q_target.
// Hinges: angle error wrapped into (−π, π], rates along the hinge axis.
void desired_accelerations(const Simulation& sim, const TrackingTarget& target,
                           const TrackingGains& gains, Eigen::VectorXd& qacc_desired);

}  // namespace kw
