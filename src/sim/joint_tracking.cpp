#include "sim/joint_tracking.h"

#include <cassert>
#include <cmath>

namespace kw {
namespace {

// log(from⁻¹ to) in from's frame, the shortest way round (mju_subQuat: from · exp(v) = to)
Vec3 local_rotation_between(const Quat& from, const Quat& to) {
  const double a[4] = {to.w(), to.x(), to.y(), to.z()};
  const double b[4] = {from.w(), from.x(), from.y(), from.z()};
  double v[3];
  mju_subQuat(v, a, b);
  return {v[0], v[1], v[2]};
}

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

}  // namespace

TrackingGains TrackingGains::critically_damped(double kt) {
  TrackingGains g;
  g.kt = kt;
  g.dt = 2.0 * std::sqrt(kt);
  return g;
}

TrackingTarget make_tracking_target(const Skeleton& sk, const Pose& prev, const Pose& cur,
                                    const Pose& next, double dt) {
  TrackingTarget t;
  t.pose = cur;
  t.angular_velocity.resize(sk.size());
  t.angular_acceleration.resize(sk.size());
  for (int b = 0; b < sk.size(); ++b) {
    const Vec3 before = local_rotation_between(prev.rotations[b], cur.rotations[b]);
    const Vec3 after = local_rotation_between(cur.rotations[b], next.rotations[b]);
    t.angular_velocity[b] = (before + after) / (2.0 * dt);
    t.angular_acceleration[b] = (after - before) / (dt * dt);
  }
  return t;
}

void advance_tracking_target(const TrackingTarget& frame, double tau, bool quadratic,
                             TrackingTarget& at) {
  const size_t n = frame.pose.rotations.size();
  at.pose.root_position = frame.pose.root_position;
  at.pose.rotations.resize(n);
  at.angular_velocity.resize(n);
  at.angular_acceleration = frame.angular_acceleration;
  const double c = quadratic ? 1.0 : 0.0;
  for (size_t b = 0; b < n; ++b) {
    const Vec3& w = frame.angular_velocity[b];
    const Vec3& wdot = frame.angular_acceleration[b];
    at.angular_velocity[b] = w + c * tau * wdot;
    const Vec3 turn = (w + 0.5 * c * tau * wdot) * tau;
    const double a = turn.norm();
    at.pose.rotations[b] =
        a < 1e-12 ? frame.pose.rotations[b]
                  : Quat(frame.pose.rotations[b] * Quat(Eigen::AngleAxisd(a, turn / a)));
  }
}

TrackingTarget static_tracking_target(const Pose& pose) {
  TrackingTarget t;
  t.pose = pose;
  t.angular_velocity.assign(pose.rotations.size(), Vec3::Zero());
  t.angular_acceleration.assign(pose.rotations.size(), Vec3::Zero());
  return t;
}

void desired_accelerations(const Simulation& sim, const TrackingTarget& target,
                           const TrackingGains& gains, Eigen::VectorXd& qacc) {
  const Skeleton& sk = sim.skeleton();
  const BodyMap& map = sim.body_map();
  const mjData* d = sim.data();
  const int nv = sim.model()->nv;
  assert(static_cast<int>(target.pose.rotations.size()) == sk.size());
  assert(static_cast<int>(target.angular_velocity.size()) == sk.size());
  assert(static_cast<int>(target.angular_acceleration.size()) == sk.size());
  if (qacc.size() != nv) qacc.resize(nv);
  // the root is not servoed: its acceleration comes out of the hybrid dynamics (docs/design.md §6)
  qacc.setZero();

  for (int b = 1; b < sk.size(); ++b) {
    const Body& body = sk[b];
    const double scale = gains.body_scale.empty() ? 1.0 : gains.body_scale[b];
    const double kt = gains.kt * scale;
    const double kd = gains.dt * std::sqrt(scale);
    const double* q = d->qpos + map.qpos_adr[b];
    const double* w = d->qvel + map.dof_adr[b];
    double* out = qacc.data() + map.dof_adr[b];
    const Quat& q_target = target.pose.rotations[b];

    if (body.joint == JointType::kBall) {
      const Quat q_sim(q[0], q[1], q[2], q[3]);
      // error in the current child frame, which is qvel's (docs/design.md §6 pitfalls)
      const Vec3 err = local_rotation_between(q_sim, q_target);
      // target rates live in the target child frame: rotate them into the current one
      const Mat3 target_to_sim = (q_sim.conjugate() * q_target).normalized().toRotationMatrix();
      const Vec3 w_target = target_to_sim * target.angular_velocity[b];
      const Vec3 dw_target = target_to_sim * target.angular_acceleration[b];
      const Vec3 w_sim(w[0], w[1], w[2]);
      const Vec3 a = kt * err + kd * (w_target - w_sim) + dw_target;
      out[0] = a.x();
      out[1] = a.y();
      out[2] = a.z();
    } else if (body.joint == JointType::kHinge) {
      const Vec3 axis = body.hinge_axis.normalized();
      const double err = wrap_angle(hinge_angle(q_target, axis) - q[0]);
      const double rate = axis.dot(target.angular_velocity[b]);
      const double accel = axis.dot(target.angular_acceleration[b]);
      out[0] = kt * err + kd * (rate - w[0]) + accel;
    }
  }
}

}  // namespace kw
