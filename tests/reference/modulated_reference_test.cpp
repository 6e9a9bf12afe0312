#include "reference/modulated_reference.h"

#include <gtest/gtest.h>

#include "character/character.h"
#include "kinematics/forward_kinematics.h"
#include "reference/base_walk.h"
#include "reference/reference_summary.h"

namespace kw {
namespace {

const Skeleton& character() {
  static const Skeleton sk = make_character();
  return sk;
}

class GridCorner : public ::testing::TestWithParam<ModulationParams> {};

// Every frame at the grid's corners (docs/design.md §7): upper-body CM within 5 mm of the request,
// feet within 1 cm of where they were, pelvis lowered by |P_y|.
TEST_P(GridCorner, ReachesTheRequestedOffsetOnEveryFrame) {
  const ModulationParams P = GetParam();
  const Motion base = synthesize_base_walk(character());
  const ModulationResult r = modulate_reference(character(), base, P);
  ASSERT_EQ(r.motion.size(), base.size());
  for (int f = 0; f < base.size(); ++f) {
    const Eigen::Vector2d d =
        upper_body_com_offset(character(), r.motion.frames[f], base.frames[f]);
    ASSERT_NEAR(d.x(), P.x, 0.005) << "frame " << f;
    ASSERT_NEAR(d.y(), P.z, 0.005) << "frame " << f;
    const GlobalPose a = forward_kinematics(character(), r.motion.frames[f]);
    const GlobalPose b = forward_kinematics(character(), base.frames[f]);
    for (int foot : {kFootL, kFootR}) {
      ASSERT_LT((a.positions[foot] - b.positions[foot]).norm(), 0.01) << "frame " << f;
      ASSERT_LT(a.orientations[foot].angularDistance(b.orientations[foot]), 1e-6);
    }
    ASSERT_NEAR(r.motion.frames[f].root_position.z() - base.frames[f].root_position.z(),
                -std::abs(P.y), 1e-12);
  }
  const ReferenceSummary s = summarize_reference(character(), r.motion, &base);
  EXPECT_NEAR(s.upper_body_com_offset_m.x(), P.x, 0.002);
  EXPECT_NEAR(s.upper_body_com_offset_m.y(), P.z, 0.002);
  EXPECT_NEAR(s.pelvis_offset_m, P.y, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Corners, GridCorner,
    ::testing::Values(ModulationParams{0.2, -0.2, 0.2}, ModulationParams{0.2, -0.2, -0.2},
                      ModulationParams{0.2, 0.0, 0.2}, ModulationParams{0.0, -0.2, -0.2},
                      ModulationParams{0.2, 0.0, -0.2}, ModulationParams{0.0, 0.0, 0.2}));

TEST(ModulatedReference, ZeroIsTheBaseWalk) {
  const Motion base = synthesize_base_walk(character());
  const ModulationResult r = modulate_reference(character(), base, {});
  for (int f = 0; f < base.size(); f += 7) {
    const GlobalPose a = forward_kinematics(character(), r.motion.frames[f]);
    const GlobalPose b = forward_kinematics(character(), base.frames[f]);
    for (int i = 0; i < character().size(); ++i)
      EXPECT_LT((a.positions[i] - b.positions[i]).norm(), 1e-3);
  }
}

}  // namespace
}  // namespace kw
