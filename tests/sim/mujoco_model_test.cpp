#include "sim/mujoco_model.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <stdexcept>

#include "character/character.h"
#include "character/mjcf.h"
#include "kinematics/forward_kinematics.h"

namespace kw {
namespace {

void expect_no_warnings(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(d->warning[i].number, 0) << "MuJoCo warning " << i;
}

Vec3 vec3(const double* v) {
  return {v[0], v[1], v[2]};
}
Quat quat(const double* q) {
  return Quat(q[0], q[1], q[2], q[3]);
}

// q and -q are the same rotation
double quat_distance(const Quat& a, const Quat& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

Quat random_quat(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// random root placement, random ball rotations, hinge angles anywhere in their range
Pose random_pose(const Skeleton& sk, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Pose p = Pose::rest(sk, Vec3(4 * u(rng) - 2, 4 * u(rng) - 2, 0.5 + u(rng)));
  for (int b = 0; b < sk.size(); ++b) {
    const Body& body = sk[b];
    if (body.joint == JointType::kHinge)
      p.rotations[b] = hinge_rotation(body.hinge_axis,
                                      body.range_min + u(rng) * (body.range_max - body.range_min));
    else
      p.rotations[b] = random_quat(rng);
  }
  return p;
}

struct World {
  Skeleton sk = make_character();
  ModelPtr model;
  DataPtr data;
  BodyMap map;

  explicit World(const MjcfOptions& o = {}) {
    std::string warning;
    model = load_model(make_mjcf(sk, o), &warning);
    EXPECT_EQ(warning, "");
    data = make_data(model.get());
    map = make_body_map(sk, model.get());
  }
  const mjModel* m() const { return model.get(); }
  mjData* d() const { return data.get(); }
};

TEST(MujocoModel, LoadModelReportsMuJoCosError) {
  try {
    load_model(
        "<mujoco><worldbody><body name=\"a\"><geom type=\"nosuchshape\"/></body>"
        "</worldbody></mujoco>");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nosuchshape"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_model("not xml"), std::runtime_error);
}

// MuJoCo's warnings (a blown-up simulation warns at every step) go to stderr, not to stdout and
// a MUJOCO_LOG.TXT in the current folder
TEST(MujocoModel, WarningsGoToStderrNotToALogFile) {
  const std::filesystem::path before = std::filesystem::current_path();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("kw_mujoco_log_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::current_path(dir);
  World w;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  mju_warning("test warning 1");
  const std::string out = testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  std::filesystem::current_path(before);
  EXPECT_EQ(out, "");
  EXPECT_NE(err.find("test warning 1"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "MUJOCO_LOG.TXT"));
  std::filesystem::remove_all(dir);
}

TEST(MujocoModel, BodyMapUsesMuJoCosAddresses) {
  World w;
  const mjModel* m = w.m();
  bool qpos_differs_from_dof = false;
  for (int b = 0; b < w.sk.size(); ++b) {
    EXPECT_STREQ(mj_id2name(m, mjOBJ_BODY, w.map.body[b]), w.sk[b].name.c_str());
    EXPECT_EQ(w.map.qpos_adr[b], m->jnt_qposadr[w.map.joint[b]]);
    EXPECT_EQ(w.map.dof_adr[b], m->jnt_dofadr[w.map.joint[b]]);
    qpos_differs_from_dof |= w.map.qpos_adr[b] != w.map.dof_adr[b];
  }
  // quaternions take 4 qpos but 3 dofs, so the two layouts must not be confused
  EXPECT_TRUE(qpos_differs_from_dof);
}

TEST(MujocoModel, DofNamesNameTheJointAndABallsComponent) {
  World w;
  const mjModel* m = w.m();
  EXPECT_EQ(dof_name(m, w.map.dof_adr[kFootL] + 1), "foot_l_joint[1]");
  EXPECT_EQ(dof_name(m, w.map.dof_adr[kShinR]), "shin_r_joint");
  EXPECT_EQ(dof_name(m, 0).back(), ']');  // the free root's first component
  EXPECT_EQ(dof_name(m, -1), "");
  EXPECT_EQ(dof_name(m, m->nv), "");
}

TEST(MujocoModel, BodyMapRejectsAnotherSkeleton) {
  World w;
  Skeleton ball_knee = w.sk;
  ball_knee.bodies[kShinL].joint = JointType::kBall;
  EXPECT_THROW(make_body_map(ball_knee, w.m()), std::invalid_argument);
  Skeleton renamed = w.sk;
  renamed.bodies[kHead].name = "skull";
  EXPECT_THROW(make_body_map(renamed, w.m()), std::invalid_argument);
}

TEST(MujocoModel, KinematicsEqualForwardKinematics) {
  World w;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Pose p = random_pose(w.sk, rng);
    pose_to_qpos(w.sk, w.map, p, w.d()->qpos);
    mj_kinematics(w.m(), w.d());
    const GlobalPose g = forward_kinematics(w.sk, p);
    for (int b = 0; b < w.sk.size(); ++b) {
      const int id = w.map.body[b];
      EXPECT_LT((vec3(w.d()->xpos + 3 * id) - g.positions[b]).norm(), 1e-9) << w.sk[b].name;
      EXPECT_LT(quat_distance(quat(w.d()->xquat + 4 * id), g.orientations[b]), 1e-9)
          << w.sk[b].name;
      const Vec3 cm = body_point(g, b, w.sk[b].com_local());
      EXPECT_LT((vec3(w.d()->xipos + 3 * id) - cm).norm(), 1e-9) << w.sk[b].name;
    }
  }
  expect_no_warnings(w.d());
}

TEST(MujocoModel, QposRoundTrips) {
  World w;
  std::mt19937 rng(11);
  std::vector<double> qpos(w.m()->nq), again(w.m()->nq);
  for (int trial = 0; trial < 50; ++trial) {
    const Pose p = random_pose(w.sk, rng);
    // every character entry is written
    std::fill(qpos.begin(), qpos.end(), std::numeric_limits<double>::quiet_NaN());
    pose_to_qpos(w.sk, w.map, p, qpos.data());
    for (double q : qpos) ASSERT_TRUE(std::isfinite(q));

    const Pose back = qpos_to_pose(w.sk, w.map, qpos.data());
    EXPECT_EQ(back.root_position, p.root_position);
    for (int b = 0; b < w.sk.size(); ++b)
      EXPECT_LT(quat_distance(back.rotations[b], p.rotations[b]), 1e-12) << w.sk[b].name;

    pose_to_qpos(w.sk, w.map, back, again.data());
    for (int i = 0; i < w.m()->nq; ++i) EXPECT_NEAR(again[i], qpos[i], 1e-12) << i;
  }
}

TEST(MujocoModel, HingeAngleIgnoresQuaternionSign) {
  World w;
  std::vector<double> qpos(w.m()->nq);
  for (double angle : {1.2, -0.07}) {
    Pose p = Pose::rest(w.sk);
    const Quat bent = hinge_rotation(w.sk[kShinL].hinge_axis, angle);
    p.rotations[kShinL] = Quat(-bent.coeffs());  // the same rotation with w < 0
    pose_to_qpos(w.sk, w.map, p, qpos.data());
    EXPECT_NEAR(qpos[w.map.qpos_adr[kShinL]], angle, 1e-12);
  }
}

TEST(MujocoModel, PoseLeavesOtherJointsAlone) {
  MjcfOptions o;
  o.extra_bodies_xml =
      "<body name=\"crate\" pos=\"2 0 0.2\"><freejoint name=\"crate_joint\"/>"
      "<geom type=\"box\" size=\"0.2 0.2 0.2\" mass=\"5\"/></body>";
  World w(o);
  std::vector<double> qpos(w.m()->nq, std::numeric_limits<double>::quiet_NaN());
  pose_to_qpos(w.sk, w.m(), Pose::rest(w.sk), qpos.data());
  const int crate = w.m()->jnt_qposadr[mj_name2id(w.m(), mjOBJ_JOINT, "crate_joint")];
  int untouched = 0;
  for (int i = 0; i < w.m()->nq; ++i) untouched += std::isnan(qpos[i]);
  EXPECT_EQ(untouched, 7);
  for (int k = 0; k < 7; ++k) EXPECT_TRUE(std::isnan(qpos[crate + k]));
}

// lowest world z of a box geom's corners
double lowest_box_point(const mjModel* m, const mjData* d, int geom) {
  const Vec3 centre = vec3(d->geom_xpos + 3 * geom);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * geom);
  const Vec3 half = vec3(m->geom_size + 3 * geom);
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(),
                      i & 4 ? half.z() : -half.z());
    lowest = std::min(lowest, (centre + R * corner).z());
  }
  return lowest;
}

TEST(MujocoModel, StandingFeetRestOnTheFloor) {
  World w;
  const Skeleton& sk = w.sk;
  const double standing =
      -(sk[kShinL].offset.z() + sk[kFootL].offset.z()) + flat_foot_ankle_height(sk);
  pose_to_qpos(sk, w.map, Pose::rest(sk, Vec3(0, 0, standing)), w.d()->qpos);
  mj_forward(w.m(), w.d());
  for (int foot : {kFootL, kFootR}) {
    ASSERT_EQ(w.m()->geom_type[w.map.geom[foot]], mjGEOM_BOX);
    EXPECT_NEAR(lowest_box_point(w.m(), w.d(), w.map.geom[foot]), 0.0, 1e-3) << sk[foot].name;
  }

  // unpowered, it starts to settle onto its soles; only the soles touch the floor
  const int floor = mj_name2id(w.m(), mjOBJ_GEOM, kFloorGeomName);
  for (int step = 0; step < 30; ++step) mj_step(w.m(), w.d());
  expect_no_warnings(w.d());
  ASSERT_GT(w.d()->ncon, 0);
  bool touches[2] = {false, false};
  for (int c = 0; c < w.d()->ncon; ++c) {
    const mjContact& con = w.d()->contact[c];
    const int other = con.geom1 == floor ? con.geom2 : con.geom1;
    EXPECT_TRUE(con.geom1 == floor || con.geom2 == floor);
    EXPECT_TRUE(other == w.map.geom[kFootL] || other == w.map.geom[kFootR])
        << mj_id2name(w.m(), mjOBJ_GEOM, other);
    touches[0] |= other == w.map.geom[kFootL];
    touches[1] |= other == w.map.geom[kFootR];
  }
  EXPECT_TRUE(touches[0] && touches[1]);
}

}  // namespace
}  // namespace kw
