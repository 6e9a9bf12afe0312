#include "kinematics/pose.h"

#include <gtest/gtest.h>

#include "kinematics/test_poses.h"

namespace kw {
namespace {

using testing::rotation_distance;

TEST(Pose, RestIsAllIdentity) {
  const Skeleton sk = make_character();
  const Pose p = Pose::rest(sk, Vec3(1, 2, 3));
  EXPECT_EQ(p.root_position, Vec3(1, 2, 3));
  ASSERT_EQ(static_cast<int>(p.rotations.size()), sk.size());
  for (const Quat& q : p.rotations) EXPECT_EQ(q.coeffs(), Quat::Identity().coeffs());
}

TEST(Pose, HingeAngleRoundTrip) {
  for (const Vec3& axis : {Vec3(kLeft), Vec3(-kLeft), Vec3(0.3, 1.0, -0.2)}) {
    for (double a = -3.1; a <= 3.1; a += 0.1) {
      const Quat q = hinge_rotation(axis, a);
      EXPECT_NEAR(hinge_angle(q, axis), a, 1e-12);
      // the rotation is about the axis: it leaves the axis where it is
      EXPECT_LT((q * axis - axis).norm(), 1e-12);
    }
  }
}

TEST(Pose, HingeSignFollowsTheAxis) {
  // knee flexion (+y) swings the shin's lower end backward, elbow flexion (-y) forward
  const Vec3 down(0, 0, -1);
  EXPECT_LT((hinge_rotation(kLeft, deg(90)) * down - Vec3(-1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((hinge_rotation(-kLeft, deg(90)) * down - Vec3(1, 0, 0)).norm(), 1e-12);
}

TEST(Pose, ProjectToHingesKeepsTheTwistOnly) {
  const Skeleton sk = make_character();
  Pose p = Pose::rest(sk);
  // a knee rotation with an off-axis swing: the twist about +y survives
  const Quat knee = hinge_rotation(sk[kShinL].hinge_axis, deg(40));
  const Quat swing(Eigen::AngleAxisd(deg(15), kForward));
  p.rotations[kShinL] = swing * knee;
  const Quat ball = Quat(Eigen::AngleAxisd(deg(30), Vec3(1, 1, 0).normalized()));
  p.rotations[kThighL] = ball;
  project_to_hinges(sk, p);
  const double angle = hinge_angle(p.rotations[kShinL], sk[kShinL].hinge_axis);
  EXPECT_NEAR(angle, deg(40), deg(3));
  EXPECT_LT(rotation_distance(p.rotations[kShinL], hinge_rotation(sk[kShinL].hinge_axis, angle)),
            1e-12);
  // a pure hinge rotation is unchanged, ball joints are left alone
  EXPECT_LT(rotation_distance(p.rotations[kThighL], ball), 1e-15);
  Pose q = Pose::rest(sk);
  q.rotations[kShinR] = hinge_rotation(sk[kShinR].hinge_axis, deg(100));
  project_to_hinges(sk, q);
  EXPECT_NEAR(hinge_angle(q.rotations[kShinR], sk[kShinR].hinge_axis), deg(100), 1e-12);
}

TEST(Pose, InterpolateEndpointsAndMidpoint) {
  const Skeleton sk = make_character();
  std::mt19937 rng(51);
  const Pose a = testing::random_pose(sk, rng, kPi);
  const Pose b = testing::random_pose(sk, rng, kPi);
  const Pose p0 = interpolate(a, b, 0.0), p1 = interpolate(a, b, 1.0);
  EXPECT_LT((p0.root_position - a.root_position).norm(), 1e-15);
  EXPECT_LT((p1.root_position - b.root_position).norm(), 1e-15);
  for (int i = 0; i < sk.size(); ++i) {
    EXPECT_LT(rotation_distance(p0.rotations[i], a.rotations[i]), 1e-9);
    EXPECT_LT(rotation_distance(p1.rotations[i], b.rotations[i]), 1e-9);
  }
  const Pose mid = interpolate(a, b, 0.5);
  EXPECT_LT((mid.root_position - 0.5 * (a.root_position + b.root_position)).norm(), 1e-15);
  for (int i = 0; i < sk.size(); ++i) {
    // halfway along the shortest arc: equally far from both ends, half the full angle
    const double full = rotation_distance(a.rotations[i], b.rotations[i]);
    EXPECT_NEAR(rotation_distance(a.rotations[i], mid.rotations[i]), 0.5 * full, 1e-9);
    EXPECT_NEAR(rotation_distance(mid.rotations[i], b.rotations[i]), 0.5 * full, 1e-9);
  }
}

TEST(Pose, InterpolateHingesStaysOnTheAxis) {
  const Vec3 axis = kLeft;
  Pose a, b;
  a.rotations = {hinge_rotation(axis, deg(10))};
  b.rotations = {hinge_rotation(axis, deg(90))};
  const Pose m = interpolate(a, b, 0.25);
  EXPECT_NEAR(hinge_angle(m.rotations[0], axis), deg(30), 1e-12);
}

}  // namespace
}  // namespace kw

namespace kw {
namespace {

TEST(Pose, ExtrapolatesBeforeOnTheQuadratic) {
  // a root on a parabola and a joint turning at a constantly increasing rate about one axis
  const Vec3 axis = Vec3(1, 2, -0.5).normalized();
  const auto at = [&](double t) {
    Pose p;
    p.root_position = Vec3(1.0 + 0.5 * t + 0.25 * t * t, -t, 0.9 + 0.1 * t * t);
    p.rotations = {Quat::Identity(), Quat(Eigen::AngleAxisd(0.3 + 0.4 * t + 0.2 * t * t, axis))};
    return p;
  };
  const Pose before = extrapolate_before(at(0), at(1), at(2));
  const Pose expected = at(-1);
  EXPECT_LT((before.root_position - expected.root_position).norm(), 1e-12);
  EXPECT_LT(before.rotations[1].angularDistance(expected.rotations[1]), 1e-12);
  EXPECT_LT(before.rotations[0].angularDistance(Quat::Identity()), 1e-12);
}

}  // namespace
}  // namespace kw
