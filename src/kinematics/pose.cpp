#include "kinematics/pose.h"

#include <cmath>

namespace kw {

Pose Pose::rest(const Skeleton& skeleton, const Vec3& root_position) {
  Pose p;
  p.root_position = root_position;
  p.rotations.assign(skeleton.size(), Quat::Identity());
  return p;
}

Quat hinge_rotation(const Vec3& axis, double angle) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

double hinge_angle(const Quat& q, const Vec3& axis) {
  // swing-twist decomposition: the twist about `axis` is (w, (v.a) a), normalised
  const Vec3 a = axis.normalized();
  double angle = 2.0 * std::atan2(q.vec().dot(a), q.w());
  // q and -q are the same rotation: wrap into (-pi, pi]
  if (angle > kPi) angle -= 2 * kPi;
  if (angle <= -kPi) angle += 2 * kPi;
  return angle;
}

void project_to_hinges(const Skeleton& skeleton, Pose& pose) {
  for (int b = 0; b < skeleton.size(); ++b) {
    if (skeleton[b].joint != JointType::kHinge) continue;
    const double angle = hinge_angle(pose.rotations[b], skeleton[b].hinge_axis);
    pose.rotations[b] = hinge_rotation(skeleton[b].hinge_axis, angle);
  }
}

Pose interpolate(const Pose& a, const Pose& b, double t) {
  Pose p;
  p.root_position = (1.0 - t) * a.root_position + t * b.root_position;
  p.rotations.resize(a.rotations.size());
  for (size_t i = 0; i < a.rotations.size(); ++i)
    p.rotations[i] = a.rotations[i].slerp(t, b.rotations[i]);
  return p;
}

namespace {

// log(from⁻¹ to) as a rotation vector in from's frame
Vec3 local_log(const Quat& from, const Quat& to) {
  const Eigen::AngleAxisd aa((from.conjugate() * to).normalized());
  const double angle = aa.angle() > kPi ? aa.angle() - 2.0 * kPi : aa.angle();
  return angle * aa.axis();
}

Quat local_exp(const Vec3& w) {
  const double a = w.norm();
  return a < 1e-12 ? Quat::Identity() : Quat(Eigen::AngleAxisd(a, w / a));
}

}  // namespace

Pose extrapolate_before(const Pose& p0, const Pose& p1, const Pose& p2) {
  Pose p;
  p.root_position = 3.0 * p0.root_position - 3.0 * p1.root_position + p2.root_position;
  p.rotations.resize(p0.rotations.size());
  for (size_t i = 0; i < p0.rotations.size(); ++i) {
    const Vec3 a = local_log(p0.rotations[i], p1.rotations[i]);
    const Vec3 b = local_log(p1.rotations[i], p2.rotations[i]);
    p.rotations[i] = (p0.rotations[i] * local_exp(-(2.0 * a - b))).normalized();
  }
  return p;
}

}  // namespace kw
