#include "reference/reference_motion.h"

#include <gtest/gtest.h>

#include "character/character.h"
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

// the largest per-frame jump of any joint over frames [0, n) of an endless reference
double worst_joint_jump(const ReferenceMotion& r, int n) {
  double worst = 0.0;
  GlobalPose prev = forward_kinematics(character(), r.frame(0));
  for (int k = 1; k < n; ++k) {
    const GlobalPose g = forward_kinematics(character(), r.frame(k));
    for (int b = 0; b < character().size(); ++b)
      worst = std::max(worst, (g.positions[b] - prev.positions[b]).norm());
    prev = g;
  }
  return worst;
}

TEST(ReferenceMotion, BaseWalkIsEndlessAndSeamless) {
  const ReferenceMotion r(character(), synthesize_base_walk(character()));
  // a joint moves at most ~5 m/s in a walk: 0.17 m per 30 Hz frame
  EXPECT_LT(worst_joint_jump(r, 3000), 0.17);
  // keeps walking forward at the same pace
  const double speed = (r.frame(3000).root_position.x() - r.frame(0).root_position.x()) / 100.0;
  EXPECT_GT(speed, 1.0);
  EXPECT_LT(speed, 1.4);
}

TEST(ReferenceMotion, StepsAlternateBeyondTheClip) {
  const ReferenceMotion r(character(), synthesize_base_walk(character()));
  const auto steps = r.steps_until(2000);
  ASSERT_GT(steps.size(), 100u);
  for (size_t i = 1; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i].start, steps[i - 1].end);
    EXPECT_NE(steps[i].type, steps[i - 1].type);
    EXPECT_NE(steps[i].type, StepType::kStop);
  }
  EXPECT_TRUE(steps.back().start <= 2000 && 2000 < steps.back().end);
}

TEST(ReferenceMotion, MirroredStartsOnTheOtherFoot) {
  const ReferenceMotion r(character(), synthesize_base_walk(character()));
  const ReferenceMotion m = r.mirrored(character());
  EXPECT_EQ(m.step_at(0).type, mirrored(r.step_at(0).type));
  EXPECT_EQ(m.step_at(500).type, mirrored(r.step_at(500).type));
  const Pose a = r.frame(700), b = m.frame(700);
  EXPECT_NEAR(a.root_position.x(), b.root_position.x(), 1e-12);
  EXPECT_NEAR(a.root_position.y(), -b.root_position.y(), 1e-12);
}

TEST(ReferenceMotion, CmuWalkCyclesItsSteadySteps) {
  const std::string path = test::shared_data("mocap/cmu_02_01_walk.bvh");
  KW_REQUIRE_FILE(path);
  const ReferenceMotion r(character(), load_motion_bvh(character(), path));
  EXPECT_GT(r.cycle_length(), 20);
  EXPECT_GT(r.cycle_displacement().x(), 0.8);
  // seams join within a fast joint's frame-to-frame motion
  EXPECT_LT(worst_joint_jump(r, 1000), 0.25);
}

// the bodies' rotation angles between two poses, summed
double pose_gap(const Pose& a, const Pose& b) {
  double gap = 0.0;
  for (std::size_t j = 0; j < a.rotations.size(); ++j)
    gap += a.rotations[j].angularDistance(b.rotations[j]);
  return gap;
}

TEST(ReferenceMotion, SynthesisedWalkCyclesItsLastPair) {
  const Motion walk = synthesize_base_walk(character());
  const ReferenceMotion r(character(), walk);
  const auto& steps = r.clip_steps();
  // the clip's last step is followed by none: the last complete pair ends where it starts
  EXPECT_EQ(r.cycle_start() + r.cycle_length(), steps.back().start);
}

TEST(ReferenceMotion, CycleAvoidsAPairThatEndsOffTheGait) {
  // a walk whose person turns the trunk over its last pair of steps: the wrap of
  // that pair would jump back from the bent pose, so an earlier pair repeats
  Motion walk = synthesize_base_walk(character());
  const ReferenceMotion plain(character(), walk);
  const int from = plain.cycle_start();
  for (int k = from; k < walk.size(); ++k) {
    const double s = double(k - from) / (walk.size() - from);
    walk.frames[k].rotations[kChest] =
        walk.frames[k].rotations[kChest] * Quat(Eigen::AngleAxisd(0.4 * s, Vec3::UnitZ()));
  }
  const ReferenceMotion r(character(), walk);
  EXPECT_LE(r.cycle_start() + r.cycle_length(), from);
  EXPECT_LT(pose_gap(walk.frames[r.cycle_start()], walk.frames[r.cycle_start() + r.cycle_length()]),
            0.01);
}

TEST(ReferenceMotion, CmuWalkCyclesThePairThatWrapsBest) {
  const std::string path = test::shared_data("mocap/cmu_02_01_walk.bvh");
  KW_REQUIRE_FILE(path);
  const ReferenceMotion r(character(), load_motion_bvh(character(), path));
  const auto& frames = r.motion().frames;
  const double chosen =
      pose_gap(frames[r.cycle_start()], frames[r.cycle_start() + r.cycle_length()]);
  const auto& steps = r.clip_steps();
  // every complete pair of swing steps (a third step follows it), left and right in either order
  for (std::size_t i = 0; i + 2 < steps.size(); ++i) {
    if (steps[i].type == StepType::kStop || steps[i + 1].type == StepType::kStop) continue;
    if (steps[i].type == steps[i + 1].type) continue;
    EXPECT_LE(chosen, pose_gap(frames[steps[i].start], frames[steps[i + 1].end]) + 1e-9) << i;
  }
  // the clip's last pair (the subject's last steps) is not the steadiest one
  EXPECT_LT(r.cycle_start() + r.cycle_length(), steps.back().start);
}

TEST(ReferenceMotion, TooShortToCycleIsAnError) {
  Motion m;
  for (int f = 0; f < 10; ++f) m.frames.push_back(Pose::rest(character(), Vec3(0, 0, 0.92)));
  EXPECT_THROW(ReferenceMotion(character(), m), std::invalid_argument);
}

}  // namespace
}  // namespace kw
