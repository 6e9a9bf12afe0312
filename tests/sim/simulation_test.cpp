#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <thread>

#include "kinematics/center_of_mass.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "sim/hybrid_dynamics.h"
#include "sim/joint_tracking.h"
#include "sim/sim_world.h"

namespace kw {
namespace {

using test::SimWorld;

Vec3 vec3(const double* v) {
  return {v[0], v[1], v[2]};
}

Quat random_quat(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// random root placement and rotations, hinges inside their range
Pose random_pose(const Skeleton& sk, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Pose p = Pose::rest(sk, Vec3(u(rng) - 0.5, u(rng) - 0.5, 1.0 + u(rng)));
  for (int b = 0; b < sk.size(); ++b) {
    const Body& body = sk[b];
    if (body.joint == JointType::kHinge)
      p.rotations[b] =
          hinge_rotation(body.hinge_axis,
                         body.range_min + (0.1 + 0.8 * u(rng)) * (body.range_max - body.range_min));
    else
      p.rotations[b] = random_quat(rng);
  }
  return p;
}

// the pose reached from `pose` by moving at generalised velocity `qvel` for `s` seconds
Pose advance(const SimWorld& w, const BodyMap& map, const Pose& pose, const Eigen::VectorXd& qvel,
             double s) {
  std::vector<double> q(w.m()->nq, 0.0);
  pose_to_qpos(w.sk, map, pose, q.data());
  mj_integratePos(w.m(), q.data(), qvel.data(), s);
  return qpos_to_pose(w.sk, map, q.data());
}

// steps `sim` tracking the moving test target with hybrid dynamics
void track(const SimWorld& w, Simulation& sim, HybridDynamics& hd, int steps) {
  Eigen::VectorXd qacc(w.m()->nv);
  for (int s = 0; s < steps; ++s) {
    const double t = sim.time(), dt = 1.0 / kPoseRateHz;
    const TrackingTarget target =
        make_tracking_target(w.sk, w.moving(t - dt), w.moving(t), w.moving(t + dt), dt);
    desired_accelerations(sim, target, default_tracking_gains(), qacc);
    hd.step(sim, qacc);
  }
}

bool same_bits(const Eigen::Map<const Eigen::VectorXd>& a,
               const Eigen::Map<const Eigen::VectorXd>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Simulation, ResetVelocitiesAreTheFiniteDifferenceOfThePoses) {
  SimWorld w;
  Simulation sim = w.simulation();
  const BodyMap& map = sim.body_map();
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  for (int trial = 0; trial < 10; ++trial) {
    const Pose pose = random_pose(w.sk, rng);
    Eigen::VectorXd v(w.m()->nv);
    for (int i = 0; i < v.size(); ++i) v[i] = 2.0 * n(rng);

    // a pose and the next one 1/30 s later at constant generalised velocity: reset recovers it
    const double dt = 1.0 / kPoseRateHz;
    const Pose next = advance(w, map, pose, v, dt);
    sim.reset(pose, &next, dt);
    for (int i = 0; i < v.size(); ++i) EXPECT_NEAR(sim.qvel()[i], v[i], 1e-9) << i;
    EXPECT_LT((sim.root_linear_velocity() - v.segment<3>(map.dof_adr[0])).norm(), 1e-9);

    // and those velocities move every body as forward kinematics says: MuJoCo's body velocities
    // equal the finite difference of the FK positions and orientations over a short interval
    const double h = 1e-4;
    const Pose near = advance(w, map, pose, sim.qvel(), h);
    const GlobalPose g0 = forward_kinematics(w.sk, pose), g1 = forward_kinematics(w.sk, near);
    for (int b = 0; b < w.sk.size(); ++b) {
      double vel[6];  // world frame, at the body frame origin: angular, then linear
      mj_objectVelocity(w.m(), sim.data(), mjOBJ_XBODY, map.body[b], vel, 0);
      const Vec3 fd_linear = (g1.positions[b] - g0.positions[b]) / h;
      const Eigen::AngleAxisd turn(g1.orientations[b] * g0.orientations[b].conjugate());
      const Vec3 fd_angular = turn.angle() * turn.axis() / h;
      const double scale = 1.0 + fd_linear.norm();
      EXPECT_LT((vec3(vel + 3) - fd_linear).norm(), 2e-3 * scale) << w.sk[b].name;
      EXPECT_LT((vec3(vel) - fd_angular).norm(), 2e-3 * (1.0 + fd_angular.norm())) << w.sk[b].name;
    }
  }
  test::expect_no_warnings(sim.data());
}

TEST(Simulation, ResetWithoutNextIsAtRest) {
  SimWorld w;
  Simulation sim = w.simulation();
  sim.reset(w.moving(0.3));
  EXPECT_EQ(sim.time(), 0.0);
  EXPECT_EQ(sim.qvel().norm(), 0.0);
}

TEST(Simulation, AccessorsAgreeWithForwardKinematics) {
  SimWorld w;
  Simulation sim = w.simulation();
  const Pose pose = w.moving(0.7);
  sim.reset(pose);
  const GlobalPose g = forward_kinematics(w.sk, pose);
  for (int b = 0; b < w.sk.size(); ++b) {
    EXPECT_LT((sim.body_position(b) - g.positions[b]).norm(), 1e-9) << w.sk[b].name;
    EXPECT_LT(sim.body_orientation(b).angularDistance(g.orientations[b]), 1e-9) << w.sk[b].name;
  }
  EXPECT_LT((sim.center_of_mass() - whole_body_com(w.sk, g)).norm(), 1e-9);
  EXPECT_EQ(sim.root_position(), pose.root_position);
  const Pose back = sim.pose();
  for (int b = 0; b < w.sk.size(); ++b)
    EXPECT_LT(back.rotations[b].angularDistance(pose.rotations[b]), 1e-9) << w.sk[b].name;
}

TEST(Simulation, StandingFeetCarryTheBodyWeight) {
  SimWorld w;
  Simulation sim = w.simulation();
  HybridDynamics hd(sim);
  sim.reset(w.standing());
  Eigen::VectorXd qacc(w.m()->nv);
  for (int s = 0; s < 450; ++s) {
    desired_accelerations(sim, static_tracking_target(w.standing()), default_tracking_gains(),
                          qacc);
    hd.step(sim, qacc);
  }
  const FootContact left = sim.foot_contact(Side::kLeft), right = sim.foot_contact(Side::kRight);
  EXPECT_TRUE(left.touching && right.touching);
  // standing still and symmetric: each foot carries half the weight
  const double weight = w.sk.total_mass() * kGravity;
  EXPECT_NEAR(left.normal_force + right.normal_force, weight, 0.01 * weight);
  EXPECT_NEAR(left.normal_force, right.normal_force, 0.01 * weight);
  EXPECT_FALSE(sim.non_foot_floor_contact());
}

// the sole's lowest corner against the floor: the rest pose stands with flat soles on it, a
// raised body lifts them by as much, and a foot tipped toe-down lowers its lowest corner
TEST(Simulation, SoleHeightIsTheLowestCornerAboveTheFloor) {
  SimWorld w;
  Simulation sim = w.simulation();
  Pose pose = w.standing();
  sim.reset(pose);
  mj_forward(sim.model(), sim.data());
  const double flat = sim.sole_height(Side::kLeft);
  EXPECT_NEAR(flat, lowest_foot_point(w.sk, forward_kinematics(w.sk, pose)), 1e-9);
  EXPECT_NEAR(sim.sole_height(Side::kRight), flat, 1e-9);
  pose.root_position.z() += 0.05;
  sim.reset(pose);
  mj_forward(sim.model(), sim.data());
  EXPECT_NEAR(sim.sole_height(Side::kLeft), flat + 0.05, 1e-9);
  pose.rotations[kFootL] = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY())) * pose.rotations[kFootL];
  sim.reset(pose);
  mj_forward(sim.model(), sim.data());
  EXPECT_LT(sim.sole_height(Side::kLeft), flat + 0.05 - 1e-3);
  EXPECT_NEAR(sim.sole_height(Side::kRight), flat + 0.05, 1e-9);
}

TEST(Simulation, ReportsANonFootBodyOnTheFloor) {
  SimWorld w;
  Simulation sim = w.simulation();
  // lying on the back, the pelvis 8 cm up: trunk and head reach the floor
  Pose lying = Pose::rest(w.sk, Vec3(0, 0, 0.08));
  lying.rotations[kPelvis] = Quat(Eigen::AngleAxisd(-kPi / 2, Vec3::UnitY()));
  sim.reset(lying);
  int body = -1;
  EXPECT_TRUE(sim.non_foot_floor_contact(&body));
  ASSERT_GE(body, 0);
  EXPECT_NE(body, kFootL);
  EXPECT_NE(body, kFootR);
  EXPECT_FALSE(sim.foot_contact(Side::kLeft).touching);

  // in the air nothing touches
  sim.reset(Pose::rest(w.sk, Vec3(0, 0, 2)));
  EXPECT_FALSE(sim.non_foot_floor_contact());
  EXPECT_FALSE(sim.foot_contact(Side::kRight).touching);
  EXPECT_EQ(sim.foot_contact(Side::kRight).normal_force, 0.0);
}

TEST(Simulation, RestoreBranchesBitForBit) {
  SimWorld w;
  Simulation sim = w.simulation();
  HybridDynamics hd(sim);
  sim.reset(w.moving(0), nullptr);
  track(w, sim, hd, 200);
  const SimState saved = sim.save();

  track(w, sim, hd, 300);
  const Eigen::VectorXd qpos_a = sim.qpos(), qvel_a = sim.qvel();
  const double time_a = sim.time();

  sim.restore(saved);
  EXPECT_EQ(sim.time(), saved.time);
  track(w, sim, hd, 300);
  EXPECT_EQ(sim.time(), time_a);
  EXPECT_TRUE(
      same_bits(sim.qpos(), Eigen::Map<const Eigen::VectorXd>(qpos_a.data(), qpos_a.size())));
  EXPECT_TRUE(
      same_bits(sim.qvel(), Eigen::Map<const Eigen::VectorXd>(qvel_a.data(), qvel_a.size())));
  test::expect_no_warnings(sim.data());
}

TEST(Simulation, CopyContinuesIdentically) {
  SimWorld w;
  Simulation a = w.simulation();
  HybridDynamics hd(a);
  a.reset(w.moving(0));
  track(w, a, hd, 100);
  Simulation b = a;
  track(w, a, hd, 200);
  track(w, b, hd, 200);
  EXPECT_TRUE(same_bits(a.qpos(), b.qpos()));
  EXPECT_TRUE(same_bits(a.qvel(), b.qvel()));
}

TEST(Simulation, ParallelSimulationsOfOneModelAreDeterministic) {
  SimWorld w;
  const Pose starts[2] = {w.moving(0), w.moving(0.4)};
  const auto run = [&](int k, Simulation& sim) {
    HybridDynamics hd(sim);
    sim.reset(starts[k]);
    track(w, sim, hd, 900);
  };
  Simulation sequential[2] = {w.simulation(), w.simulation()};
  for (int k = 0; k < 2; ++k) run(k, sequential[k]);

  Simulation parallel[2] = {w.simulation(), w.simulation()};
  std::thread t0([&] { run(0, parallel[0]); });
  std::thread t1([&] { run(1, parallel[1]); });
  t0.join();
  t1.join();
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(same_bits(parallel[k].qpos(), sequential[k].qpos())) << k;
    EXPECT_TRUE(same_bits(parallel[k].qvel(), sequential[k].qvel())) << k;
  }
  // the two runs really differ, so the comparison is not trivially true
  EXPECT_FALSE(same_bits(sequential[0].qpos(), sequential[1].qpos()));
}

TEST(Simulation, StepWithTorquesNeverPushesTheRoot) {
  SimWorld w;
  Simulation sim = w.simulation();
  sim.reset(w.standing());
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(w.m()->nv, 5.0);
  step_with_torques(sim, tau);
  const int root = sim.body_map().dof_adr[0];
  for (int k = 0; k < 6; ++k) EXPECT_EQ(sim.data()->qfrc_applied[root + k], 0.0);
  for (int i : sim.internal_dofs()) EXPECT_EQ(sim.data()->qfrc_applied[i], 5.0);
  EXPECT_EQ(static_cast<int>(sim.internal_dofs().size()), w.m()->nv - 6);
}

// a world with a ball of its own beside the character (as a game's pooled stone, game_model.h)
MjcfOptions with_a_ball() {
  MjcfOptions o = default_mjcf_options();
  o.extra_bodies_xml =
      "    <body name=\"ball\" pos=\"3 0 1\">\n"
      "      <freejoint name=\"ball_joint\"/>\n"
      "      <geom name=\"ball_geom\" type=\"sphere\" size=\"0.1\" mass=\"1\"/>\n"
      "    </body>";
  return o;
}

// the character standing beside the ball
struct BallWorld {
  SimWorld w{with_a_ball()};
  Simulation sim = w.simulation();
  int ball = mj_name2id(w.m(), mjOBJ_BODY, "ball");
  int ball_geom = mj_name2id(w.m(), mjOBJ_GEOM, "ball_geom");
  BallWorld() { sim.reset(w.standing()); }
};

TEST(SimulationFreeBody, PlacedStateReadsBackAndMovesTheBallOnly) {
  BallWorld b;
  const SimWorld& w = b.w;
  Simulation& sim = b.sim;
  const int ball = b.ball, geom = b.ball_geom;
  EXPECT_TRUE(sim.free_body_position(ball).isApprox(Vec3(3, 0, 1)));
  const Eigen::VectorXd character_before = sim.qpos().head(sim.body_map().qpos_adr[0] + 7);
  const Quat q(Eigen::AngleAxisd(0.5, Vec3(0, 0, 1)));
  // an unnormalised orientation is stored normalised
  sim.place_free_body(ball, Vec3(1, 2, 0.5), Quat(2 * q.coeffs()), Vec3(0, 0, 4), Vec3(1, 0, 0));
  EXPECT_TRUE(sim.free_body_position(ball).isApprox(Vec3(1, 2, 0.5)));
  EXPECT_TRUE(sim.free_body_orientation(ball).isApprox(q));
  EXPECT_TRUE(sim.free_body_velocity(ball).isApprox(Vec3(0, 0, 4)));
  EXPECT_TRUE(sim.qpos().head(character_before.size()) == character_before);
  // the derived frames follow at the next step: up at 4 m/s, for 1/900 s
  step_with_torques(sim, Eigen::VectorXd::Zero(w.m()->nv));
  EXPECT_TRUE(sim.model_body_position(ball).isApprox(Vec3(1, 2, 0.5)));
  EXPECT_TRUE(sim.geom_position(geom).isApprox(Vec3(1, 2, 0.5)));
  EXPECT_TRUE(sim.geom_orientation(geom).isApprox(q));
  EXPECT_TRUE(sim.model_body_rotation(ball).isApprox(q.toRotationMatrix()));
  EXPECT_GT(sim.free_body_position(ball).z(), 0.5);
}

TEST(SimulationFreeBody, TheCharacterCannotBePlaced) {
  BallWorld b;
  Simulation& sim = b.sim;
  const int pelvis = sim.body_map().body[0];
  const int forearm = sim.body_map().body[kForearmL];
  EXPECT_THROW(sim.place_free_body(pelvis, Vec3(0, 0, 5), Quat::Identity(), Vec3(9, 0, 0)),
               std::invalid_argument);
  EXPECT_THROW(sim.free_body_velocity(forearm), std::invalid_argument);
  EXPECT_THROW(sim.free_body_position(0), std::invalid_argument);  // the world
}

TEST(SimulationContacts, ListTheTouchingGeoms) {
  BallWorld b;
  Simulation& sim = b.sim;
  const int ball_geom = b.ball_geom;
  // the ball dropped onto the floor beside the character
  sim.place_free_body(b.ball, Vec3(3, 0, 0.09), Quat::Identity(), Vec3::Zero());
  for (int k = 0; k < 2; ++k) step_with_torques(sim, Eigen::VectorXd::Zero(b.w.m()->nv));
  bool ball_on_floor = false, left_foot = false;
  for (int c = 0; c < sim.contact_count(); ++c) {
    const GeomContact contact = sim.contact(c);
    const auto pair = [&](int a, int b) {
      return (contact.geom1 == a && contact.geom2 == b) ||
             (contact.geom1 == b && contact.geom2 == a);
    };
    ball_on_floor |= pair(ball_geom, sim.floor_geom());
    left_foot |= pair(sim.foot_geom(Side::kLeft), sim.floor_geom());
  }
  EXPECT_TRUE(ball_on_floor);
  EXPECT_EQ(left_foot, sim.foot_contact(Side::kLeft).touching);
}

TEST(Simulation, InjectedNanVelocitiesAreEveryVelocity) {
  SimWorld w;
  Simulation sim = w.simulation();
  sim.reset(w.standing());
  sim.inject_nan_velocities();
  EXPECT_TRUE(sim.qvel().array().isNaN().all());
  EXPECT_TRUE(sim.qpos().allFinite());
}

}  // namespace
}  // namespace kw
