#include "reference/base_walk.h"

#include <gtest/gtest.h>

#include "character/character.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "motion/foot_contact.h"
#include "motion/retarget.h"
#include "reference/reference_summary.h"
#include "support/test_data.h"

namespace kw {
namespace {

const Skeleton& character() {
  static const Skeleton sk = make_character();
  return sk;
}

const Motion& walk() {
  static const Motion m = synthesize_base_walk(character());
  return m;
}

TEST(BaseWalk, MeasuresLikeANormalHumanWalk) {
  const ReferenceSummary s = summarize_reference(character(), walk());
  EXPECT_GE(s.speed_mps, 1.0);
  EXPECT_LE(s.speed_mps, 1.4);
  EXPECT_GE(s.cadence_spm, 95.0);
  EXPECT_LE(s.cadence_spm, 120.0);
  EXPECT_LE(s.foot_slide_m, 0.02);
  // knee: swing peak 60-65 deg, loading response 15-20 deg (docs/design.md §4), with a few
  // degrees' slack
  EXPECT_GE(s.knee_flexion_max_deg, 55.0);
  EXPECT_LE(s.knee_flexion_max_deg, 70.0);
  EXPECT_GE(s.knee_flexion_stance_max_deg, 10.0);
  EXPECT_LE(s.knee_flexion_stance_max_deg, 28.0);
}

TEST(BaseWalk, StepsAlternateEveryHalfCycle) {
  const ReferenceSummary s = summarize_reference(character(), walk());
  const GaitDef gait;
  int swings = 0;
  for (size_t i = 0; i < s.steps.size(); ++i) {
    if (s.steps[i].type == StepType::kStop) continue;
    ++swings;
    // the clip cuts the first and last step
    if (i > 0 && i + 1 < s.steps.size())
      EXPECT_EQ(s.steps[i].length(), gait.cycle_frames / 2) << "step " << i;
    if (i > 0) EXPECT_NE(s.steps[i].type, s.steps[i - 1].type);
  }
  EXPECT_EQ(swings, 2 * gait.cycles);
}

TEST(BaseWalk, StanceFeetFlatAndSwingFeetClearTheFloor) {
  const Skeleton& sk = character();
  const FootContacts c = detect_foot_contacts(sk, walk());
  const double flat = flat_foot_ankle_height(sk);
  double min_swing_clearance = 1e9;
  for (int f = 0; f < walk().size(); ++f) {
    const GlobalPose g = forward_kinematics(sk, walk().frames[f]);
    for (int side = 0; side < 2; ++side) {
      const int foot = side == 0 ? kFootL : kFootR;
      double lowest = 1e9;
      for (const Vec3& c : box_corners(sk, g, foot)) lowest = std::min(lowest, c.z());
      EXPECT_GT(lowest, -1e-3) << "frame " << f << " foot " << side << " below the floor";
      const bool stance = side == 0 ? c.left[f] : c.right[f];
      if (!stance)
        min_swing_clearance = std::min(min_swing_clearance, g.positions[foot].z() - flat);
      if (stance && g.positions[foot].z() < flat + 1e-6) {
        // flat: the sole's normal is the world up
        EXPECT_NEAR((g.orientations[foot] * kUp).z(), 1.0, 1e-6) << "frame " << f;
      }
    }
  }
  EXPECT_GT(min_swing_clearance, 0.0);
}

// The pinned walk is the base walk before the plausible one, kept as data/base_walk_surging.bvh
// (the shipped tables were optimised on it).
TEST(BaseWalk, ShippedFileIsTheSynthesisedWalk) {
  const std::string path = test::project_data("base_walk_surging.bvh");
  ASSERT_TRUE(test::exists(path))
      << "data/base_walk_surging.bvh must be committed (kinectwalker base-walk --surging)";
  const Motion shipped = load_motion_bvh(character(), path);
  ASSERT_EQ(shipped.size(), walk().size());
  for (int f = 0; f < walk().size(); ++f) {
    const GlobalPose a = forward_kinematics(character(), walk().frames[f]);
    const GlobalPose b = forward_kinematics(character(), shipped.frames[f]);
    for (int i = 0; i < character().size(); ++i)
      ASSERT_LT((a.positions[i] - b.positions[i]).norm(), 1e-9)
          << "data/base_walk_surging.bvh is stale: rerun ./kw base-walk --surging";
  }
}

// The centre-of-mass walk (RootPath::kCentreOfMass, data/base_walk.bvh): its floor
// forces are tested in tests/dynamics/plausible_base_walk_test.cpp; here its kinematics.
const Motion& plausible_walk() {
  static const Motion m = synthesize_base_walk(character(), plausible_gait());
  return m;
}

TEST(PlausibleBaseWalk, MeasuresLikeANormalHumanWalk) {
  const ReferenceSummary s = summarize_reference(character(), plausible_walk());
  EXPECT_GE(s.speed_mps, 1.2);
  EXPECT_LE(s.speed_mps, 1.4);
  EXPECT_GE(s.cadence_spm, 105.0);
  EXPECT_LE(s.cadence_spm, 120.0);
  EXPECT_LE(s.foot_slide_m, 0.005);
  EXPECT_GE(s.knee_flexion_max_deg, 55.0);
  EXPECT_LE(s.knee_flexion_max_deg, 70.0);
  EXPECT_GE(s.knee_flexion_stance_max_deg, 10.0);
  EXPECT_LE(s.knee_flexion_stance_max_deg, 28.0);
  // the swing foot clears the floor by 2.5 cm in mid-swing (issue 16); the pinned walk: ~4 mm
  EXPECT_GE(s.swing_clearance_min_m, 0.025);
  EXPECT_LT(swing_clearance(character(), walk()), 0.025);
}

TEST(PlausibleBaseWalk, NoFootGoesBelowTheFloor) {
  const Skeleton& sk = character();
  for (int f = 0; f < plausible_walk().size(); ++f) {
    const GlobalPose g = forward_kinematics(sk, plausible_walk().frames[f]);
    for (int foot : {kFootL, kFootR})
      for (const Vec3& c : box_corners(sk, g, foot)) EXPECT_GT(c.z(), -1e-3) << "frame " << f;
  }
}

TEST(PlausibleBaseWalk, ShippedFileIsTheSynthesisedWalk) {
  const std::string path = test::project_data("base_walk.bvh");
  ASSERT_TRUE(test::exists(path))
      << "data/base_walk.bvh must be committed (kinectwalker base-walk)";
  const Motion shipped = load_motion_bvh(character(), path);
  ASSERT_EQ(shipped.size(), plausible_walk().size());
  for (int f = 0; f < plausible_walk().size(); ++f) {
    const GlobalPose a = forward_kinematics(character(), plausible_walk().frames[f]);
    const GlobalPose b = forward_kinematics(character(), shipped.frames[f]);
    for (int i = 0; i < character().size(); ++i)
      ASSERT_LT((a.positions[i] - b.positions[i]).norm(), 1e-9)
          << "data/base_walk.bvh is stale: rerun ./kw base-walk";
  }
}

}  // namespace
}  // namespace kw
