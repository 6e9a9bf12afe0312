#include "sim/joint_tracking.h"

#include <gtest/gtest.h>

#include <random>

#include "sim/sim_world.h"

namespace kw {
namespace {

using test::SimWorld;

Quat about(double angle, const Vec3& axis) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

Vec3 segment(const Eigen::VectorXd& v, int first) {
  return v.segment<3>(first);
}

TEST(JointTracking, AtARestingTargetNothingAccelerates) {
  SimWorld w;
  Simulation sim = w.simulation();
  const Pose pose = w.moving(0.9);
  sim.reset(pose);
  Eigen::VectorXd qacc;
  desired_accelerations(sim, static_tracking_target(pose), default_tracking_gains(), qacc);
  ASSERT_EQ(qacc.size(), w.m()->nv);
  EXPECT_LT(qacc.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(JointTracking, BallErrorIsInTheChildFrame) {
  SimWorld w;
  Simulation sim = w.simulation();
  Pose current = w.standing();
  current.rotations[kAbdomen] = about(0.9, Vec3(1, 2, 3));
  sim.reset(current);
  // the target differs by a rotation about `axis` of the current child frame
  const Vec3 axis = Vec3(0.3, -1, 0.2).normalized();
  Pose target = current;
  target.rotations[kAbdomen] = current.rotations[kAbdomen] * about(0.2, axis);
  TrackingGains gains;
  gains.kt = 25;
  Eigen::VectorXd qacc;
  desired_accelerations(sim, static_tracking_target(target), gains, qacc);
  const int dof = sim.body_map().dof_adr[kAbdomen];
  EXPECT_LT((segment(qacc, dof) - 25 * 0.2 * axis).norm(), 1e-9);
  // the root is not servoed
  EXPECT_EQ(qacc.segment<6>(sim.body_map().dof_adr[kPelvis]).norm(), 0.0);
  // nor are joints already at their target
  EXPECT_EQ(segment(qacc, sim.body_map().dof_adr[kChest]).norm(), 0.0);
}

TEST(JointTracking, HingeErrorTakesTheShortWayRound) {
  SimWorld w;
  Simulation sim = w.simulation();
  const Vec3 axis = w.sk[kShinL].hinge_axis;
  Pose current = w.standing(), target = w.standing();
  current.rotations[kShinL] = hinge_rotation(axis, 0.5);
  target.rotations[kShinL] = hinge_rotation(axis, 0.7);
  current.rotations[kShinR] = hinge_rotation(axis, 3.1);
  target.rotations[kShinR] = hinge_rotation(axis, -3.1);
  sim.reset(current);
  const TrackingGains gains = TrackingGains::critically_damped(40);
  Eigen::VectorXd qacc;
  desired_accelerations(sim, static_tracking_target(target), gains, qacc);
  EXPECT_NEAR(qacc[sim.body_map().dof_adr[kShinL]], 40 * 0.2, 1e-9);
  EXPECT_NEAR(qacc[sim.body_map().dof_adr[kShinR]], 40 * (2 * kPi - 6.2), 1e-9);
}

TEST(JointTracking, TargetRatesAreRotatedIntoTheCurrentFrame) {
  SimWorld w;
  Simulation sim = w.simulation();
  const Pose p = w.standing();
  Pose current = p, target = p;
  current.rotations[kChest] = about(0.4, Vec3(0, 0, 1));
  const Quat offset = about(1.0, Vec3(1, 0, 0));  // target relative to current, child frame
  target.rotations[kChest] = current.rotations[kChest] * offset;

  TrackingTarget t = static_tracking_target(target);
  const Vec3 omega(0.5, -1.0, 2.0), alpha(3.0, 1.0, -2.0);  // target child frame
  t.angular_velocity[kChest] = omega;
  t.angular_acceleration[kChest] = alpha;

  // the simulated chest spins exactly as the target does, seen from its own frame
  sim.reset(current);
  const int dof = sim.body_map().dof_adr[kChest];
  const Vec3 omega_here = offset * omega;
  for (int k = 0; k < 3; ++k) sim.data()->qvel[dof + k] = omega_here[k];

  TrackingGains gains;
  gains.kt = 0;  // leave out the position error: damping and feed-forward only
  Eigen::VectorXd qacc;
  desired_accelerations(sim, t, gains, qacc);
  // no velocity error, so only the feed-forward term, in the current frame
  EXPECT_LT((segment(qacc, dof) - offset * alpha).norm(), 1e-9);
}

TEST(JointTracking, PerBodyScaleKeepsTheDampingRatio) {
  SimWorld w;
  Simulation sim = w.simulation();
  sim.reset(w.standing());
  const int dof = sim.body_map().dof_adr[kHead];
  sim.data()->qvel[dof] = 1.0;
  Pose target = w.standing();
  target.rotations[kHead] = about(0.1, Vec3::UnitY());
  TrackingGains gains = TrackingGains::critically_damped(30);
  EXPECT_DOUBLE_EQ(gains.dt, 2 * std::sqrt(30.0));
  EXPECT_NEAR(default_tracking_gains().dt, 2 * std::sqrt(default_tracking_gains().kt), 1e-12);
  gains.body_scale.assign(w.sk.size(), 1.0);
  gains.body_scale[kHead] = 4.0;
  Eigen::VectorXd qacc;
  desired_accelerations(sim, static_tracking_target(target), gains, qacc);
  EXPECT_NEAR(qacc[dof], -4 * 2 * std::sqrt(30.0) * 1.0 / 2, 1e-9);  // damping × √4
  EXPECT_NEAR(qacc[dof + 1], 4 * 30 * 0.1, 1e-9);                    // stiffness × 4
}

TEST(JointTracking, FiniteDifferencesRecoverBodyFrameRates) {
  SimWorld w;
  std::mt19937 rng(5);
  std::normal_distribution<double> n;
  // rotation about a fixed body-frame axis with constant angular acceleration:
  // q(t) = q0 · exp((ω0 t + α t² / 2) axis) has body-frame ω = (ω0 + α t) axis and ω̇ = α axis
  const Quat q0 = Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
  const Vec3 axis = Vec3(n(rng), n(rng), n(rng)).normalized();
  const double w0 = 1.3, alpha = -4.0, t = 0.4, dt = 1.0 / 30;
  const auto pose_at = [&](double time) {
    Pose p = w.standing();
    p.rotations[kChest] = q0 * about(w0 * time + 0.5 * alpha * time * time, axis);
    p.rotations[kShinL] =
        hinge_rotation(w.sk[kShinL].hinge_axis, 0.5 + w0 * time + 0.5 * alpha * time * time);
    return p;
  };
  const TrackingTarget target =
      make_tracking_target(w.sk, pose_at(t - dt), pose_at(t), pose_at(t + dt), dt);
  EXPECT_LT((target.angular_velocity[kChest] - (w0 + alpha * t) * axis).norm(), 1e-9);
  EXPECT_LT((target.angular_acceleration[kChest] - alpha * axis).norm(), 1e-7);
  const Vec3 knee = w.sk[kShinL].hinge_axis.normalized();
  EXPECT_LT((target.angular_velocity[kShinL] - (w0 + alpha * t) * knee).norm(), 1e-9);
  EXPECT_LT((target.angular_acceleration[kShinL] - alpha * knee).norm(), 1e-7);
  EXPECT_EQ(target.angular_velocity[kHead].norm(), 0.0);
  EXPECT_LT(target.pose.rotations[kChest].angularDistance(pose_at(t).rotations[kChest]), 1e-12);
}

// within a frame the target moves on: with its acceleration it reaches the next frame's pose at
// the frame's end at the rate there; with its rate alone it falls ½ ω̇ dt² short and keeps the
// frame's start rate (the 30 Hz sawtooth of docs/walking.md, "The target within a frame")
TEST(JointTracking, AQuadraticTargetReachesTheNextFrameAtItsEnd) {
  SimWorld w;
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  const double w0 = 2.0, alpha = 60.0, dt = 1.0 / 30;
  const auto pose_at = [&](double time) {
    Pose p = w.standing();
    p.rotations[kChest] = about(w0 * time + 0.5 * alpha * time * time, axis);
    return p;
  };
  const TrackingTarget frame =
      make_tracking_target(w.sk, pose_at(-dt), pose_at(0), pose_at(dt), dt);
  TrackingTarget at;
  advance_tracking_target(frame, dt, true, at);
  EXPECT_LT(at.pose.rotations[kChest].angularDistance(pose_at(dt).rotations[kChest]), 1e-9);
  EXPECT_LT((at.angular_velocity[kChest] - (w0 + alpha * dt) * axis).norm(), 1e-9);
  advance_tracking_target(frame, dt, false, at);
  EXPECT_NEAR(at.pose.rotations[kChest].angularDistance(pose_at(dt).rotations[kChest]),
              0.5 * alpha * dt * dt, 1e-9);
  EXPECT_LT((at.angular_velocity[kChest] - w0 * axis).norm(), 1e-9);
  // halfway: the quadratic target is where the motion is
  advance_tracking_target(frame, 0.5 * dt, true, at);
  EXPECT_LT(at.pose.rotations[kChest].angularDistance(pose_at(0.5 * dt).rotations[kChest]), 1e-9);
}

}  // namespace
}  // namespace kw
