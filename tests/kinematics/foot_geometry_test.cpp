#include "kinematics/foot_geometry.h"

#include <gtest/gtest.h>

#include "character/character.h"
#include "kinematics/forward_kinematics.h"

namespace kw {
namespace {

const Skeleton& character() {
  static const Skeleton sk = make_character();
  return sk;
}

// In the rest pose the sole is flat: heel and toe ends level, at the flat foot's height below
// the ankle; turned toe down about the ankle, the toe end sinks and the heel end rises.
TEST(FootGeometry, SoleHeightsAtTheHeelAndToeEnds) {
  Pose p = Pose::rest(character(), {0, 0, 1.0});
  const GlobalPose g = forward_kinematics(character(), p);
  const SoleHeights flat = sole_heights(character(), g, kFootL);
  EXPECT_NEAR(flat.heel, flat.toe, 1e-12);
  EXPECT_NEAR(flat.heel, g.positions[kFootL].z() - flat_foot_ankle_height(character()), 1e-12);
  EXPECT_NEAR(flat.lowest(), lowest_foot_point(character(), g), 1e-12);
  p.rotations[kFootL] = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY()));  // toe down
  const SoleHeights down = sole_heights(character(), forward_kinematics(character(), p), kFootL);
  EXPECT_LT(down.toe, flat.toe - 0.01);
  EXPECT_GT(down.heel, flat.heel);
  EXPECT_EQ(down.lowest(), down.toe);
}

}  // namespace
}  // namespace kw
