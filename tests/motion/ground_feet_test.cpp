#include "motion/ground_feet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "character/character.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "motion/foot_contact.h"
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

// How far one side of the sole stands above the other (heel pair and toe pair), m: 0 for a
// foot level across its width.
double roll_height(const Pose& p, int foot) {
  const auto c = box_corners(character(), forward_kinematics(character(), p), foot);
  return std::max(std::abs(c[0].z() - c[2].z()), std::abs(c[1].z() - c[3].z()));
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

// A foot rolled onto its edge about its long axis (a captured inversion) is levelled: the long
// axis keeps its direction (yaw and pitch), the sole is level across its width.
TEST(GroundFeet, LevelsAFootRolledOntoItsEdge) {
  const double flat = flat_foot_ankle_height(character());
  Pose p = Pose::rest(character(), {0, 0, 0});
  p.root_position.z() = flat - forward_kinematics(character(), p).positions[kFootL].z();
  p.rotations[kShinR] = hinge_rotation(character()[kShinR].hinge_axis, 0.8);  // a swing foot
  const Quat turned = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())) *           // toe out
                      Quat(Eigen::AngleAxisd(0.2, Vec3::UnitY())) *           // toe down
                      Quat(Eigen::AngleAxisd(0.35, Vec3::UnitX()));           // rolled 20 degrees
  const GlobalPose g = forward_kinematics(character(), p);
  p.rotations[kFootR] = g.orientations[kShinR].conjugate() * turned;
  ASSERT_GT(roll_height(p, kFootR), 0.02);
  const Vec3 axis = forward_kinematics(character(), p).orientations[kFootR] * Vec3::UnitX();
  Motion m;
  m.fps = 30;
  m.frames.assign(10, p);
  ground_feet(character(), m);
  const GlobalPose after = forward_kinematics(character(), m.frames[5]);
  EXPECT_LT(roll_height(m.frames[5], kFootR), 1e-9);
  EXPECT_LT((after.orientations[kFootR] * Vec3::UnitX() - axis).norm(), 1e-9);
  EXPECT_NEAR(sole(m.frames[5], kFootL).heel, 0.0, 1e-6);  // the other foot still stands
}

// The CMU walk: its flat stance feet hovered 2.5-3.5 cm above the floor where the 10th
// percentile of the lowest sole point (the sunken toe corners of its push-offs) put it.
TEST(GroundFeet, CmuWalksFlatStanceFeetStandOnTheFloor) {
  const std::string path = test::shared_data("mocap/cmu_02_01_walk.bvh");
  KW_REQUIRE_FILE(path);
  const Motion m = load_motion_bvh(character(), path);
  EXPECT_LT(worst_flat_stance(m), 0.006);
  EXPECT_GT(lowest_corner(m), -0.006);
  // and level across their width: retargeted as captured, one side stood ~4 cm above the other
  double worst_roll = 0.0;
  for (const Pose& p : m.frames)
    for (int foot : {kFootL, kFootR}) worst_roll = std::max(worst_roll, roll_height(p, foot));
  EXPECT_LT(worst_roll, 1e-6);
}

// The lowest sole corner of each foot in mid-swing (phase 0.4-0.6 of a swing between two
// contacts), over the clip.
double lowest_mid_swing(const Motion& m) {
  const FootContacts c = detect_foot_contacts(character(), m);
  double z = 1e9;
  for (int side = 0; side < 2; ++side)
    for (const auto& [a, b] : swings_between_contacts(side == 0 ? c.left : c.right))
      for (int k = a; k < b; ++k) {
        const double s = (k - a + 0.5) / (b - a);
        if (s >= 0.4 && s <= 0.6)
          z = std::min(z, sole(m.frames[k], side == 0 ? kFootL : kFootR).lowest());
      }
  return z;
}

// The CMU walk's rigid toe end dipped to the floor in mid-swing (turned back onto it, 0 mm);
// a person's toes clear it by 1.3 cm there (Winter 1992), and now the box's toe end does.
TEST(GroundFeet, CmuWalksSwingFeetClearTheFloorAsAPersonsToesDo) {
  const std::string path = test::shared_data("mocap/cmu_02_01_walk.bvh");
  KW_REQUIRE_FILE(path);
  const Motion m = load_motion_bvh(character(), path);
  EXPECT_GT(lowest_mid_swing(m), 0.009);
}

// A swing that clears the floor already is left as it is: the synthesised walk's swing feet
// pass 2.6 cm up, and grounding turns none of them.
TEST(GroundFeet, LeavesASwingThatClearsTheFloorAlone) {
  const Motion before = synthesize_base_walk(character(), plausible_gait());
  ASSERT_GT(lowest_mid_swing(before), 0.02);
  Motion after = before;
  ground_feet(character(), after);
  for (int f = 0; f < before.size(); ++f)
    for (int foot : {kFootL, kFootR})
      EXPECT_NEAR(sole(after.frames[f], foot).toe - sole(after.frames[f], foot).heel,
                  sole(before.frames[f], foot).toe - sole(before.frames[f], foot).heel, 1e-6)
          << f;
}

}  // namespace
}  // namespace kw
