// The walker's start (rollout/walker.h) with and without the feed-forward mends.
#include "rollout/walker.h"

#include <gtest/gtest.h>

#include "character/character.h"
#include "character/mjcf.h"
#include "kinematics/foot_geometry.h"
#include "kinematics/forward_kinematics.h"
#include "params/content_hash.h"
#include "reference/base_walk.h"

namespace kw {
namespace {

struct World {
  Skeleton sk = make_character();
  ModelPtr model = load_model(make_mjcf(sk));
  Motion base = synthesize_base_walk(sk);
};

World& world() {
  static World w;
  return w;
}

// the base walk with its root `dz` higher in every frame
std::shared_ptr<const ReferenceMotion> raised_walk(double dz) {
  Motion m = world().base;
  for (Pose& p : m.frames) p.root_position.z() += dz;
  return std::make_shared<const ReferenceMotion>(world().sk, m);
}

RolloutOptions with_mends(const FeedforwardMends& mends) {
  RolloutOptions o;
  o.controller.mends = mends;
  return o;
}

double start_height_of_lowest_sole_point(const RolloutOptions& o, double dz) {
  World& w = world();
  Walker walker(w.sk, w.model.get(), raised_walk(dz), o);
  return lowest_foot_point(w.sk, forward_kinematics(w.sk, walker.simulation().pose()));
}

TEST(Walker, StartsWithTheLowestSoleCornerOnTheFloor) {
  // legacy: a reference 3 cm up starts 3 cm in the air (the CMU walk started 15.5 mm inside)
  const double legacy = start_height_of_lowest_sole_point({}, 0.03);
  EXPECT_GT(legacy, 0.025);
  FeedforwardMends m;
  m.start_on_floor = true;
  for (double dz : {0.03, -0.015, 0.0})
    EXPECT_NEAR(start_height_of_lowest_sole_point(with_mends(m), dz), 0.0, 1e-9) << dz;
}

// a reset after a fall in live play starts on the reference as the controller tracks it (the
// person's knee bend and arms), not upright against a lowered reference
TEST(Walker, AResetStartsOnTheEditedReference) {
  World& w = world();
  const auto ref = raised_walk(0.0);
  Walker walker(w.sk, w.model.get(), ref);
  walker.set_reference_edit([](Pose& p) {
    p.rotations[kUpperArmL] = Quat::Identity();
    p.root_position.z() -= 0.05;
  });
  walker.reset(0);
  const Pose start = walker.simulation().pose();
  EXPECT_NEAR(start.root_position.z(), ref->frame(0).root_position.z() - 0.05, 1e-9);
  EXPECT_LT(start.rotations[kUpperArmL].angularDistance(Quat::Identity()), 1e-6);
}

TEST(Walker, StartVelocityIsTheSecondOrderRate) {
  World& w = world();
  const auto ref = raised_walk(0.0);
  const Vec3 p0 = ref->frame(0).root_position, p1 = ref->frame(1).root_position,
             p2 = ref->frame(2).root_position;
  const double fps = ref->fps();
  const Vec3 second_order = (-3.0 * p0 + 4.0 * p1 - p2) * fps / 2.0;
  const Vec3 forward = (p1 - p0) * fps;
  ASSERT_GT((second_order - forward).norm(), 0.01);  // the two differ on this walk
  Walker legacy(w.sk, w.model.get(), ref, {});
  EXPECT_LT((legacy.simulation().root_linear_velocity() - forward).norm(), 1e-9);
  FeedforwardMends m;
  m.first_frame_rates = true;
  Walker mended(w.sk, w.model.get(), ref, with_mends(m));
  // (p1 − p(−1)) / 2Δt with p(−1) on the quadratic through p0..p2
  EXPECT_LT((mended.simulation().root_linear_velocity() - second_order).norm(), 1e-9);
}

// Two walkers from the same inputs take the same steps, bit for bit (STYLE: determinism); that
// the legacy walk is unchanged by the mends' code is checked by the E of `walk --json` (215.81,
// docs/walking.md) and the objective tests.
TEST(Walker, LegacyStepsAreDeterministic) {
  World& w = world();
  const auto ref = raised_walk(0.0);
  Walker a(w.sk, w.model.get(), ref, {}), b(w.sk, w.model.get(), ref, {});
  for (int k = 0; k < 15; ++k) {
    a.step(baseline_theta());
    b.step(baseline_theta());
  }
  EXPECT_EQ(a.simulation().qpos(), b.simulation().qpos());
}

// With the floor measured, every physics step counts as flight, single or double support, and the
// peak torque is the larger of the two supported peaks or a flight step's
TEST(Walker, TorquePeaksSplitBySupport) {
  World& w = world();
  RolloutOptions o;
  o.measure_floor_force = true;
  Walker walker(w.sk, w.model.get(), raised_walk(0.0), o);
  long double_support = 0, airborne = 0;
  double peak = 0.0, two = 0.0, one = 0.0;
  for (int k = 0; k < 30; ++k) {
    const WalkerFrame f = walker.step(baseline_theta());
    double_support += f.double_support_steps;
    airborne += f.airborne_steps;
    peak = std::max(peak, f.peak_torque);
    two = std::max(two, f.peak_torque_double_support);
    one = std::max(one, f.peak_torque_single_support);
  }
  // the first second of the base walk: two heel strikes, each followed by double support
  EXPECT_GT(double_support, 0);
  EXPECT_LT(double_support + airborne, 30 * 30);
  EXPECT_GT(two, 0.0);
  EXPECT_GT(one, 0.0);
  EXPECT_LE(std::max(two, one), peak);
  if (airborne == 0) EXPECT_EQ(std::max(two, one), peak);
}

}  // namespace
}  // namespace kw

namespace kw {
namespace {

// Box2D-style determinism: the state after 2 s of the default (legacy) walk with the baseline θ,
// hashed bit for bit. A change that moves any figure of docs/ moves this hash; a refactor must
// not. (Measured on this project's build: Release, GCC 12, x86-64; if the hash changes on purpose,
// print the new one with the failure message and update it together with the docs' figures.)
TEST(Walker, GoldenStateAfterTwoSecondsOfTheDefaultWalk) {
  World& w = world();
  Walker walker(w.sk, w.model.get(), raised_walk(0.0), {});
  for (int k = 0; k < 60; ++k) ASSERT_FALSE(walker.step(baseline_theta()).fell);
  const Simulation& sim = walker.simulation();
  std::string bytes(reinterpret_cast<const char*>(sim.data()->qpos),
                    sizeof(double) * sim.model()->nq);
  bytes.append(reinterpret_cast<const char*>(sim.data()->qvel), sizeof(double) * sim.model()->nv);
  EXPECT_EQ(hash_hex(fnv1a_64(bytes)), "8599e05b83bb173f") << "the 2 s state changed";
}

}  // namespace
}  // namespace kw
