#include "motion/ground_feet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "character/character.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "motion/retarget.h"
#include "reference/base_walk.h"
#include "support/test_data.h"

namespace kw {
namespace {

const Skeleton& character() {
  static const Skeleton sk = make_character();
  return sk;
}

SoleHeights sole(const Pose& p, int foot) {
  return sole_heights(character(), forward_kinematics(character(), p), foot);
}

// The largest distance from the floor of a foot standing flat and still, over the clip.
double worst_flat_stance(const Motion& m) {
  double worst = 0.0;
  for (int f = 1; f + 1 < m.size(); ++f)
    for (int foot : {kFootL, kFootR}) {
      const SoleHeights s = sole(m.frames[f], foot);
      const Vec3 a = forward_kinematics(character(), m.frames[f - 1]).positions[foot];
      const Vec3 b = forward_kinematics(character(), m.frames[f + 1]).positions[foot];
      const double speed = (b - a).norm() * m.fps / 2;
      if (std::abs(s.heel - s.toe) <= 0.005 && speed < 0.2)
        worst = std::max(worst, std::abs(0.5 * (s.heel + s.toe)));
    }
  return worst;
}

double lowest_corner(const Motion& m) {
  double z = 1e9;
  for (const Pose& p : m.frames)
    z = std::min(z, lowest_foot_point(character(), forward_kinematics(character(), p)));
  return z;
}

// A capture whose floor rises 5 cm over the clip (and starts 2 cm up): the stance feet end up
// on z = 0 all along, not on a floor fitted once.
TEST(GroundFeet, FollowsAFloorThatRises) {
  Motion m = synthesize_base_walk(character(), plausible_gait());
  ASSERT_LT(worst_flat_stance(m), 0.001);  // the synthesised walk stands on its floor
  for (int f = 0; f < m.size(); ++f) m.frames[f].root_position.z() += 0.02 + 0.05 * f / m.size();
  ASSERT_GT(worst_flat_stance(m), 0.04);
  ground_feet(character(), m);
  EXPECT_LT(worst_flat_stance(m), 0.004);
  EXPECT_GT(lowest_corner(m), -0.004);
}

// A push-off on a foot without toes: the body 3 cm up on the right foot turned toe down through
// the floor, the left foot lifted. It is turned back about its ankle until its toe end is on the
// floor, and stays toe down; the frames before it, both feet flat, set the floor.
TEST(GroundFeet, TurnsAToeThroughTheFloorOntoIt) {
  const double flat = flat_foot_ankle_height(character());
  Pose standing = Pose::rest(character(), {0, 0, 0});
  standing.root_position.z() =
      flat - forward_kinematics(character(), standing).positions[kFootL].z();
  ASSERT_NEAR(sole(standing, kFootL).heel, 0.0, 1e-9);
  Pose push_off = standing;
  push_off.root_position.z() += 0.03;
  push_off.rotations[kShinL] = hinge_rotation(character()[kShinL].hinge_axis, 0.8);
  push_off.rotations[kFootR] = Quat(Eigen::AngleAxisd(0.5, Vec3::UnitY()));  // toe down
  ASSERT_LT(sole(push_off, kFootR).toe, -0.02);
  ASSERT_GT(sole(push_off, kFootL).heel, 0.02);
  Motion m;
  m.fps = 30;
  m.frames.assign(30, standing);
  m.frames.insert(m.frames.end(), 3, push_off);
  ground_feet(character(), m);
  EXPECT_NEAR(sole(m.frames[0], kFootL).heel, 0.0, 1e-6);
  for (int f = 30; f < 33; ++f) {
    EXPECT_NEAR(sole(m.frames[f], kFootR).toe, 0.0, 1e-4);
    EXPECT_GT(sole(m.frames[f], kFootR).heel, 0.01);
  }
}

// The CMU walk: its flat stance feet hovered 2.5-3.5 cm above the floor where the 10th
// percentile of the lowest sole point (the sunken toe corners of its push-offs) put it.
TEST(GroundFeet, CmuWalksFlatStanceFeetStandOnTheFloor) {
  const std::string path = test::shared_data("mocap/cmu_02_01_walk.bvh");
  KW_REQUIRE_FILE(path);
  const Motion m = load_motion_bvh(character(), path);
  EXPECT_LT(worst_flat_stance(m), 0.006);
  EXPECT_GT(lowest_corner(m), -0.006);
}

}  // namespace
}  // namespace kw
