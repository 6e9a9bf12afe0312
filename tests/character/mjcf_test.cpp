#include "character/mjcf.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "character/character.h"
#include "kinematics/forward_kinematics.h"
#include "sim/mujoco_model.h"

namespace kw {
namespace {

// any engine warning fails a test
void expect_no_warnings(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(d->warning[i].number, 0) << "MuJoCo warning " << i;
}

Vec3 vec3(const double* v) {
  return {v[0], v[1], v[2]};
}

struct Loaded {
  ModelPtr model;
  DataPtr data;
};

Loaded load(const Skeleton& sk, const MjcfOptions& o = {}) {
  std::string warning;
  ModelPtr m = load_model(make_mjcf(sk, o), &warning);
  EXPECT_EQ(warning, "");
  DataPtr d = make_data(m.get());
  return {std::move(m), std::move(d)};
}

// number of contacts after placing the rest pose at `root`
int rest_contacts(const Skeleton& sk, const MjcfOptions& o, const Vec3& root) {
  Loaded w = load(sk, o);
  pose_to_qpos(sk, w.model.get(), Pose::rest(sk, root), w.data->qpos);
  mj_forward(w.model.get(), w.data.get());
  expect_no_warnings(w.data.get());
  return w.data->ncon;
}

TEST(Mjcf, LoadsWithoutWarnings) {
  const Skeleton sk = make_character();
  Loaded w = load(sk);
  mj_forward(w.model.get(), w.data.get());
  mj_step(w.model.get(), w.data.get());
  expect_no_warnings(w.data.get());
}

TEST(Mjcf, OneMuJoCoBodyJointAndGeomPerSkeletonBody) {
  const Skeleton sk = make_character();
  Loaded w = load(sk);
  const mjModel* m = w.model.get();
  EXPECT_EQ(m->nbody, sk.size() + 1);  // + world
  EXPECT_EQ(m->njnt, sk.size());
  EXPECT_EQ(m->ngeom, sk.size() + 1);  // + floor
  EXPECT_EQ(m->nv, sk.dof_count());
  EXPECT_EQ(m->nv, 37);
  EXPECT_EQ(m->nu, 0);  // torques go through qfrc_applied
  int nq = 0;
  for (const Body& b : sk.bodies)
    nq += b.joint == JointType::kFree ? 7 : b.joint == JointType::kBall ? 4 : 1;
  EXPECT_EQ(m->nq, nq);
}

TEST(Mjcf, MassesAndCentresOfMassAreTheSkeletons) {
  const Skeleton sk = make_character();
  Loaded w = load(sk);
  const mjModel* m = w.model.get();
  EXPECT_NEAR(mj_getTotalmass(m), sk.total_mass(), 1e-9);
  const BodyMap map = make_body_map(sk, m);
  for (int b = 0; b < sk.size(); ++b) {
    const int id = map.body[b];
    EXPECT_NEAR(m->body_mass[id], sk[b].mass, 1e-9) << sk[b].name;
    EXPECT_LT((vec3(m->body_ipos + 3 * id) - sk[b].com_local()).norm(), 1e-12) << sk[b].name;
    // offsets survive the text round trip exactly (17 digits)
    EXPECT_EQ(vec3(m->body_pos + 3 * id), sk[b].offset) << sk[b].name;
  }

  // at rest the world CMs are forward kinematics plus the local CMs
  const Pose rest = Pose::rest(sk, Vec3(0.3, -0.2, 1.0));
  pose_to_qpos(sk, map, rest, w.data->qpos);
  mj_forward(m, w.data.get());
  expect_no_warnings(w.data.get());
  const GlobalPose g = forward_kinematics(sk, rest);
  for (int b = 0; b < sk.size(); ++b) {
    const Vec3 cm = body_point(g, b, sk[b].com_local());
    EXPECT_LT((vec3(w.data->xipos + 3 * map.body[b]) - cm).norm(), 1e-9) << sk[b].name;
  }
}

TEST(Mjcf, JointsAreTheSkeletons) {
  const Skeleton sk = make_character();
  MjcfOptions o;
  o.joint_armature = 0.002;
  o.joint_damping = 0.5;
  Loaded w = load(sk, o);
  const mjModel* m = w.model.get();
  const BodyMap map = make_body_map(sk, m);
  for (int b = 0; b < sk.size(); ++b) {
    const Body& body = sk[b];
    const int j = map.joint[b];
    EXPECT_LT(vec3(m->jnt_pos + 3 * j).norm(), 1e-15) << body.name;  // at the body origin
    const int ndof = body.joint == JointType::kFree ? 6 : body.joint == JointType::kBall ? 3 : 1;
    for (int k = 0; k < ndof; ++k) {
      // the root is unactuated and must not get rotor inertia or damping
      const double armature = body.joint == JointType::kFree ? 0.0 : o.joint_armature;
      const double damping = body.joint == JointType::kFree ? 0.0 : o.joint_damping;
      EXPECT_DOUBLE_EQ(m->dof_armature[map.dof_adr[b] + k], armature) << body.name;
      EXPECT_DOUBLE_EQ(m->dof_damping[map.dof_adr[b] + k], damping) << body.name;
    }
    if (body.joint == JointType::kHinge) {
      EXPECT_LT((vec3(m->jnt_axis + 3 * j) - body.hinge_axis.normalized()).norm(), 1e-15);
      EXPECT_TRUE(m->jnt_limited[j]) << body.name;
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * j], body.range_min) << body.name;
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * j + 1], body.range_max) << body.name;
    } else {
      EXPECT_FALSE(m->jnt_limited[j]) << body.name;
    }
  }
}

TEST(Mjcf, OptionsReachTheModel) {
  const Skeleton sk = make_character();
  MjcfOptions o;
  o.timestep = 1.0 / 600.0;
  o.gravity = Vec3(0.1, 0.0, -9.0);
  o.integrator = MjIntegrator::kRk4;
  o.solver = MjSolver::kCg;
  o.cone = MjCone::kElliptic;
  o.solver_iterations = 42;
  o.friction = 0.8;
  o.solref_timeconst = 0.03;
  o.max_contacts = 77;
  Loaded w = load(sk, o);
  const mjModel* m = w.model.get();
  EXPECT_DOUBLE_EQ(m->opt.timestep, o.timestep);
  EXPECT_EQ(vec3(m->opt.gravity), o.gravity);
  EXPECT_EQ(m->opt.integrator, mjINT_RK4);
  EXPECT_EQ(m->opt.solver, mjSOL_CG);
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
  EXPECT_EQ(m->opt.iterations, 42);
  EXPECT_EQ(m->nconmax, 77);
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_DOUBLE_EQ(m->geom_friction[3 * g], 0.8);
    EXPECT_DOUBLE_EQ(m->geom_solref[2 * g], 0.03);
    EXPECT_DOUBLE_EQ(m->geom_solref[2 * g + 1], 1.0);
  }

  // the defaults: 1/900 s, Euler, Newton, pyramidal, z-up gravity
  Loaded d = load(sk);
  EXPECT_DOUBLE_EQ(d.model->opt.timestep, 1.0 / 900.0);
  EXPECT_EQ(d.model->opt.integrator, mjINT_EULER);
  EXPECT_EQ(d.model->opt.solver, mjSOL_NEWTON);
  EXPECT_EQ(d.model->opt.cone, mjCONE_PYRAMIDAL);
  EXPECT_EQ(vec3(d.model->opt.gravity), Vec3(0, 0, -kGravity));
}

// the soles' contact patches (docs/walking.md, "The stance foot spins"): torsional friction on
// every geom, (2/3) mu R of a disc under uniform pressure, following the sliding friction
TEST(Mjcf, ContactsResistSpinLikeAPatch) {
  const Skeleton sk = make_character();
  Loaded d = load(sk);
  const MjcfOptions o;
  EXPECT_EQ(o.condim, 4);
  EXPECT_NEAR(o.torsional_friction(), 2.0 / 3.0 * 1.0 * 0.06, 1e-15);
  for (int g = 0; g < d.model->ngeom; ++g) {
    EXPECT_EQ(d.model->geom_condim[g], 4);
    EXPECT_NEAR(d.model->geom_friction[3 * g + 1], o.torsional_friction(), 1e-12);
  }
  MjcfOptions slippery;
  slippery.friction = 0.5;
  Loaded s = load(sk, slippery);
  for (int g = 0; g < s.model->ngeom; ++g)
    EXPECT_NEAR(s.model->geom_friction[3 * g + 1], 0.5 * o.torsional_friction(), 1e-12);
}

TEST(Mjcf, CharacterNeverCollidesWithItself) {
  const Skeleton sk = make_character();
  // in the air, so nothing touches the floor
  const Vec3 air(0, 0, 3);
  EXPECT_EQ(rest_contacts(sk, {}, air), 0);
  // control: the rest pose does overlap itself (hanging forearms in the hips), so with
  // self-collision switched on the same check finds contacts
  MjcfOptions all;
  all.character_contype = 1;
  all.character_conaffinity = 1;
  EXPECT_GT(rest_contacts(sk, all, air), 0);
}

TEST(Mjcf, FloorIsOptional) {
  const Skeleton sk = make_character();
  MjcfOptions o;
  o.include_floor = false;
  Loaded w = load(sk, o);
  EXPECT_EQ(w.model->ngeom, sk.size());
  EXPECT_LT(mj_name2id(w.model.get(), mjOBJ_GEOM, kFloorGeomName), 0);
  // falls through where the floor would be
  EXPECT_EQ(rest_contacts(sk, o, Vec3(0, 0, 0.5)), 0);
  EXPECT_GT(rest_contacts(sk, {}, Vec3(0, 0, 0.5)), 0);
}

TEST(Mjcf, ExtraBodiesCollideWithCharacterAndFloor) {
  const Skeleton sk = make_character();
  MjcfOptions o;
  o.extra_bodies_xml =
      "<body name=\"ball\" pos=\"1 0 0.5\"><freejoint/>"
      "<geom name=\"ball_geom\" type=\"sphere\" size=\"0.1\" mass=\"1\"/></body>";
  Loaded w = load(sk, o);
  const mjModel* m = w.model.get();
  EXPECT_EQ(m->nbody, sk.size() + 2);
  EXPECT_EQ(m->nv, sk.dof_count() + 6);
  // MuJoCo's pair rule, on the model's bitmasks
  auto collide = [m](int a, int b) {
    return (m->geom_contype[a] & m->geom_conaffinity[b]) ||
           (m->geom_contype[b] & m->geom_conaffinity[a]);
  };
  const int ball = mj_name2id(m, mjOBJ_GEOM, "ball_geom");
  const int floor = mj_name2id(m, mjOBJ_GEOM, kFloorGeomName);
  const BodyMap map = make_body_map(sk, m);
  EXPECT_TRUE(collide(ball, floor));
  for (int b = 0; b < sk.size(); ++b) {
    EXPECT_TRUE(collide(ball, map.geom[b])) << sk[b].name;
    EXPECT_TRUE(collide(floor, map.geom[b])) << sk[b].name;
    for (int c = 0; c < sk.size(); ++c) EXPECT_FALSE(collide(map.geom[b], map.geom[c]));
  }
}

TEST(Mjcf, RejectsBrokenSkeletons) {
  const Skeleton good = make_character();
  Skeleton massless = good;
  massless.bodies[kShinL].mass = 0.0;
  EXPECT_THROW(make_mjcf(massless), std::invalid_argument);
  Skeleton two_roots = good;
  two_roots.bodies[kHead].parent = -1;
  EXPECT_THROW(make_mjcf(two_roots), std::invalid_argument);
  Skeleton child_first = good;
  child_first.bodies[kChest].parent = kHead;
  EXPECT_THROW(make_mjcf(child_first), std::invalid_argument);
  Skeleton duplicate = good;
  duplicate.bodies[kFootR].name = "foot_l";
  EXPECT_THROW(make_mjcf(duplicate), std::invalid_argument);
}

}  // namespace
}  // namespace kw
