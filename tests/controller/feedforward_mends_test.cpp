// The feed-forward mends (controller/walking_controller.h, FeedforwardMends; docs/walking.md):
// each test shows the defect with the legacy settings and its absence with the mend.
#include <gtest/gtest.h>

#include <cmath>

#include "character/character.h"
#include "controller/phase_weights.h"
#include "controller/test_walk.h"
#include "controller/walking_controller.h"
#include "kinematics/forward_kinematics.h"

namespace kw {
namespace {

constexpr double kDt = 1.0 / 30.0;

using testing::character;
using testing::walk;

ControllerSettings legacy() {
  return {};
}

// log(a⁻¹ b) in a's frame
Vec3 rotation_between(const Quat& a, const Quat& b) {
  const Eigen::AngleAxisd aa((a.conjugate() * b).normalized());
  const double angle = aa.angle() > kPi ? aa.angle() - 2.0 * kPi : aa.angle();
  return angle * aa.axis();
}

// central-difference rate and acceleration of body b through three poses (as sim/joint_tracking)
Vec3 rate(const Pose& prev, const Pose& cur, const Pose& next, int b) {
  return (rotation_between(prev.rotations[b], cur.rotations[b]) +
          rotation_between(cur.rotations[b], next.rotations[b])) /
         (2.0 * kDt);
}
Vec3 acceleration(const Pose& prev, const Pose& cur, const Pose& next, int b) {
  return (rotation_between(cur.rotations[b], next.rotations[b]) -
          rotation_between(prev.rotations[b], cur.rotations[b])) /
         (kDt * kDt);
}

// the simulation exactly on the reference at frame k, moving with `velocity`
SimulatedFrame on_reference(int k, const Vec3& velocity) {
  SimulatedFrame s;
  s.pose = walk()->frame(k);
  s.global = forward_kinematics(character(), s.pose);
  s.root_velocity = horizontal(velocity);
  return s;
}

// the largest over internal bodies of |ω̇ fed forward at frame 0 − the reference's ω̇ at frame 1|
double first_frame_acceleration_gap(const ControllerSettings& settings) {
  WalkingController c(character(), walk(), settings);
  c.reset(0);
  c.update(on_reference(0, Vec3::Zero()), baseline_theta());
  const Feedforward& ff = c.feedforward();
  double gap = 0.0;
  for (int b = 1; b < character().size(); ++b) {
    const Vec3 at_0 = acceleration(ff.prev, ff.cur, ff.next, b);
    const Vec3 at_1 = acceleration(walk()->frame(0), walk()->frame(1), walk()->frame(2), b);
    gap = std::max(gap, (at_0 - at_1).norm());
  }
  return gap;
}

TEST(FeedforwardMends, FirstFrameHasNoSpuriousAcceleration) {
  // legacy: prev = cur at frame 0, so ω̇ = log(q0⁻¹ q1) / Δt², tens of rad/s² that the motion
  // does not have
  EXPECT_GT(first_frame_acceleration_gap(legacy()), 30.0);
  ControllerSettings s;
  s.mends.first_frame_rates = true;
  // mended: the quadratic through frames 0..2 has frame 1's acceleration
  EXPECT_LT(first_frame_acceleration_gap(s), 1e-6);
}

TEST(FeedforwardMends, FirstFrameRateIsNotHalved) {
  // the swing shin's rate at frame 0 against the rates at frames 1 and 2 extrapolated back
  ControllerSettings mended;
  mended.mends.first_frame_rates = true;
  const int b = kShinR;
  const Vec3 expected = 2.0 * rate(walk()->frame(0), walk()->frame(1), walk()->frame(2), b) -
                        rate(walk()->frame(1), walk()->frame(2), walk()->frame(3), b);
  ASSERT_GT(expected.norm(), 0.5);  // the leg is moving at the start
  for (const bool mend : {false, true}) {
    WalkingController c(character(), walk(), mend ? mended : legacy());
    c.reset(0);
    c.update(on_reference(0, Vec3::Zero()), baseline_theta());
    const Feedforward& ff = c.feedforward();
    const double error = (rate(ff.prev, ff.cur, ff.next, b) - expected).norm() / expected.norm();
    if (mend)
      EXPECT_LT(error, 0.2);
    else
      EXPECT_GT(error, 0.3);  // about half the rate
  }
}

TEST(FeedforwardMends, FirstFrameReferenceVelocityIsTheFrameRate) {
  // a body moving exactly with the reference (second-order rate at frame 0) has no velocity error
  const Vec3 p0 = walk()->frame(0).root_position, p1 = walk()->frame(1).root_position,
             p2 = walk()->frame(2).root_position;
  const Vec3 at_0 = (-3.0 * p0 + 4.0 * p1 - p2) / (2.0 * kDt);
  const Vec3 extrapolated_last_frame = (3.0 * p1 - 2.0 * p0 - p2) / kDt;  // p0 − p(−1)
  ControllerSettings s;
  s.mends.first_frame_rates = true;
  WalkingController c(character(), walk(), s);
  c.reset(0);
  c.update(on_reference(0, extrapolated_last_frame), baseline_theta());
  EXPECT_LT(c.status().velocity_error.norm(), 1e-6);
  EXPECT_GT(at_0.norm(), 0.5);
}

// a stance that has just begun: the right swing ends at touchdown late in the step
WalkingController just_touched_down(const ControllerSettings& settings) {
  int k = 40;
  while (walk()->step_at(k).type != StepType::kRightSwing) ++k;
  const Step s = walk()->step_at(k);
  WalkingController c(character(), walk(), settings);
  const int late = s.start + static_cast<int>(0.8 * s.length());
  c.reset(late);
  const Vec3 v = (walk()->frame(late).root_position - walk()->frame(late - 1).root_position) / kDt;
  SimulatedFrame sim = on_reference(late, v);
  c.update(sim, baseline_theta());
  sim.foot_contact = {true, true};
  c.update(sim, baseline_theta());
  EXPECT_EQ(c.status().step, StepType::kLeftSwing);  // the right foot now stands
  EXPECT_LT(c.status().phase, 0.05);
  return c;
}

TEST(FeedforwardMends, StanceFootFeedForwardFollowsRuleOne) {
  // rule 1 aims the new stance foot at where the simulated foot is (g(0) = 0): feeding forward
  // the reference flattening the foot drives it past flat into the floor
  EXPECT_EQ(just_touched_down(legacy()).feedforward().weight[kFootR], 1.0);
  ControllerSettings s;
  s.mends.stance_foot_weight = true;
  const WalkingController c = just_touched_down(s);
  EXPECT_NEAR(c.feedforward().weight[kFootR], phase_g(c.status().phase), 1e-12);
  EXPECT_LT(c.feedforward().weight[kFootR], 0.05);
  EXPECT_EQ(c.feedforward().weight[kFootL], 1.0);  // the swing foot follows the reference
}

// a right swing whose foot never lands, extended by two frames
WalkingController extended_twice(const ControllerSettings& settings, Vec3* extension_velocity) {
  int k = 40;
  while (walk()->step_at(k).type != StepType::kRightSwing) ++k;
  const Step s = walk()->step_at(k);
  const Pose last = walk()->frame(s.end - 1), before = walk()->frame(s.end - 2);
  *extension_velocity = horizontal(last.root_position - before.root_position) / kDt;
  WalkingController c(character(), walk(), settings);
  c.reset(s.end - 1);
  const SimulatedFrame sim = on_reference(s.end - 1, *extension_velocity);
  for (int i = 0; i < 3; ++i) c.update(sim, baseline_theta());
  EXPECT_EQ(c.status().extended_frames, 2);
  return c;
}

// the largest joint acceleration fed forward
double largest_acceleration(const Feedforward& ff) {
  double a = 0.0;
  for (int b = 1; b < character().size(); ++b)
    a = std::max(a, acceleration(ff.prev, ff.cur, ff.next, b).norm());
  return a;
}

TEST(FeedforwardMends, ExtensionFeedsItsOwnContinuation) {
  Vec3 v;
  // legacy: the frame counter is frozen on the next step's first (loading) frame
  const WalkingController old = extended_twice(legacy(), &v);
  EXPECT_GT(largest_acceleration(old.feedforward()), 20.0);
  ControllerSettings s;
  s.mends.extension_rates = true;
  const WalkingController c = extended_twice(s, &v);
  // constant joint rates, the stance leg held
  EXPECT_LT(largest_acceleration(c.feedforward()), 1e-6);
  for (int b : {kThighL, kShinL, kFootL})
    EXPECT_LT(rate(c.feedforward().prev, c.feedforward().cur, c.feedforward().next, b).norm(),
              1e-9);
}

TEST(FeedforwardMends, ExtensionReferenceVelocityIsOneFramesDisplacement) {
  Vec3 v;
  // legacy: after n extended frames v_d is n frames' displacement over one frame's time
  const WalkingController old = extended_twice(legacy(), &v);
  EXPECT_GT(old.status().velocity_error.norm(), 0.5 * v.norm());
  ControllerSettings s;
  s.mends.extension_rates = true;
  const WalkingController c = extended_twice(s, &v);
  EXPECT_LT(c.status().velocity_error.norm(), 0.05 * v.norm());
}

// extension_velocity: extension_rates' v_d without its feed-forward (docs/walking.md, "The
// extension's two mends")
TEST(FeedforwardMends, ExtensionVelocityMendsTheReferenceVelocityAlone) {
  Vec3 v;
  ControllerSettings s;
  s.mends.extension_velocity = true;
  const WalkingController c = extended_twice(s, &v);
  EXPECT_LT(c.status().velocity_error.norm(), 0.05 * v.norm());
  // the feed-forward stays the legacy one, the next step's loading frame
  EXPECT_GT(largest_acceleration(c.feedforward()), 20.0);
  // and v_d's predecessor is the extension's previous frame, one frame's travel back
  const Vec3 travel =
      horizontal(c.reference_pose().root_position - c.previous_pose().root_position);
  EXPECT_NEAR(travel.norm() / kDt, v.norm(), 1e-9);
}

// A live edit (a person's still arm, a knee bend) is fed forward as it is tracked: the rates
// are the edited motion's, not the walk's arm swing (docs/design.md §9)
TEST(FeedforwardMends, TheLiveEditIsFedForwardInEveryBranch) {
  int k = 40;
  while (walk()->step_at(k).type != StepType::kRightSwing) ++k;
  k = (walk()->step_at(k).start + walk()->step_at(k).end) / 2;
  for (bool mended : {false, true}) {
    ControllerSettings s;
    s.mends.extension_rates = mended;
    WalkingController c(character(), walk(), s);
    c.reset(k);
    c.update(testing::on_reference(k), baseline_theta());
    // the walk swings its arms
    const Feedforward& walked = c.feedforward();
    EXPECT_GT(rate(walked.prev, walked.cur, walked.next, kUpperArmL).norm(), 0.1) << mended;
    c.set_reference_edit([](Pose& p) {
      p.rotations[kUpperArmL] = Quat::Identity();
      p.root_position.z() -= 0.1;
    });
    c.update(testing::on_reference(k + 1), baseline_theta());
    const Feedforward& ff = c.feedforward();
    EXPECT_LT(rate(ff.prev, ff.cur, ff.next, kUpperArmL).norm(), 1e-9) << mended;
    EXPECT_NEAR(ff.cur.root_position.z(), walk()->frame(k + 1).root_position.z() - 0.1, 1e-12)
        << mended;
  }
}

TEST(FeedforwardMends, ExtensionVelocityHasItsName) {
  FeedforwardMends m;
  ASSERT_TRUE(set_mend("extension_velocity", m));
  EXPECT_EQ(names_of(m), std::vector<std::string>{"extension_velocity"});
  EXPECT_TRUE(FeedforwardMends::all().extension_velocity);
}

}  // namespace
}  // namespace kw
