#include "kinematics/com_ik.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "kinematics/center_of_mass.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/heading.h"
#include "kinematics/test_poses.h"

namespace kw {
namespace {

// the grid's corner and edge offsets (docs/design.md §7), heading frame (forward, left), m
const Vec3 kOffsets[] = {{0.2, 0, 0},   {-0.2, 0, 0},    {0, 0.2, 0},    {0, -0.2, 0},
                         {0.2, 0.2, 0}, {-0.2, -0.2, 0}, {0.2, -0.2, 0}, {-0.2, 0.2, 0}};

struct Solve {
  ComIkResult result;
  Pose pose;
};

// solves for `offset` from `start` and checks what must hold for any solve
Solve solve_and_check(const Skeleton& sk, const Pose& start, const Vec3& offset) {
  const GlobalPose g0 = forward_kinematics(sk, start);
  const HeadingFrame h = heading_frame(g0.positions[kPelvis], g0.orientations[kPelvis]);
  const Vec3 target = upper_body_com(sk, g0) + h.rotation * offset;
  Solve s{{}, start};
  s.result = solve_upper_body_com_ik(sk, s.pose, target);
  const GlobalPose g = forward_kinematics(sk, s.pose);
  const Vec3 miss = horizontal(upper_body_com(sk, g) - target);
  EXPECT_NEAR(miss.norm(), s.result.error_m, 1e-12);
  // the lower body does not move at all: feet stay put exactly
  for (int b = 0; b < sk.size(); ++b) {
    if (sk[b].upper_body) continue;
    EXPECT_EQ(g.positions[b], g0.positions[b]) << sk[b].name;
    EXPECT_EQ(s.pose.rotations[b].coeffs(), start.rotations[b].coeffs()) << sk[b].name;
  }
  EXPECT_EQ(s.pose.root_position, start.root_position);
  return s;
}

TEST(ComIk, ReachesGridOffsetsFromRest) {
  const Skeleton sk = make_character();
  const Pose rest = Pose::rest(sk, Vec3(0.3, -0.1, 0.924));
  for (const Vec3& offset : kOffsets) {
    const Solve s = solve_and_check(sk, rest, offset);
    EXPECT_TRUE(s.result.converged) << offset.transpose() << " error " << s.result.error_m;
    EXPECT_LT(s.result.error_m, 1e-3);
    EXPECT_LT(s.result.iterations, 30) << offset.transpose();
    std::printf("  rest  offset (%5.2f, %5.2f): %2d iterations, error %.1e m\n", offset.x(),
                offset.y(), s.result.iterations, s.result.error_m);
  }
}

TEST(ComIk, ReachesGridOffsetsFromWalkingPoses) {
  const Skeleton sk = make_character();
  std::mt19937 rng(3);
  int worst = 0;
  for (int k = 0; k < 6; ++k) {
    const Pose start = testing::walking_like_pose(sk, rng);
    for (const Vec3& offset : kOffsets) {
      const Solve s = solve_and_check(sk, start, offset);
      EXPECT_TRUE(s.result.converged)
          << k << ": " << offset.transpose() << " error " << s.result.error_m;
      EXPECT_LT(s.result.iterations, 40);
      worst = std::max(worst, s.result.iterations);
    }
  }
  std::printf("  walking poses: at most %d iterations\n", worst);
}

TEST(ComIk, LeansWithoutTwistingOrFlipping) {
  const Skeleton sk = make_character();
  const Pose rest = Pose::rest(sk, Vec3(0, 0, 0.924));
  for (const Vec3& offset : kOffsets) {
    const Solve s = solve_and_check(sk, rest, offset);
    const GlobalPose g = forward_kinematics(sk, s.pose);
    // the chest leans toward the offset, by less than 90 deg, and barely turns about its axis
    const Vec3 up = g.orientations[kChest] * kUp;
    EXPECT_GT(horizontal(up).dot(offset), 0.0) << offset.transpose();
    EXPECT_GT(up.z(), std::cos(deg(75))) << offset.transpose();
    const Quat chest = g.orientations[kChest];
    const Quat swing = Quat::FromTwoVectors(kUp, up);
    const double twist = testing::rotation_distance(swing, chest);
    EXPECT_LT(twist, deg(10)) << offset.transpose();
    std::printf("  offset (%5.2f, %5.2f): chest lean %4.1f deg, twist %4.1f deg\n", offset.x(),
                offset.y(), to_deg(std::acos(up.z())), to_deg(twist));
  }
}

TEST(ComIk, KeepsJointLimitsAndLeavesOtherJoints) {
  const Skeleton sk = make_character();
  const ComIkOptions options = default_com_ik_options();
  std::mt19937 rng(4);
  for (int k = 0; k < 4; ++k) {
    const Pose start = testing::walking_like_pose(sk, rng);
    for (const Vec3& offset : kOffsets) {
      const Solve s = solve_and_check(sk, start, offset);
      for (const ComIkJoint& j : options.joints) {
        const double turned =
            testing::rotation_distance(s.pose.rotations[j.body], start.rotations[j.body]);
        EXPECT_LE(turned, j.max_angle + 1e-9) << sk[j.body].name;
      }
      // the elbows are not IK joints
      EXPECT_EQ(s.pose.rotations[kForearmL].coeffs(), start.rotations[kForearmL].coeffs());
      EXPECT_EQ(s.pose.rotations[kForearmR].coeffs(), start.rotations[kForearmR].coeffs());
    }
  }
}

TEST(ComIk, ArmsHangWhileTheTrunkLeans) {
  // a sagittal or lateral 0.2 m offset is the trunk's job; the arms stay near vertical
  const Skeleton sk = make_character();
  const Pose rest = Pose::rest(sk, Vec3(0, 0, 0.924));
  for (const Vec3& offset : {Vec3(0.2, 0, 0), Vec3(0, -0.2, 0)}) {
    const Solve s = solve_and_check(sk, rest, offset);
    const GlobalPose g = forward_kinematics(sk, s.pose);
    for (int arm : {kUpperArmL, kUpperArmR}) {
      const Vec3 down = g.orientations[arm] * -kUp;
      EXPECT_GT(-down.z(), std::cos(deg(15))) << sk[arm].name << " " << offset.transpose();
    }
    EXPECT_GT(to_deg(std::acos((g.orientations[kChest] * kUp).z())), 30.0);
  }
}

TEST(ComIk, DampedLeastSquaresStepAlsoConverges) {
  const Skeleton sk = make_character();
  ComIkOptions options;
  options.step = ComIkStep::kDampedLeastSquares;
  std::mt19937 rng(6);
  for (int k = 0; k < 3; ++k) {
    const Pose start = testing::walking_like_pose(sk, rng);
    const GlobalPose g0 = forward_kinematics(sk, start);
    const HeadingFrame h = heading_frame(g0.positions[kPelvis], g0.orientations[kPelvis]);
    for (const Vec3& offset : kOffsets) {
      Pose p = start;
      const ComIkResult r =
          solve_upper_body_com_ik(sk, p, upper_body_com(sk, g0) + h.rotation * offset, options);
      EXPECT_TRUE(r.converged) << offset.transpose() << " error " << r.error_m;
      EXPECT_LT(r.iterations, 40);
    }
  }
}

TEST(ComIk, NearbyPosesGiveNearbySolutions) {
  // the reference is edited frame by frame: the edit must not jump between similar frames,
  // also at the corner where the spine is at its limits and the arms reach
  const Skeleton sk = make_character();
  std::mt19937 rng(9);
  const Pose a = testing::walking_like_pose(sk, rng);
  Pose b = testing::walking_like_pose(sk, rng);
  b.rotations[kPelvis] = a.rotations[kPelvis];
  Pose previous;
  double worst = 0.0;
  for (int k = 0; k <= 100; ++k) {
    const Pose start = interpolate(a, b, k / 100.0);
    const Solve s = solve_and_check(sk, start, Vec3(0.2, 0.2, 0));
    EXPECT_TRUE(s.result.converged) << k;
    if (k > 0)
      for (int body : {kAbdomen, kChest, kHead, kUpperArmL, kUpperArmR})
        worst = std::max(
            worst, testing::rotation_distance(s.pose.rotations[body], previous.rotations[body]));
    previous = s.pose;
  }
  EXPECT_LT(worst, deg(2));
}

TEST(ComIk, ZeroOffsetIsAlreadySolved) {
  const Skeleton sk = make_character();
  std::mt19937 rng(5);
  const Pose start = testing::walking_like_pose(sk, rng);
  const Solve s = solve_and_check(sk, start, Vec3::Zero());
  EXPECT_TRUE(s.result.converged);
  EXPECT_EQ(s.result.iterations, 0);
  for (int b = 0; b < sk.size(); ++b)
    EXPECT_EQ(s.pose.rotations[b].coeffs(), start.rotations[b].coeffs());
}

TEST(ComIk, ReportsFailureForAnUnreachableTarget) {
  const Skeleton sk = make_character();
  const Pose rest = Pose::rest(sk, Vec3(0, 0, 0.924));
  const Solve s = solve_and_check(sk, rest, Vec3(1.5, 0, 0));
  EXPECT_FALSE(s.result.converged);
  EXPECT_GT(s.result.error_m, 0.5);
  EXPECT_LE(s.result.iterations, default_com_ik_options().max_iterations);
}

}  // namespace
}  // namespace kw
