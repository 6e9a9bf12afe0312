#include "dynamics/reference_dynamics.h"

#include <gtest/gtest.h>

#include "character/character.h"
#include "character/mjcf.h"
#include "kinematics/center_of_mass.h"
#include "kinematics/forward_kinematics.h"
#include "motion/retarget.h"
#include "reference/base_walk.h"
#include "sim/fall_detector.h"
#include "sim/hybrid_dynamics.h"
#include "sim/joint_tracking.h"
#include "sim/mujoco_model.h"
#include "sim/simulation.h"
#include "support/test_data.h"

namespace kw {
namespace {

const Skeleton& character() {
  static const Skeleton sk = make_character();
  return sk;
}

Pose standing() {
  return Pose::rest(character(), Vec3(0, 0, standing_pelvis_height(character())));
}

Motion still(const Pose& pose, int frames) {
  Motion m;
  m.frames.assign(frames, pose);
  return m;
}

double weight() {
  return character().total_mass() * kGravity;
}

TEST(ReferenceDynamics, StandingStillNeedsTheBodyWeightUnderTheCentreOfMass) {
  const ReferenceDynamics r = reference_dynamics(character(), still(standing(), 10));
  EXPECT_EQ(r.frames_evaluated, 8);
  EXPECT_NEAR(r.mass_kg, 73.0, 0.1);
  EXPECT_NEAR(r.grf_vertical_min_bw, 1.0, 1e-9);
  EXPECT_NEAR(r.grf_vertical_max_bw, 1.0, 1e-9);
  EXPECT_NEAR(r.grf_horizontal_max_g, 0.0, 1e-9);
  EXPECT_EQ(r.cop_outside_share, 0.0);
  EXPECT_NEAR(r.friction_needed, 0.0, 1e-9);
  EXPECT_NEAR(r.free_moment_max_nm, 0.0, 1e-9);
  EXPECT_NEAR(r.torsion_needed_m, 0.0, 1e-9);
  const Vec3 com = whole_body_com(character(), forward_kinematics(character(), standing()));
  for (const FloorWrench& w : r.wrenches) {
    EXPECT_NEAR(w.force.z(), weight(), 1e-6);
    EXPECT_NEAR(w.cop.x(), com.x(), 1e-9);
    EXPECT_NEAR(w.cop.y(), com.y(), 1e-9);
    EXPECT_NEAR(w.free_moment, 0.0, 1e-9);
    EXPECT_EQ(w.feet_in_contact, 2);
    EXPECT_NEAR(w.sole_height_m[0], 0.0, 1e-9);  // both soles flat on the floor
    EXPECT_NEAR(w.sole_height_m[1], 0.0, 1e-9);
  }
  // lifted 2 cm, each foot's lowest sole corner is 2 cm up
  Pose up = standing();
  up.root_position.z() += 0.02;
  for (const FloorWrench& w : reference_dynamics(character(), still(up, 4)).wrenches) {
    EXPECT_NEAR(w.sole_height_m[0], 0.02, 1e-9);
    EXPECT_NEAR(w.sole_height_m[1], 0.02, 1e-9);
  }
}

TEST(ReferenceDynamics, ATurnedAndLeaningBodyStillHasItsCopUnderTheCentreOfMass) {
  // the root's torque rows are in the root's frame: a yawed and pitched root checks that they are
  // turned into the world before the centre of pressure is found
  Pose p = standing();
  p.rotations[kPelvis] = Quat(Eigen::AngleAxisd(1.0, kUp)) * Quat(Eigen::AngleAxisd(0.4, kLeft)) *
                         Quat(Eigen::AngleAxisd(0.2, kForward));
  p.rotations[kAbdomen] = Quat(Eigen::AngleAxisd(0.6, kLeft));  // and bent at the waist
  p.root_position += Vec3(0.3, -0.2, 0.0);
  const ReferenceDynamics r = reference_dynamics(character(), still(p, 5));
  const Vec3 com = whole_body_com(character(), forward_kinematics(character(), p));
  ASSERT_GT(horizontal(com - p.root_position).norm(), 0.05);  // the test means something
  for (const FloorWrench& w : r.wrenches) {
    EXPECT_NEAR(w.force.z(), weight(), 1e-6);
    EXPECT_NEAR(w.cop.x(), com.x(), 1e-9);
    EXPECT_NEAR(w.cop.y(), com.y(), 1e-9);
  }
}

TEST(ReferenceDynamics, AUniformlyAcceleratedBodyNeedsMassTimesAcceleration) {
  // x = a t^2 / 2 forward, z = b t^2 / 2 up: central differences are exact for quadratics, so the
  // floor must push with m (a, 0, g + b) on every frame
  const double a = 1.5, b = -2.0;
  Motion m;
  for (int f = 0; f < 12; ++f) {
    const double t = f / m.fps;
    Pose p = standing();
    p.root_position += Vec3(0.5 * a * t * t, 0, 0.5 * b * t * t);
    m.frames.push_back(p);
  }
  const ReferenceDynamics r = reference_dynamics(character(), m);
  const double mass = character().total_mass();
  for (const FloorWrench& w : r.wrenches) {
    EXPECT_NEAR(w.force.x(), mass * a, 1e-6) << "frame " << w.frame;
    EXPECT_NEAR(w.force.y(), 0.0, 1e-6);
    EXPECT_NEAR(w.force.z(), mass * (kGravity + b), 1e-6);
  }
  EXPECT_NEAR(r.grf_vertical_min_bw, (kGravity + b) / kGravity, 1e-9);
  EXPECT_NEAR(r.grf_horizontal_max_g, a / kGravity, 1e-9);
  EXPECT_NEAR(r.friction_needed, a / (kGravity + b), 1e-9);
  // a pure translation: the moment about the CM is zero, so the COP lies on the line from the CM
  // along the force, where it meets the floor
  const Vec3 com = whole_body_com(character(), forward_kinematics(character(), m.frames[5]));
  const FloorWrench& w = r.wrenches[4];
  ASSERT_EQ(w.frame, 5);
  EXPECT_NEAR(w.cop.x(), com.x() - com.z() * w.force.x() / w.force.z(), 1e-9);
}

TEST(ReferenceDynamics, ForcesMatchTheMomentumRateOfTheCentreOfMass) {
  // Newton for the whole body: F = m (a_cm - g), whatever the joints do; on the base walk, with
  // a_cm the second difference of the kinematic CM (an O(dt^2) approximation of the same thing)
  const Motion walk = synthesize_base_walk(character());
  const ReferenceDynamics r = reference_dynamics(character(), walk);
  const double dt = walk.frame_time(), mass = character().total_mass();
  const auto com = [&](int f) {
    return whole_body_com(character(), forward_kinematics(character(), walk.frames[f]));
  };
  double worst = 0.0;
  for (const FloorWrench& w : r.wrenches) {
    const Vec3 acc = (com(w.frame + 1) - 2 * com(w.frame) + com(w.frame - 1)) / (dt * dt);
    const Vec3 expected = mass * (acc + kGravity * kUp);
    worst = std::max(worst, (w.force - expected).norm() / weight());
  }
  EXPECT_LT(worst, 0.05);
}

TEST(ReferenceDynamics, TheBaseWalkHasPlausibleFigures) {
  const ReferenceDynamics r = reference_dynamics(character(), synthesize_base_walk(character()));
  EXPECT_EQ(r.frames_evaluated, synthesize_base_walk(character()).size() - 2);
  EXPECT_GT(r.grf_vertical_min_bw, 0.0);  // the floor never has to pull
  EXPECT_LT(r.grf_vertical_max_bw, 2.0);
  EXPECT_GT(r.mean_speed_mps, 1.0);
  EXPECT_LT(r.mean_speed_mps, 1.4);
  EXPECT_LE(r.pelvis_speed_min_mps, r.mean_speed_mps);
  EXPECT_GE(r.pelvis_speed_max_mps, r.mean_speed_mps);
  EXPECT_LE(r.cm_speed_min_mps, r.mean_speed_mps);
  EXPECT_GE(r.cm_speed_max_mps, r.mean_speed_mps);
  EXPECT_GE(r.cop_outside_share, 0.0);
  EXPECT_LE(r.cop_outside_share, 1.0);
  EXPECT_GE(r.friction_needed, r.grf_horizontal_max_g / r.grf_vertical_max_bw - 1e-12);
}

TEST(ReferenceDynamics, TheCmuWalkIsAPersonsWalk) {
  const std::string path = test::shared_data("mocap/cmu_02_01_walk.bvh");
  KW_REQUIRE_FILE(path);
  const ReferenceDynamics r = reference_dynamics(character(), load_motion_bvh(character(), path));
  // a captured person: the floor always pushes, never more than ~2 bw, sideways well under 1 g
  EXPECT_GT(r.grf_vertical_min_bw, 0.2);
  EXPECT_LT(r.grf_vertical_max_bw, 2.0);
  EXPECT_LT(r.grf_horizontal_max_g, 1.0);
  EXPECT_GT(r.mean_speed_mps, 1.0);
  EXPECT_LT(r.mean_speed_mps, 1.4);
}

TEST(ReferenceDynamics, TooShortMotionsAreRefused) {
  EXPECT_THROW(reference_dynamics(character(), still(standing(), 2)), std::invalid_argument);
}

TEST(ReferenceDynamics, AgreesWithTheFloorForceOfASimulatedStandingCharacter) {
  // issue 16: MuJoCo's floor, summed over the feet's contacts after settling, carries what inverse
  // dynamics says the floor must carry (the weight) within 2 %, at the same centre of pressure
  const Skeleton& sk = character();
  const ModelPtr model = load_model(make_mjcf(sk));
  Simulation sim(sk, model.get());
  HybridDynamics hd(sim);
  sim.reset(standing());
  Eigen::VectorXd qacc(model->nv);
  for (int s = 0; s < 900; ++s) {
    desired_accelerations(sim, static_tracking_target(standing()), default_tracking_gains(), qacc);
    hd.step(sim, qacc);
  }
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();  // about the world origin
  const mjData* d = sim.data();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.efc_address < 0) continue;
    double local[6];
    mj_contactForce(model.get(), d, c, local);
    // contact frame rows: normal, then the two tangents; the force acts on geom2 (the foot when
    // the floor is geom1)
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(con.frame);
    Vec3 f = frame.transpose() * Vec3(local[0], local[1], local[2]);
    if (con.geom1 != sim.floor_geom()) f = -f;
    force += f;
    moment += Vec3(con.pos[0], con.pos[1], con.pos[2]).cross(f);
  }
  const ReferenceDynamics predicted = reference_dynamics(sk, still(sim.pose(), 3));
  ASSERT_EQ(predicted.wrenches.size(), 1u);
  EXPECT_NEAR(force.z(), weight(), 0.02 * weight());
  EXPECT_NEAR(force.z(), predicted.wrenches[0].force.z(), 0.02 * weight());
  EXPECT_LT(horizontal(force).norm(), 0.02 * weight());
  // the simulated centre of pressure: where the moment about the floor point has no horizontal part
  const Vec3 cop(-moment.y() / force.z(), moment.x() / force.z(), 0.0);
  EXPECT_LT(horizontal(cop - predicted.wrenches[0].cop).norm(), 0.01);
}

}  // namespace
}  // namespace kw
