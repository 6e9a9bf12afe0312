#include "rollout/standing.h"

#include <algorithm>
#include <cmath>

#include "character/character.h"
#include "controller/phase_weights.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"

namespace kw {
namespace {

// the middle of the two feet on the floor
Vec3 support_centre(const GlobalPose& g) {
  return horizontal(0.5 * (g.positions[kFootL] + g.positions[kFootR]));
}

// the pose to track this frame: `pose` with both stance rules on both legs
Pose balanced_target(const Pose& pose, const GlobalPose& want, const GlobalPose& sim,
                     const Theta& theta, const StandingOptions& o, const Vec3& drift,
                     const Vec3& velocity) {
  Pose target = pose;
  // rule 6: the feet tilt toward the drift and the velocity, so the ankles push the CM back
  const Quat tilt = exp_rotation(theta.stance_vel * tilt_axis(velocity)) *
                    exp_rotation(theta.stance_pos * tilt_axis(drift));
  for (const Leg& leg : {kLeftLeg, kRightLeg}) {
    // rule 2: the thigh (at hip_weight 1) stays where it is under the upright pelvis, so the
    // hip servoes the pelvis
    set_world_orientation(
        target, leg.thigh, want.orientations[kPelvis],
        want.orientations[leg.thigh].slerp(o.hip_weight, sim.orientations[leg.thigh]));
    set_world_orientation(
        target, leg.foot,
        sim.orientations[leg.shin].slerp(o.shin_blend, want.orientations[leg.shin]),
        tilt * want.orientations[leg.foot]);
  }
  return target;
}

}  // namespace

Pose standing_pose(const Skeleton& skeleton) {
  Pose p = Pose::rest(skeleton, Vec3(0, 0, standing_pelvis_height(skeleton)));
  p.root_position.z() -= lowest_foot_point(skeleton, forward_kinematics(skeleton, p));
  return p;
}

StandingResult run_standing(const Skeleton& skeleton, const mjModel* model, const Pose& pose,
                            const Theta& theta, const StandingOptions& o) {
  Simulation sim(skeleton, model);
  sim.reset(pose);
  HybridDynamics dynamics(sim, o.hybrid);
  const GlobalPose want = forward_kinematics(skeleton, pose);
  const int chest = sim.body_map().body[kChest];
  const double dt = 1.0 / kPoseRateHz;
  const int substeps = static_cast<int>(std::lround(dt / model->opt.timestep));
  const Vec3 cm0 = horizontal(sim.center_of_mass());
  // the goal is the pose's own CM over its own feet
  const Vec3 offset0 = cm0 - support_centre(want);
  Vec3 cm_prev = cm0, velocity = Vec3::Zero();
  Eigen::VectorXd qacc(model->nv);
  StandingResult r;
  const int frames = static_cast<int>(std::lround(o.seconds * kPoseRateHz));
  for (int f = 0; f < frames; ++f) {
    const GlobalPose g = forward_kinematics(skeleton, sim.pose());
    const Vec3 cm = horizontal(sim.center_of_mass());
    if (f > 0) velocity = (cm - cm_prev) / dt;
    cm_prev = cm;
    const Vec3 drift = cm - support_centre(g) - offset0;
    const TrackingTarget target =
        static_tracking_target(balanced_target(pose, want, g, theta, o, drift, velocity));
    for (int s = 0; s < substeps; ++s) {
      mjData* d = sim.data();
      const Vec3 push = o.push.force_at(d->time);
      for (int i = 0; i < 3; ++i) d->xfrc_applied[6 * chest + i] = push[i];
      desired_accelerations(sim, target, o.gains, qacc);
      r.torque_limit_hits += dynamics.step(sim, qacc).torque_limit_hits;
      r.peak_torque_nm = std::max(r.peak_torque_nm, dynamics.torques().cwiseAbs().maxCoeff());
    }
    r.seconds = sim.time();
    const Vec3 now = horizontal(sim.center_of_mass());
    r.max_cm_drift_m = std::max(r.max_cm_drift_m, (now - cm0).norm());
    r.final_cm_drift_m = (now - cm0).norm();
    r.final_cm_speed_mps = ((now - cm) / dt).norm();
    const FallCheck fall = check_fall(sim, o.fall);
    if (fall.fell) {
      r.fell = true;
      r.fall_time_s = sim.time();
      r.fall_reason = fall.text;
      break;
    }
  }
  return r;
}

}  // namespace kw
