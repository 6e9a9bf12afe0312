#include "controller/walking_controller.h"

#include <cmath>

#include <gtest/gtest.h>

#include "character/character.h"
#include "controller/phase_weights.h"
#include "controller/test_walk.h"
#include "core/error.h"
#include "kinematics/forward_kinematics.h"

namespace kw {
namespace {

using testing::character;
using testing::on_reference;
using testing::walk;

// mid-swing frame of a right-swing step (the left foot stands)
int mid_right_swing() {
  for (int k = 40;; ++k)
    if (walk()->step_at(k).type == StepType::kRightSwing) {
      const Step s = walk()->step_at(k);
      return (s.start + s.end) / 2;
    }
}

GlobalPose target_after(const SimulatedFrame& sim, int frame,
                        const Theta& theta = baseline_theta()) {
  WalkingController c(character(), walk());
  c.reset(frame);
  return forward_kinematics(character(), c.update(sim, theta));
}

TEST(WalkingController, OnTheReferenceTheSwingHipFollowsIt) {
  const int k = mid_right_swing();
  WalkingController c(character(), walk());
  c.reset(k);
  Theta no_mid_lift = baseline_theta();  // rule 4's mid-swing lift would bend the swing leg
  no_mid_lift.swing_mid_lift = 0.0;
  const Pose& t = c.update(on_reference(k), no_mid_lift);
  EXPECT_EQ(c.status().step, StepType::kRightSwing);
  EXPECT_LT(c.status().velocity_error.norm(), 1e-9);
  EXPECT_LT(c.status().position_error.norm(), 1e-9);
  // no balance correction: the swing thigh keeps the reference's local rotation
  EXPECT_LT(t.rotations[kThighR].angularDistance(walk()->frame(k).rotations[kThighR]), 1e-6);
}

TEST(WalkingController, FasterBodyPlacesTheSwingFootFurtherForward) {
  const int k = mid_right_swing();
  const GlobalPose nominal = target_after(on_reference(k), k);
  SimulatedFrame fast = on_reference(k);
  fast.root_velocity.x() += 0.5;
  const GlobalPose t = target_after(fast, k);
  // ankle relative to the hip, forward
  const double x0 = nominal.positions[kFootR].x() - nominal.positions[kThighR].x();
  const double x1 = t.positions[kFootR].x() - t.positions[kThighR].x();
  EXPECT_GT(x1, x0 + 0.005);
}

TEST(WalkingController, BodyAheadOfTheStanceFootPlacesTheSwingFootFurtherForward) {
  const int k = mid_right_swing();
  // the rule's direction, with a gain large enough to see (the baseline's is small)
  Theta theta = baseline_theta();
  theta.swing_pos_sag_faster = 0.2;
  const GlobalPose nominal = target_after(on_reference(k), k, theta);
  SimulatedFrame ahead = on_reference(k);
  ahead.pose.root_position.x() += 0.1;  // the body 10 cm ahead of where it should be
  ahead.global = forward_kinematics(character(), ahead.pose);
  ahead.global.positions[kFootL] = on_reference(k).global.positions[kFootL];
  const GlobalPose t = target_after(ahead, k, theta);
  EXPECT_GT(t.positions[kFootR].x() - t.positions[kThighR].x(),
            nominal.positions[kFootR].x() - nominal.positions[kThighR].x() + 0.001);
}

TEST(WalkingController, BodyDriftingLeftPlacesTheSwingFootFurtherLeft) {
  const int k = mid_right_swing();
  const GlobalPose nominal = target_after(on_reference(k), k);
  SimulatedFrame drift = on_reference(k);
  drift.root_velocity.y() += 0.3;
  const GlobalPose t = target_after(drift, k);
  EXPECT_GT(t.positions[kFootR].y() - t.positions[kThighR].y(),
            nominal.positions[kFootR].y() - nominal.positions[kThighR].y() + 0.005);
}

// early_coronal_placement: early in the swing the sideways correction is √h(t), not h(t), of the
// full one (h(0.25) = 0.156: 2.5 times as much); at the swing's end both ask for about the same
TEST(WalkingController, EarlyCoronalPlacementAsksForTheSidewaysStepSooner) {
  const Step s = walk()->step_at(mid_right_swing());
  const auto sideways = [&](bool early, double phase) {
    const int k = s.start + static_cast<int>(std::lround(phase * s.length()));
    ControllerSettings settings;
    settings.early_coronal_placement = early;
    const auto foot_y = [&](const SimulatedFrame& sim) {
      WalkingController c(character(), walk(), settings);
      c.reset(k);
      const GlobalPose t = forward_kinematics(character(), c.update(sim, baseline_theta()));
      return t.positions[kFootR].y() - t.positions[kThighR].y();
    };
    SimulatedFrame drift = on_reference(k);
    drift.root_velocity.y() += 0.3;
    return std::pair{foot_y(drift) - foot_y(on_reference(k)),
                     phase_h(double(k - s.start) / s.length())};
  };
  const auto [plain, h] = sideways(false, 0.25);
  const auto [early, h_again] = sideways(true, 0.25);
  ASSERT_GT(plain, 0.001);  // to the left, toward the drift
  EXPECT_NEAR(early / plain, std::sqrt(1.0 / h), 0.1 * std::sqrt(1.0 / h));
  // the step's last frame: h near 1, the two nearly the same
  const double last = (s.length() - 1.0) / s.length();
  const double late = sideways(false, last).first;
  EXPECT_GT(late, plain * 3.0);
  EXPECT_NEAR(sideways(true, last).first, late, 0.03 * late);
}

TEST(WalkingController, LowSwingFootIsLifted) {
  const int k = mid_right_swing();
  Theta no_mid_lift = baseline_theta();
  no_mid_lift.swing_mid_lift = 0.0;
  no_mid_lift.swing_height_pos = 0.5;  // c5 of the 2010 setting: a lift the test can see
  const GlobalPose nominal = target_after(on_reference(k), k, no_mid_lift);
  SimulatedFrame low = on_reference(k);
  low.global.positions[kFootR].z() -= 0.05;  // the simulated swing ankle 5 cm below the reference
  const GlobalPose t = target_after(low, k, no_mid_lift);
  const double lift = (t.positions[kFootR].z() - t.positions[kPelvis].z()) -
                      (nominal.positions[kFootR].z() - nominal.positions[kPelvis].z());
  EXPECT_GT(lift, 0.01);
}

// swing_lift_airborne: rule 4's lift waits for the swing foot to leave the floor (a captured
// walk's swing step begins in double support); in the air it lifts as before
TEST(WalkingController, SwingLiftWaitsForTheSwingFootToLeaveTheFloor) {
  const int k = mid_right_swing();
  Theta lift = baseline_theta();
  lift.swing_mid_lift = 0.05;
  const auto swing_ankle_below_pelvis = [&](bool airborne_only, bool on_floor) {
    ControllerSettings settings;
    settings.swing_lift_airborne = airborne_only;
    WalkingController c(character(), walk(), settings);
    c.reset(k);
    SimulatedFrame sim = on_reference(k);
    sim.foot_contact = {true, on_floor};
    const GlobalPose t = forward_kinematics(character(), c.update(sim, lift));
    return t.positions[kPelvis].z() - t.positions[kFootR].z();
  };
  Theta none = lift;
  none.swing_mid_lift = 0.0;
  WalkingController plain(character(), walk());
  plain.reset(k);
  const GlobalPose p = forward_kinematics(character(), plain.update(on_reference(k), none));
  const double unlifted = p.positions[kPelvis].z() - p.positions[kFootR].z();
  EXPECT_LT(swing_ankle_below_pelvis(false, true), unlifted - 0.04);  // the 2010 rule: lifted
  EXPECT_LT(swing_ankle_below_pelvis(true, false), unlifted - 0.04);  // in the air: lifted
  EXPECT_NEAR(swing_ankle_below_pelvis(true, true), unlifted, 1e-9);  // on the floor: not
}

TEST(WalkingController, FasterBodyTipsTheStanceFootToesDown) {
  const int k = mid_right_swing();
  const GlobalPose nominal = target_after(on_reference(k), k);
  SimulatedFrame fast = on_reference(k);
  fast.root_velocity.x() += 0.5;
  const GlobalPose t = target_after(fast, k);
  // toes down: the sole's forward axis points lower
  EXPECT_LT((t.orientations[kFootL] * kForward).z(),
            (nominal.orientations[kFootL] * kForward).z() - 1e-3);
}

TEST(WalkingController, EarlyTouchdownEndsTheStepAndAdvancesTiming) {
  const Step s = walk()->step_at(mid_right_swing());
  WalkingController c(character(), walk());
  const int late = s.start + static_cast<int>(0.8 * s.length());
  c.reset(late);
  SimulatedFrame sim = on_reference(late);
  c.update(sim, baseline_theta());
  sim.foot_contact = {true, true};
  c.update(sim, baseline_theta());
  EXPECT_EQ(c.status().step, StepType::kLeftSwing);
  EXPECT_GT(c.status().timing_offset, 0);
}

TEST(WalkingController, NoTouchdownExtendsTheStep) {
  const Step s = walk()->step_at(mid_right_swing());
  WalkingController c(character(), walk());
  c.reset(s.end - 1);
  const SimulatedFrame sim = on_reference(s.end - 1);  // contacts false: the foot never lands
  c.update(sim, baseline_theta());
  c.update(sim, baseline_theta());
  c.update(sim, baseline_theta());
  EXPECT_EQ(c.status().step, StepType::kRightSwing);
  EXPECT_EQ(c.status().extended_frames, 2);
  // the extended reference keeps moving forward
  EXPECT_GT(c.reference_pose().root_position.x(), walk()->frame(s.end - 1).root_position.x());
}

TEST(Theta, RoundTripsThroughJsonAndRejectsUnknownFields) {
  Theta t = baseline_theta();
  t.swing_pos_sag = 1.7;
  const json_fields::Where where{"t.json", "theta"};
  EXPECT_EQ(theta_from_json(to_json(t), where).swing_pos_sag, 1.7);
  EXPECT_THROW(theta_from_json(nlohmann::json{{"K_bogus", 1.0}}, where), InputError);
  EXPECT_THROW(theta_from_json(nlohmann::json{{"c5", "x"}}, where), InputError);
  // gains left out keep the baseline's, unless every gain is asked for
  EXPECT_EQ(theta_from_json(nlohmann::json{{"c5", 0.5}}, where).stance_pos, t.stance_pos);
  EXPECT_THROW(theta_from_json(nlohmann::json{{"c5", 0.5}}, where, true), InputError);
}

}  // namespace
}  // namespace kw
