#include "performer/person_pose.h"

#include <cmath>

namespace kw {
namespace {

Vec3 orthogonal_part(const Vec3& v, const Vec3& axis) {
  return v - v.dot(axis) * axis;
}

}  // namespace

Quat segment_orientation(const Vec3& a, const Vec3& A, const Vec3& b, const Vec3& B) {
  const Vec3 A1 = A.normalized();
  const Vec3 B1 = orthogonal_part(B, A1);
  if (B1.norm() < 1e-6 * std::max(1.0, B.norm())) return Quat::FromTwoVectors(a, A1);
  Mat3 rest, now;
  const Vec3 b1 = orthogonal_part(b, a.normalized()).normalized();
  rest << a.normalized(), b1, a.normalized().cross(b1);
  now << A1, B1.normalized(), A1.cross(B1.normalized());
  return Quat(Mat3(now * rest.transpose())).normalized();
}

PersonPose person_pose(const PersonFrame& f, const Calibration& c) {
  PersonPose p;
  // the legs' entries too: they are never set, but copied and checked for finiteness
  p.orientation.fill(Quat::Identity());
  for (int j = 0; j < kJointCount; ++j) p.joints[j] = c.to_world(f.positions[j]);
  auto at = [&](Joint j) { return p.joints[static_cast<int>(j)]; };
  p.upper_body_tracked = f.body_present;
  for (Joint j : {Joint::kSpineBase, Joint::kSpineMid, Joint::kSpineShoulder, Joint::kNeck,
                  Joint::kShoulderLeft, Joint::kElbowLeft, Joint::kWristLeft, Joint::kShoulderRight,
                  Joint::kElbowRight, Joint::kWristRight, Joint::kHipLeft, Joint::kHipRight})
    if (f.state(j) == TrackingState::kNotTracked) p.upper_body_tracked = false;
  p.pelvis_height = at(Joint::kSpineBase).z();

  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  const Vec3 hips = at(Joint::kHipLeft) - at(Joint::kHipRight);
  const Vec3 shoulders = at(Joint::kShoulderLeft) - at(Joint::kShoulderRight);
  // trunk: the spine gives the long axis, the hip and shoulder lines the twist
  p.orientation[kPelvis] =
      segment_orientation(y, hips, z, at(Joint::kSpineMid) - at(Joint::kSpineBase));
  p.orientation[kAbdomen] =
      segment_orientation(z, at(Joint::kSpineMid) - at(Joint::kSpineBase), y, hips + shoulders);
  p.orientation[kChest] =
      segment_orientation(z, at(Joint::kSpineShoulder) - at(Joint::kSpineMid), y, shoulders);
  p.orientation[kHead] = segment_orientation(z, at(Joint::kHead) - at(Joint::kNeck), y, shoulders);
  // arms: the upper arm hangs along -z in the rest pose and the elbow bends the forearm toward
  // its +x, so the forearm's direction fixes the upper arm's twist; a straight arm borrows the
  // chest's forward axis
  const Vec3 chest_forward = p.orientation[kChest] * x;
  for (auto [upper, fore, shoulder, elbow, wrist] :
       {std::tuple{kUpperArmL, kForearmL, Joint::kShoulderLeft, Joint::kElbowLeft,
                   Joint::kWristLeft},
        std::tuple{kUpperArmR, kForearmR, Joint::kShoulderRight, Joint::kElbowRight,
                   Joint::kWristRight}}) {
    const Vec3 arm = (at(elbow) - at(shoulder)).normalized();
    const Vec3 forearm = (at(wrist) - at(elbow)).normalized();
    const Vec3 bend = orthogonal_part(forearm, arm) + 0.2 * orthogonal_part(chest_forward, arm);
    p.orientation[upper] = segment_orientation(-z, arm, x, bend);
    p.orientation[fore] = segment_orientation(-z, forearm, x, bend);
  }
  return p;
}

}  // namespace kw
