#include "rollout/objective.h"

#include <gtest/gtest.h>

#include <thread>

#include "character/character.h"
#include "character/mjcf.h"
#include "motion/retarget.h"
#include "params/theta_file.h"
#include "reference/base_walk.h"
#include "support/test_data.h"

namespace kw {
namespace {

struct World {
  Skeleton sk = make_character();
  ModelPtr model = load_model(make_mjcf(sk));
  ReferenceMotion reference{sk, synthesize_base_walk(sk)};
};

World& world() {
  static World w;
  return w;
}

// The shipped default walks its base walk through the whole 20 s evaluation, both halves (the
// hand-tuned baseline did on the surging walk until the soles' contact patches resisted spin,
// docs/walking.md "The stance foot spins")
TEST(Objective, TheDefaultWalksTwentySecondsBothHalves) {
  World& w = world();
  const ReferenceMotion base(w.sk, load_motion_bvh(w.sk, test::project_data("base_walk.bvh")));
  const ThetaFile shipped = read_theta_file(test::project_data("theta/default.json"));
  ObjectiveOptions o;
  apply_controller_block(shipped.controller, o.rollout);
  const ObjectiveResult r = evaluate_objective(w.sk, w.model.get(), base, shipped.theta, o);
  for (const RolloutResult& h : r.halves) {
    EXPECT_FALSE(h.fell) << h.fall_reason << " at " << h.fall_time_s << " s";
    EXPECT_NEAR(h.seconds, 10.0, 1e-6);
    EXPECT_GT(h.distance_m, 0.8 * h.reference_distance_m);
  }
  EXPECT_EQ(r.E_balance, 0.0);
  EXPECT_LT(r.E, 2000.0);
}

// A fall anywhere makes E > 3000 (the paper's failure threshold).
TEST(Objective, AFallCostsMoreThanThreeThousand) {
  World& w = world();
  const Theta none = Theta::from_array({0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  ObjectiveOptions o;
  const ObjectiveResult r = evaluate_objective(w.sk, w.model.get(), w.reference, none, o);
  ASSERT_TRUE(r.fell());
  EXPECT_GT(r.E, 3000.0);
  // a fallen half stops at the fall
  EXPECT_LT(r.halves[0].seconds, o.half_seconds);
}

// Same inputs, same numbers; two threads give what one gives.
TEST(Objective, DeterministicAcrossRunsAndThreads) {
  World& w = world();
  RolloutOptions o;
  o.seconds = 3.0;
  const auto ref = std::make_shared<const ReferenceMotion>(w.reference);
  const RolloutResult a = run_rollout(w.sk, w.model.get(), ref, baseline_theta(), o);
  RolloutResult b, c;
  std::thread t1([&] { b = run_rollout(w.sk, w.model.get(), ref, baseline_theta(), o); });
  std::thread t2([&] { c = run_rollout(w.sk, w.model.get(), ref, baseline_theta(), o); });
  t1.join();
  t2.join();
  for (const RolloutResult* x : {&b, &c}) {
    EXPECT_EQ(x->track_error, a.track_error);
    EXPECT_EQ(x->distance_m, a.distance_m);
    EXPECT_EQ(x->physics_steps, a.physics_steps);
  }
}

// Only the named push acts from outside: with it the walk covers a different path.
TEST(Objective, APushIsAnOutsideForceThatChangesTheWalk) {
  World& w = world();
  const auto ref = std::make_shared<const ReferenceMotion>(w.reference);
  RolloutOptions o;
  o.seconds = 4.0;
  const RolloutResult calm = run_rollout(w.sk, w.model.get(), ref, baseline_theta(), o);
  o.push = parse_push("100,0.2,4", kLeft);
  const RolloutResult pushed = run_rollout(w.sk, w.model.get(), ref, baseline_theta(), o);
  EXPECT_NE(calm.track_error, pushed.track_error);
}

}  // namespace
}  // namespace kw
