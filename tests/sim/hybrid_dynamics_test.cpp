#include "sim/hybrid_dynamics.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <random>

#include "sim/fall_detector.h"
#include "sim/joint_tracking.h"
#include "sim/sim_world.h"

// Counting heap allocations: the test executable interposes malloc, which operator new and
// Eigen both reach. Only calls made while g_count_allocations is set are counted.
namespace {
std::atomic<long> g_allocations{0};
thread_local bool g_count_allocations = false;
}  // namespace
extern "C" void* __libc_malloc(size_t size);
extern "C" void* malloc(size_t size) {
  if (g_count_allocations) ++g_allocations;
  return __libc_malloc(size);
}

namespace kw {
namespace {

using test::SimWorld;

// the tracking target of the moving test pose at `sim`'s time
TrackingTarget moving_target(const SimWorld& w, double t) {
  const double dt = 1.0 / kPoseRateHz;
  return make_tracking_target(w.sk, w.moving(t - dt), w.moving(t), w.moving(t + dt), dt);
}

// largest |realised − desired| / max(1, |desired|) over the internal DoFs
double acceleration_error(const Simulation& sim, const Eigen::VectorXd& desired) {
  double worst = 0.0;
  for (int i : sim.internal_dofs())
    worst = std::max(
        worst, std::abs(sim.data()->qacc[i] - desired[i]) / std::max(1.0, std::abs(desired[i])));
  return worst;
}

void expect_root_unforced(const Simulation& sim) {
  const int root = sim.body_map().dof_adr[kPelvis];
  for (int k = 0; k < 6; ++k) ASSERT_EQ(sim.data()->qfrc_applied[root + k], 0.0) << k;
}

// limits too high to bind, so every prescribed acceleration must be realised
HybridDynamicsOptions unlimited(bool warmstart) {
  HybridDynamicsOptions o;
  o.ball_torque_limit = o.hinge_torque_limit = 1e6;
  o.warmstart_forward_solver = warmstart;
  return o;
}

TEST(HybridDynamics, RealisesPrescribedAccelerationsWhileStanding) {
  SimWorld w;
  for (bool warmstart : {true, false}) {
    SCOPED_TRACE(warmstart ? "warm-started forward solve" : "MuJoCo's own warm start");
    Simulation sim = w.simulation();
    HybridDynamics hd(sim, unlimited(warmstart));
    sim.reset(w.moving(0));
    Eigen::VectorXd qacc(w.m()->nv);
    int with_contact = 0;
    for (int s = 0; s < 450; ++s) {
      desired_accelerations(sim, moving_target(w, sim.time()), default_tracking_gains(), qacc);
      const HybridStepResult r = hd.step(sim, qacc);
      ASSERT_TRUE(r.converged) << "step " << s << " residual " << r.root_residual;
      ASSERT_LT(acceleration_error(sim, qacc), 1e-6) << "step " << s;
      expect_root_unforced(sim);
      with_contact += sim.foot_contact(Side::kLeft).normal_force > 0 &&
                      sim.foot_contact(Side::kRight).normal_force > 0;
    }
    // both feet carried weight throughout (the soles touch down in the first step), so contacts
    // took part in every solve
    EXPECT_GE(with_contact, 449);
    EXPECT_FALSE(check_fall(sim).fell) << check_fall(sim).text;
    test::expect_no_warnings(sim.data());
  }
}

TEST(HybridDynamics, WorksWithSparseJacobiansAndEllipticCones) {
  MjcfOptions elliptic;
  elliptic.cone = MjCone::kElliptic;
  for (const MjcfOptions& o : {default_mjcf_options(), elliptic}) {
    SimWorld w(o);
    // the same model with MuJoCo's sparse constraint Jacobian (dense by default below 60 DoFs)
    ModelPtr sparse(mj_copyModel(nullptr, w.m()));
    sparse->opt.jacobian = mjJAC_SPARSE;
    ASSERT_TRUE(mj_isSparse(sparse.get()));
    Simulation sim(w.sk, sparse.get());
    HybridDynamics hd(sim, unlimited(true));
    sim.reset(w.moving(0));
    Eigen::VectorXd qacc(w.m()->nv);
    int iterations = 0, worst = 0;
    for (int s = 0; s < 1800; ++s) {
      desired_accelerations(sim, moving_target(w, sim.time()), default_tracking_gains(), qacc);
      const HybridStepResult r = hd.step(sim, qacc);
      iterations += r.newton_iterations;
      worst = std::max(worst, r.newton_iterations);
      ASSERT_TRUE(r.converged) << "step " << s << " residual " << r.root_residual;
      ASSERT_LT(acceleration_error(sim, qacc), 1e-6) << "step " << s;
    }
    // Newton's quadratic convergence needs the elliptic cone's Hessian in H
    EXPECT_LE(iterations, 1.5 * 1800);
    EXPECT_LE(worst, 4);
    EXPECT_FALSE(check_fall(sim).fell) << check_fall(sim).text;
  }
}

TEST(HybridDynamics, RealisesPrescribedAccelerationsInTheAir) {
  SimWorld w;
  Simulation sim = w.simulation();
  HybridDynamics hd(sim, unlimited(true));
  sim.reset(Pose::rest(w.sk, Vec3(0, 0, 2.5)));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  Eigen::VectorXd qacc = Eigen::VectorXd::Zero(w.m()->nv);
  for (int s = 0; s < 200; ++s) {
    for (int i : sim.internal_dofs()) qacc[i] = u(rng);
    const HybridStepResult r = hd.step(sim, qacc);
    ASSERT_EQ(sim.data()->ncon, 0);
    ASSERT_TRUE(r.converged);
    ASSERT_LT(acceleration_error(sim, qacc), 1e-6) << "step " << s;
    expect_root_unforced(sim);
  }
  test::expect_no_warnings(sim.data());
}

TEST(HybridDynamics, NewtonNeedsAboutOneIterationPerStep) {
  SimWorld w;
  Simulation sim = w.simulation();
  HybridDynamics hd(sim);
  sim.reset(w.moving(0));
  Eigen::VectorXd qacc(w.m()->nv);
  int total = 0, worst = 0;
  const int steps = 900;
  for (int s = 0; s < steps; ++s) {
    desired_accelerations(sim, moving_target(w, sim.time()), default_tracking_gains(), qacc);
    const HybridStepResult r = hd.step(sim, qacc);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(r.root_residual, hd.options().root_tolerance);
    total += r.newton_iterations;
    worst = std::max(worst, r.newton_iterations);
  }
  EXPECT_LE(total, 1.5 * steps);
  EXPECT_LE(worst, 4);
}

TEST(HybridDynamics, TrackingTheRestPoseStandsForFiveSeconds) {
  SimWorld w;
  Simulation sim = w.simulation();
  HybridDynamics hd(sim);
  const Pose standing = w.standing();
  sim.reset(standing);
  const TrackingTarget target = static_tracking_target(standing);
  const TrackingGains gains = TrackingGains::critically_damped(30);
  Eigen::VectorXd qacc(w.m()->nv);
  double lowest = standing.root_position.z(), highest = lowest;
  while (sim.time() < 5.0) {
    desired_accelerations(sim, target, gains, qacc);
    const HybridStepResult r = hd.step(sim, qacc);
    ASSERT_EQ(r.torque_limit_hits, 0);
    const FallCheck c = check_fall(sim);
    ASSERT_FALSE(c.fell) << "at " << sim.time() << " s: " << c.text;
    lowest = std::min(lowest, sim.root_position().z());
    highest = std::max(highest, sim.root_position().z());
  }
  EXPECT_GT(lowest, standing.root_position.z() - 0.03);
  EXPECT_LT(highest, standing.root_position.z() + 0.03);
  EXPECT_LT(horizontal(sim.root_position() - standing.root_position).norm(), 0.03);
  test::expect_no_warnings(sim.data());
}

TEST(HybridDynamics, PerturbationsActOnTheBodyAndJointsStillTrack) {
  SimWorld w;
  Simulation pushed = w.simulation(), free = w.simulation();
  HybridDynamics hd(pushed, unlimited(true));
  const Pose standing = w.standing();
  pushed.reset(standing);
  free.reset(standing);
  const TrackingTarget target = static_tracking_target(standing);
  Eigen::VectorXd qacc(w.m()->nv);
  // a forward shove on the chest for 0.1 s
  const int chest = pushed.body_map().body[kChest];
  for (int s = 0; s < 90; ++s) {
    pushed.data()->xfrc_applied[6 * chest + 0] = 80.0;
    desired_accelerations(pushed, target, default_tracking_gains(), qacc);
    const HybridStepResult r = hd.step(pushed, qacc);
    ASSERT_TRUE(r.converged);
    ASSERT_LT(acceleration_error(pushed, qacc), 1e-6) << "step " << s;
    expect_root_unforced(pushed);
    desired_accelerations(free, target, default_tracking_gains(), qacc);
    hd.step(free, qacc);
  }
  // the push moved the body forward; it was not cancelled by a force on the root
  EXPECT_GT(pushed.center_of_mass().x() - free.center_of_mass().x(), 1e-3);
}

TEST(HybridDynamics, TorqueLimitsBindAndAreCounted) {
  SimWorld w;
  Simulation sim = w.simulation();
  HybridDynamicsOptions o;
  o.ball_torque_limit = 20.0;
  o.hinge_torque_limit = 10.0;
  o.torque_limit_scale.assign(w.sk.size(), 1.0);
  o.torque_limit_scale[kHead] = 0.1;
  HybridDynamics hd(sim, o);
  sim.reset(w.moving(0));
  Eigen::VectorXd qacc(w.m()->nv);
  int hits = 0;
  for (int s = 0; s < 90; ++s) {
    desired_accelerations(sim, moving_target(w, sim.time()), default_tracking_gains(), qacc);
    hits += hd.step(sim, qacc).torque_limit_hits;
    const Eigen::VectorXd& tau = hd.torques();
    const BodyMap& map = sim.body_map();
    for (int b = 1; b < w.sk.size(); ++b) {
      const double limit =
          (w.sk[b].joint == JointType::kBall ? 20.0 : 10.0) * o.torque_limit_scale[b];
      const int n = w.sk[b].joint == JointType::kBall ? 3 : 1;
      ASSERT_LE(tau.segment(map.dof_adr[b], n).norm(), limit * (1 + 1e-12)) << w.sk[b].name;
    }
    // what was applied is what is reported
    for (int i = 0; i < w.m()->nv; ++i) ASSERT_EQ(sim.data()->qfrc_applied[i], tau[i]);
  }
  EXPECT_GT(hits, 0);
}

TEST(HybridDynamics, RejectsModelsItCannotInvert) {
  MjcfOptions damped;
  damped.joint_damping = 0.5;
  SimWorld w1(damped);
  EXPECT_THROW(HybridDynamics{w1.simulation()}, std::invalid_argument);
  MjcfOptions rk4;
  rk4.integrator = MjIntegrator::kRk4;
  SimWorld w2(rk4);
  EXPECT_THROW(HybridDynamics{w2.simulation()}, std::invalid_argument);
}

// Compliant joints (JointCompliance): the law τ = τ̄ + k (q̈_desired − q̈) on the loaded legs.
class CompliantJoints : public ::testing::Test {
 protected:
  SimWorld w;
  Simulation sim = w.simulation();
  Eigen::VectorXd qacc{w.m()->nv};
  JointCompliance compliance{Eigen::VectorXd::Zero(w.m()->nv), Eigen::VectorXd::Zero(w.m()->nv)};

  // the DoFs of both legs' hips, knees and ankles
  std::vector<int> leg_dofs() const {
    std::vector<int> dofs;
    for (int b : {kThighL, kShinL, kFootL, kThighR, kShinR, kFootR}) {
      const int n = w.sk[b].joint == JointType::kBall ? 3 : 1;
      for (int k = 0; k < n; ++k) dofs.push_back(sim.body_map().dof_adr[b] + k);
    }
    return dofs;
  }
};

TEST_F(CompliantJoints, AStiffCompliantJointIsThePrescribedOne) {
  // k far above any inertia: the step is the prescribed one up to k's ratio
  Simulation prescribed = w.simulation();
  HybridDynamics hd(sim, unlimited(true)), hd_prescribed(prescribed, unlimited(true));
  sim.reset(w.moving(0));
  prescribed.reset(w.moving(0));
  for (int i : leg_dofs()) compliance.inertia[i] = 1e5;
  for (int s = 0; s < 300; ++s) {
    desired_accelerations(prescribed, moving_target(w, prescribed.time()), default_tracking_gains(),
                          qacc);
    compliance.torque = hd_prescribed.torques();  // the torque the joints applied last
    hd_prescribed.step(prescribed, qacc);
    // the residual's rounding grows with k: looser than the prescribed step's 1e-9
    ASSERT_LT(hd.step(sim, qacc, &compliance).root_residual, 1e-6) << s;
    ASSERT_LT(acceleration_error(sim, qacc), 1e-3) << s;
    expect_root_unforced(sim);
  }
  EXPECT_LT((sim.qpos() - prescribed.qpos()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST_F(CompliantJoints, EachObeysItsLawAndTheRootStaysUnforced) {
  HybridDynamics hd(sim, unlimited(true));
  sim.reset(w.moving(0));
  const std::vector<int> legs = leg_dofs();
  for (int i : legs) compliance.inertia[i] = 0.5;
  double worst_deviation = 0.0;
  for (int s = 0; s < 300; ++s) {
    desired_accelerations(sim, moving_target(w, sim.time()), default_tracking_gains(), qacc);
    // a slow torque 20 N m off the one applied: the joints must yield to it
    compliance.torque = hd.torques();
    for (int i : legs) compliance.torque[i] += 20.0;
    const HybridStepResult r = hd.step(sim, qacc, &compliance);
    ASSERT_TRUE(r.converged) << "step " << s << " residual " << r.root_residual;
    expect_root_unforced(sim);
    for (int i : legs) {
      const double law =
          compliance.torque[i] + compliance.inertia[i] * (qacc[i] - sim.data()->qacc[i]);
      ASSERT_NEAR(hd.torques()[i], law, 1e-6) << "DoF " << i << " step " << s;
      worst_deviation = std::max(worst_deviation, std::abs(sim.data()->qacc[i] - qacc[i]));
    }
    // the other joints are still prescribed
    for (int i : sim.internal_dofs())
      if (compliance.inertia[i] == 0.0) ASSERT_NEAR(sim.data()->qacc[i], qacc[i], 1e-6) << i;
  }
  // the legs did yield: not realised exactly
  EXPECT_GT(worst_deviation, 1.0);
}

TEST_F(CompliantJoints, LoadedLegsAroundTheirOwnTorqueStandFiveSeconds) {
  // τ̄ = the low-passed applied torque (rollout/leg_compliance.h): standing holds. The slow
  // torque's stiffness is k·Dt/T, so k must be large enough that the ankles hold the body against
  // gravity's toppling (m g L ≈ 640 N m/rad): k = 0.5, 1 and 2 collapse, 5 sways, 10 stands
  HybridDynamics hd(sim);
  sim.reset(w.standing());
  const TrackingTarget still = static_tracking_target(w.standing());
  const std::vector<int> legs = leg_dofs();
  const double k = 10.0;
  for (int s = 0; s < 4500; ++s) {
    if (s > 0)
      for (int i : legs) compliance.inertia[i] = k;
    desired_accelerations(sim, still, default_tracking_gains(), qacc);
    ASSERT_TRUE(hd.step(sim, qacc, &compliance).converged) << s;
    compliance.torque +=
        (s == 0 ? 1.0 : sim.timestep() / 0.05) * (hd.torques() - compliance.torque);
  }
  EXPECT_FALSE(check_fall(sim).fell) << check_fall(sim).text;
  EXPECT_NEAR(sim.root_position().z(), w.standing().root_position.z(), 0.01);
  EXPECT_LT(sim.qvel().cwiseAbs().maxCoeff(), 0.05);
}

TEST(HybridDynamics, AStepAllocatesNoHeapMemory) {
  SimWorld w;
  Simulation sim = w.simulation();
  HybridDynamics hd(sim);
  sim.reset(w.moving(0));
  const TrackingTarget target = moving_target(w, 0.0);
  Eigen::VectorXd qacc(w.m()->nv);
  g_allocations = 0;
  g_count_allocations = true;
  for (int s = 0; s < 100; ++s) {
    desired_accelerations(sim, target, default_tracking_gains(), qacc);
    hd.step(sim, qacc);
    check_fall(sim);
  }
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);

  // nor with compliant joints (their system size is factorised once, in the constructor)
  JointCompliance c{Eigen::VectorXd::Zero(w.m()->nv), Eigen::VectorXd::Zero(w.m()->nv)};
  c.inertia[sim.body_map().dof_adr[kShinL]] = 1.0;
  hd.step(sim, qacc, &c);
  g_allocations = 0;
  g_count_allocations = true;
  for (int s = 0; s < 100; ++s) {
    desired_accelerations(sim, target, default_tracking_gains(), qacc);
    hd.step(sim, qacc, &c);
  }
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);

  // the counter does count: a vector allocates
  g_count_allocations = true;
  std::vector<double>* v = new std::vector<double>(100);
  g_count_allocations = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 1);
}

}  // namespace
}  // namespace kw
