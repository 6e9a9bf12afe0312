// Tests for standing before walking (rollout/standing.h): the stance rules hold the standing pose
// on the joint torques alone, the ankle rule acts against a push, and a push too hard is a fall.
#include "rollout/standing.h"

#include <gtest/gtest.h>

#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "sim/sim_world.h"

namespace kw {
namespace {

const test::SimWorld& world() {
  static const test::SimWorld w;
  return w;
}

StandingOptions stiff(double seconds) {
  StandingOptions o;
  o.seconds = seconds;
  o.gains = TrackingGains::critically_damped(400.0);
  return o;
}

TEST(Standing, ThePoseStandsOnTheFloor) {
  const Pose p = standing_pose(world().sk);
  EXPECT_NEAR(lowest_foot_point(world().sk, forward_kinematics(world().sk, p)), 0.0, 1e-12);
}

// nothing but the joint torques and the floor: the body stays where it stood, at small torques
TEST(Standing, HoldsStillOnItsOwnTorques) {
  const StandingResult r = run_standing(world().sk, world().model.get(), standing_pose(world().sk),
                                        baseline_theta(), stiff(3.0));
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_NEAR(r.seconds, 3.0, 1e-6);
  EXPECT_LT(r.max_cm_drift_m, 0.01);
  EXPECT_LT(r.final_cm_speed_mps, 0.01);
  EXPECT_LT(r.peak_torque_nm, 100.0);
  EXPECT_EQ(r.torque_limit_hits, 0);
}

// a 50 N × 0.2 s chest push moves the CM, and the stance rules bring it back under the feet;
// 350 N throws the body over (docs/walking.md, "Standing")
TEST(Standing, APushMovesTheBodyAndAHardOneIsAFall) {
  StandingOptions o = stiff(4.0);
  o.push = {50.0, 0.2, 1e9, 1.0, kForward};
  const StandingResult light =
      run_standing(world().sk, world().model.get(), standing_pose(world().sk), baseline_theta(), o);
  EXPECT_FALSE(light.fell) << light.fall_reason;
  EXPECT_GT(light.max_cm_drift_m, 0.003);  // a few millimetres
  EXPECT_LT(light.final_cm_speed_mps, 0.05);
  o.push.force_n = 350.0;
  const StandingResult hard =
      run_standing(world().sk, world().model.get(), standing_pose(world().sk), baseline_theta(), o);
  EXPECT_TRUE(hard.fell);
  EXPECT_GT(hard.fall_time_s, 1.0);
}

}  // namespace
}  // namespace kw
