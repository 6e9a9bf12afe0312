// Compliant legs on the floor (rollout/leg_compliance.h).
#include "rollout/leg_compliance.h"

#include <gtest/gtest.h>

#include "character/character.h"
#include "character/mjcf.h"
#include "core/error.h"
#include "sim/fall_detector.h"
#include "sim/mujoco_model.h"

namespace kw {
namespace {

struct World {
  Skeleton sk = make_character();
  ModelPtr model = load_model(make_mjcf(sk));
};

World& world() {
  static World w;
  return w;
}

// One physics step's knee inertias (left, right) of `c` with the character at `pose` at time t,
// `swing` the swinging leg; the step then applies zero torques
std::pair<double, double> knee_inertias(LegCompliance& c, Simulation& sim, const Pose& pose,
                                        double t, int swing) {
  sim.reset(pose);
  sim.data()->time = t;
  mj_forward(sim.model(), sim.data());
  const JointCompliance& j = c.before_step(sim, swing);
  c.after_step(Eigen::VectorXd::Zero(sim.model()->nv), sim.timestep());
  const BodyMap& map = sim.body_map();
  return {j.inertia[map.dof_adr[kShinL]], j.inertia[map.dof_adr[kShinR]]};
}

TEST(LegCompliance, ParsesTheCommandLineAndRefusesNonsense) {
  const LegComplianceSettings s = parse_leg_compliance("2,3,4");
  EXPECT_EQ(s.hip, 2.0);
  EXPECT_EQ(s.knee, 3.0);
  EXPECT_EQ(s.ankle, 4.0);
  EXPECT_EQ(s.torque_time_constant, 0.05);
  EXPECT_FALSE(s.swing_leg_only);
  const LegComplianceSettings t = parse_leg_compliance("1,1,1,0.2,swing");
  EXPECT_EQ(t.torque_time_constant, 0.2);
  EXPECT_TRUE(t.swing_leg_only);
  EXPECT_EQ(t.touchdown_s, 0.0);
  EXPECT_TRUE(t.enabled());
  const LegComplianceSettings u = parse_leg_compliance("0.5,0.5,0.5,swing:0.06");
  EXPECT_TRUE(u.swing_leg_only);
  EXPECT_EQ(u.torque_time_constant, 0.05);
  EXPECT_EQ(u.touchdown_s, 0.06);
  EXPECT_FALSE(LegComplianceSettings{}.enabled());
  EXPECT_EQ(u.before_touchdown_m, 0.0);
  const LegComplianceSettings v = parse_leg_compliance("0.5,0.5,0.5,0.05,swing,before:0.01");
  EXPECT_TRUE(v.swing_leg_only);
  EXPECT_EQ(v.before_touchdown_m, 0.01);
  EXPECT_EQ(parse_leg_compliance("1,1,1,before:0.02,swing:0.1").touchdown_s, 0.1);
  EXPECT_EQ(parse_leg_compliance("0.5,0.5,0.5,0.05,swing,stance-ankle-pitch:2").stance_ankle_pitch,
            2.0);
  EXPECT_EQ(v.stance_ankle_pitch, 0.0);
  // the stance ankle's pitch alone is a compliance too, not a silent no-op
  EXPECT_TRUE(parse_leg_compliance("0,0,0,swing,stance-ankle-pitch:2").enabled());
  for (const char* bad : {"",
                          "1,2",
                          "1,2,x",
                          "-1,2,3",
                          "1,2,3,0",
                          "1,2,3,20",
                          "1,2,3,4,5",
                          "1,2,3,swing:",
                          "1,2,3,swing:x",
                          "1,2,3,swing:2",
                          "1,2,3,swingy",
                          "1,2,3,swing:-0.1",
                          "1,2,3,before",
                          "1,2,3,before:",
                          "1,2,3,before:0.5",
                          "1,2,3,before:-0.01",
                          "1,2,3,beforex",
                          "before:0.01,1,2,3",
                          "1,2,3,swing,4",
                          "1,2,3,swing,stance-ankle-pitch",
                          "1,2,3,swing,stance-ankle-pitch:",
                          "1,2,3,swing,stance-ankle-pitch:-1",
                          "1,2,3,swing,stance-ankle-pitch:2e4",
                          "1,2,3,stance-ankle-pitch:1"})
    EXPECT_THROW(parse_leg_compliance(bad), InputError) << bad;
}

TEST(LegCompliance, OnlyTheLegsOnTheFloorAfterTheFirstStep) {
  Simulation sim(world().sk, world().model.get());
  // the soles 1 mm into the floor, so both feet touch
  Pose standing = Pose::rest(world().sk, Vec3(0, 0, standing_pelvis_height(world().sk) - 0.001));
  sim.reset(standing);
  mj_forward(sim.model(), sim.data());
  ASSERT_TRUE(sim.foot_contact(Side::kLeft).touching);
  LegComplianceSettings s;
  s.hip = 1.0;
  s.knee = 2.0;
  s.ankle = 3.0;
  LegCompliance c(sim, s);
  const BodyMap& map = sim.body_map();
  // no torque history yet: everything prescribed
  EXPECT_EQ(c.before_step(sim, -1).inertia.sum(), 0.0);
  const Eigen::VectorXd torques = Eigen::VectorXd::Constant(sim.model()->nv, 10.0);
  c.after_step(torques, sim.timestep());
  const JointCompliance& both = c.before_step(sim, -1);
  EXPECT_EQ(both.inertia[map.dof_adr[kShinL]], 2.0);
  EXPECT_EQ(both.inertia[map.dof_adr[kFootR] + 1], 3.0);
  EXPECT_EQ(both.inertia[map.dof_adr[kThighR] + 2], 1.0);
  EXPECT_EQ(both.inertia[map.dof_adr[kChest]], 0.0);
  EXPECT_EQ(both.inertia[map.dof_adr[kPelvis]], 0.0);
  // τ̄ starts at the first step's torque
  EXPECT_EQ(both.torque[map.dof_adr[kShinL]], 10.0);

  // the swing leg only: the right one swings
  s.swing_leg_only = true;
  LegCompliance swing(sim, s);
  swing.after_step(torques, sim.timestep());
  const JointCompliance& one = swing.before_step(sim, 1);
  EXPECT_EQ(one.inertia[map.dof_adr[kShinL]], 0.0);
  EXPECT_EQ(one.inertia[map.dof_adr[kShinR]], 2.0);

  // in the air: nothing compliant
  standing.root_position.z() += 0.2;
  sim.reset(standing);
  mj_forward(sim.model(), sim.data());
  EXPECT_EQ(c.before_step(sim, -1).inertia.sum(), 0.0);
}

// With a touchdown window the stance leg yields too, from its foot's touchdown for touchdown_s,
// then it is prescribed again; the swing leg stays compliant on the floor throughout
TEST(LegCompliance, TheStanceLegYieldsOnlyJustAfterItsTouchdown) {
  Simulation sim(world().sk, world().model.get());
  Pose standing = Pose::rest(world().sk, Vec3(0, 0, standing_pelvis_height(world().sk) - 0.001));
  Pose lifted = standing;
  lifted.root_position.z() += 0.2;
  LegComplianceSettings s;
  s.knee = 2.0;
  s.swing_leg_only = true;
  s.touchdown_s = 0.05;
  LegCompliance c(sim, s);
  // the right leg swings
  const auto knees = [&](double t, const Pose& pose) { return knee_inertias(c, sim, pose, t, 1); };
  knees(0.0, standing);  // the first step: no torque history, all prescribed
  // both feet on the floor since the start: no touchdown seen, the stance knee prescribed
  EXPECT_EQ(knees(0.1, standing), std::pair(0.0, 2.0));
  EXPECT_EQ(knees(0.2, lifted), std::pair(0.0, 0.0));
  // touchdown at 0.3 s: the stance knee yields for 50 ms
  EXPECT_EQ(knees(0.3, standing), std::pair(2.0, 2.0));
  EXPECT_EQ(knees(0.34, standing), std::pair(2.0, 2.0));
  EXPECT_EQ(knees(0.36, standing), std::pair(0.0, 2.0));
}

// before_touchdown_m: the swing leg yields already a little above the floor, so the heel
// strike's first contact step meets a compliant leg; higher up, or the stance leg, it does not
TEST(LegCompliance, TheSwingLegYieldsJustBeforeItsTouchdown) {
  Simulation sim(world().sk, world().model.get());
  const double stand = standing_pelvis_height(world().sk);
  LegComplianceSettings s;
  s.knee = 2.0;
  s.swing_leg_only = true;
  s.before_touchdown_m = 0.01;
  LegCompliance c(sim, s);
  const auto knees = [&](double lift, int swing) {
    return knee_inertias(c, sim, Pose::rest(world().sk, Vec3(0, 0, stand + lift)), 0.0, swing);
  };
  knees(0.0, 1);  // the first step: no torque history, all prescribed
  EXPECT_EQ(knees(0.005, 1), std::pair(0.0, 2.0));  // 5 mm up: the right leg, which swings
  EXPECT_EQ(knees(0.005, 0), std::pair(2.0, 0.0));
  EXPECT_EQ(knees(0.02, 1), std::pair(0.0, 0.0));  // 2 cm up: in the air
  s.before_touchdown_m = 0.0;
  LegCompliance off(sim, s);
  const Pose low = Pose::rest(world().sk, Vec3(0, 0, stand + 0.005));
  knee_inertias(off, sim, low, 0.0, 1);
  EXPECT_EQ(knee_inertias(off, sim, low, 0.0, 1), std::pair(0.0, 0.0));
}

// stance_ankle_pitch: the stance ankle's pitch yields while its foot is on the floor, its roll and
// yaw, hip and knee stay prescribed; the swing leg yields whole as before
TEST(LegCompliance, TheStanceAnklesPitchYieldsOnTheFloor) {
  Simulation sim(world().sk, world().model.get());
  const double stand = standing_pelvis_height(world().sk);
  LegComplianceSettings s;
  s.hip = s.knee = s.ankle = 1.0;
  s.swing_leg_only = true;
  s.stance_ankle_pitch = 0.5;
  LegCompliance c(sim, s);
  const BodyMap& map = sim.body_map();
  const auto at = [&](double lift) {
    sim.reset(Pose::rest(world().sk, Vec3(0, 0, stand + lift)));
    mj_forward(sim.model(), sim.data());
    const JointCompliance j = c.before_step(sim, 1);  // the right leg swings
    c.after_step(Eigen::VectorXd::Zero(sim.model()->nv), sim.timestep());
    return j;
  };
  at(-0.001);  // the first step: no torque history, all prescribed
  const JointCompliance down = at(-0.001);
  EXPECT_EQ(down.inertia[map.dof_adr[kFootL] + 1], 0.5);  // about the foot's lateral axis
  EXPECT_EQ(down.inertia[map.dof_adr[kFootL]], 0.0);
  EXPECT_EQ(down.inertia[map.dof_adr[kFootL] + 2], 0.0);
  EXPECT_EQ(down.inertia[map.dof_adr[kShinL]], 0.0);
  EXPECT_EQ(down.inertia[map.dof_adr[kThighL]], 0.0);
  EXPECT_EQ(down.inertia[map.dof_adr[kShinR]], 1.0);
  EXPECT_EQ(down.inertia[map.dof_adr[kFootR]], 1.0);
  // in the air the stance ankle is prescribed like the rest
  EXPECT_EQ(at(0.2).inertia.sum(), 0.0);
}

TEST(LegCompliance, TheSlowTorqueLowPassesTheAppliedOne) {
  Simulation sim(world().sk, world().model.get());
  LegComplianceSettings s;
  s.knee = 1.0;
  s.torque_time_constant = 0.1;
  LegCompliance c(sim, s);
  const int nv = sim.model()->nv;
  c.after_step(Eigen::VectorXd::Zero(nv), 0.01);
  // a step of 100 N m: after one time constant of 1 ms steps, 1 − (1 − 0.01)^100 ≈ 63 %
  for (int i = 0; i < 100; ++i) c.after_step(Eigen::VectorXd::Constant(nv, 100.0), 0.001);
  mj_forward(sim.model(), sim.data());
  const double tau = c.before_step(sim, -1).torque[0];
  EXPECT_NEAR(tau, 100.0 * (1.0 - std::pow(0.99, 100)), 1e-9);
}

}  // namespace
}  // namespace kw
