// The research settings of the stance and extension rules (ControllerSettings: flat_stance_foot,
// stance_height_servo, extension_holds_swing_hip; docs/walking.md, "Loaded legs").
#include <gtest/gtest.h>

#include "character/character.h"
#include "controller/test_walk.h"
#include "controller/walking_controller.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/heading.h"

namespace kw {
namespace {

using testing::character;
using testing::on_reference;
using testing::walk;

// the angle between a foot's sole and the floor, rad
double sole_tilt(const Quat& foot) {
  return std::acos(std::clamp((foot * kUp).dot(kUp), -1.0, 1.0));
}

// a late frame of a right swing (the left foot stands)
int late_right_swing() {
  for (int k = 40;; ++k)
    if (walk()->step_at(k).type == StepType::kRightSwing) {
      const Step s = walk()->step_at(k);
      return s.start + (s.end - s.start) * 4 / 5;
    }
}

// the right-swing frame past g's ramp where the reference's stance (left) foot tilts most
int most_tilted_stance_frame() {
  int best = -1;
  double most = 0.0;
  for (int k = 1; k < walk()->cycle_start() + 2 * walk()->cycle_length(); ++k) {
    const Step s = walk()->step_at(k);
    if (s.type != StepType::kRightSwing || k < s.start + (s.end - s.start) / 4) continue;
    const double tilt =
        sole_tilt(forward_kinematics(character(), walk()->frame(k)).orientations[kFootL]);
    if (tilt > most) most = tilt, best = k;
  }
  return best;
}

GlobalPose target_with(const ControllerSettings& settings, const SimulatedFrame& sim, int frame) {
  WalkingController c(character(), walk(), settings);
  c.reset(frame);
  Theta quiet = baseline_theta();
  quiet.stance_vel = quiet.stance_pos = 0.0;  // rule 6 would tip the foot
  return forward_kinematics(character(), c.update(sim, quiet));
}

TEST(StanceSettings, FlatStanceFootAimsTheStanceFootLevel) {
  const int k = most_tilted_stance_frame();
  const SimulatedFrame sim = on_reference(k);
  // the reference's stance foot is tilted (heel off) late in stance; the step phase is past
  // g's ramp, so rule 1 aims at the reference's orientation, or the level one
  ASSERT_GT(sole_tilt(sim.global.orientations[kFootL]), 0.05)
      << "frame " << k << " step " << walk()->step_at(k).start << "-" << walk()->step_at(k).end;
  ControllerSettings flat;
  flat.flat_stance_foot = true;
  const GlobalPose legacy = target_with(ControllerSettings{}, sim, k);
  const GlobalPose level = target_with(flat, sim, k);
  EXPECT_GT(sole_tilt(legacy.orientations[kFootL]), 0.05);
  EXPECT_LT(sole_tilt(level.orientations[kFootL]), 1e-6);
  // the yaw stays the reference's
  EXPECT_NEAR(heading_angle(level.orientations[kFootL]), heading_angle(legacy.orientations[kFootL]),
              1e-6);
}

TEST(StanceSettings, StanceHeightServoGivesTheReferencesPelvisHeightOverTheAnkle) {
  // mid-stance: the stance knee bent enough to lengthen or shorten the leg
  const Step step = walk()->step_at(late_right_swing());
  const int k = (step.start + step.end) / 2;
  // the simulated pelvis pitched 0.08 rad back from the reference's: the reference's leg angles
  // under it stand the pelvis at another height above the stance ankle
  SimulatedFrame tilted = on_reference(k);
  tilted.pose.rotations[kPelvis] =
      Quat(Eigen::AngleAxisd(-0.08, kLeft)) * tilted.pose.rotations[kPelvis];
  tilted.global = forward_kinematics(character(), tilted.pose);
  ControllerSettings servo;
  servo.stance_height_servo = 1.0;
  const auto leg_height = [](const GlobalPose& g) {
    return g.positions[kPelvis].z() - g.positions[kFootL].z();
  };
  const double want = leg_height(forward_kinematics(character(), walk()->frame(k)));
  const GlobalPose without = target_with(ControllerSettings{}, tilted, k);
  const GlobalPose with = target_with(servo, tilted, k);
  // the reference's stance knee is nearly straight in mid-stance, so a tilted pelvis stands
  // lower and the servo can lengthen the leg only as far as the knee straightens
  EXPECT_LT(leg_height(without), want - 0.005);
  EXPECT_GT(leg_height(with), leg_height(without) + 0.002);
  EXPECT_LE(leg_height(with), want + 1e-6);
  // the stance foot keeps its orientation
  EXPECT_LT(with.orientations[kFootL].angularDistance(without.orientations[kFootL]), 1e-6);
}

TEST(StanceSettings, AnExtendedStepHoldsTheSwingHip) {
  const Step s = walk()->step_at(late_right_swing());
  const SimulatedFrame sim = on_reference(s.end - 1);  // no contact: the step is extended
  ControllerSettings hold;
  hold.extension_holds_swing_hip = true;
  WalkingController held(character(), walk(), hold), swinging(character(), walk());
  held.reset(s.end - 1);
  swinging.reset(s.end - 1);
  for (int i = 0; i < 4; ++i) {
    held.update(sim, baseline_theta());
    swinging.update(sim, baseline_theta());
  }
  ASSERT_EQ(held.status().extended_frames, 3);
  const Quat last = walk()->frame(s.end - 1).rotations[kThighR];
  EXPECT_LT(held.reference_pose().rotations[kThighR].angularDistance(last), 1e-9);
  EXPECT_GT(swinging.reference_pose().rotations[kThighR].angularDistance(last), 1e-3);
}

}  // namespace
}  // namespace kw
