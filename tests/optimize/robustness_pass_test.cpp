// Tests for the robustness pass (optimize/robustness_pass.h) on a synthetic objective whose
// optimum at P differs from the one that also suits P's neighbours: the score sums every
// reference, the order is nearest first within the radius, θ* is replaced only by a θ that is
// better on the sum and still walks P, and the pass is deterministic.
#include "optimize/robustness_pass.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace kw {
namespace {

// E(P, θ) = 100 + 1000·‖θ − target(P)‖², target = θ_base + 10·(P_x + P_y + P_z): each P has
// its own optimum and the sum over nearby P is best between them; `fall_at_p`: every θ but
// θ_base falls at P = 0 (E 5000)
class NearbyEvaluator : public GenerationEvaluator {
 public:
  bool fall_at_p = false;
  std::vector<ModulationParams> asked;
  std::vector<double> evaluate(const ModulationParams& p,
                               const std::vector<Theta>& candidates) override {
    asked.push_back(p);
    std::vector<double> e;
    const auto base = baseline_theta().to_array();
    for (const Theta& t : candidates) {
      const auto v = t.to_array();
      double d2 = 0.0;
      bool is_base = true;
      for (int i = 0; i < Theta::kSize; ++i) {
        const double target = base[i] + 10.0 * (p.x + p.y + p.z);
        d2 += (v[i] - target) * (v[i] - target);
        is_base = is_base && v[i] == base[i];
      }
      const bool at_origin = p.vec().norm() == 0.0;
      e.push_back(fall_at_p && at_origin && !is_base ? 5000.0 : 100.0 + 1000.0 * d2);
    }
    return e;
  }
};

TablePoint point_at(int grid_index, ModulationParams p, bool success = true) {
  TablePoint t;
  t.grid_index = grid_index;
  t.requested_P = p;
  t.effective_P = p;
  t.theta = baseline_theta();
  t.E = 100.0;
  t.success = success;
  return t;
}

RobustnessSettings quick_settings() {
  RobustnessSettings s;
  s.offsets = {{0.01, 0.0, 0.0}, {0.0, 0.0, 0.01}};
  s.lambda = 8;
  s.sigma0 = 0.05;
  s.iterations = 12;
  return s;
}

TEST(RobustnessPass, ScoresSumEveryReference) {
  NearbyEvaluator ev;
  const std::vector<ModulationParams> offsets = {{0.01, 0, 0}, {0, -0.02, 0}};
  const std::vector<double> s =
      robust_scores(ev, {0.1, 0.0, 0.0}, offsets, {baseline_theta(), baseline_theta()});
  ASSERT_EQ(ev.asked.size(), 3u);
  EXPECT_NEAR(ev.asked[1].x, 0.11, 1e-12);
  EXPECT_NEAR(ev.asked[2].y, -0.02, 1e-12);
  // θ_base is 1 (P = 0.1), 1.1 and 0.8 away in every gain: 3·100 + 1000·10·(1 + 1.21 + 0.64)
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0], 300.0 + 10000.0 * (1.0 + 1.21 + 0.64), 1e-6);
  EXPECT_EQ(s[0], s[1]);
}

TEST(RobustnessPass, OrderIsNearestFirstWithinTheRadiusAndSkipsFailures) {
  ParamTable t;
  t.points = {point_at(0, {0.1, 0, 0}), point_at(1, {0, 0, 0}), point_at(2, {0, 0, 0.05}),
              point_at(3, {0, 0, 0.01}, false), point_at(4, {0.2, -0.2, 0.2})};
  EXPECT_EQ(robustness_order(t, 1.0), (std::vector<int>{1, 2, 0, 4}));
  EXPECT_EQ(robustness_order(t, 0.06), (std::vector<int>{1, 2}));
  EXPECT_TRUE(robustness_order(t, -1.0).empty());
}

TEST(RobustnessPass, ReplacesThetaByOneBetterOnTheSum) {
  NearbyEvaluator ev;
  TablePoint p = point_at(7, {0, 0, 0});
  const RobustnessSettings s = quick_settings();
  const RefinedPoint r = refine_point(p, ev, s);
  EXPECT_EQ(r.grid_index, 7);
  EXPECT_EQ(r.iterations, s.iterations);
  // θ_base is the optimum at P only: 0.1 off in every gain at the two offsets
  EXPECT_NEAR(r.E_robust_before, 300.0 + 2 * 1000.0 * 10 * 0.01, 1e-6);
  EXPECT_TRUE(r.replaced);
  EXPECT_LT(r.E_robust_after, r.E_robust_before);
  // the point's E is the new θ's at P, and it moved toward the neighbours' optima
  EXPECT_GT(p.E, 100.0);
  EXPECT_GT(p.theta.to_array()[0], baseline_theta().to_array()[0]);
  // 12 generations of 8 (one more with θ*) on 3 references, and the final check at P
  EXPECT_EQ(r.evaluations, (12 * 8 + 1) * 3 + 1);
  // the table's θ now comes from the pass: its attempt, marked, agreeing with the point
  ASSERT_EQ(p.attempts.size(), 1u);
  EXPECT_TRUE(p.attempts[0].robustness_pass);
  EXPECT_EQ(p.attempts[0].E, p.E);
  EXPECT_EQ(p.attempts[0].evaluations, r.evaluations);
  const PointAttempt back = point_attempt_from_json(to_json(p.attempts[0]), "t.json", "a");
  EXPECT_TRUE(back.robustness_pass);
  EXPECT_FALSE(to_json(PointAttempt{}).contains("robustness_pass"));  // older files unchanged
}

TEST(RobustnessPass, KeepsThetaStarWhenTheBetterSumFallsAtP) {
  NearbyEvaluator ev;
  ev.fall_at_p = true;
  RobustnessSettings s = quick_settings();
  s.failure_E = 3000.0;
  // every θ but θ* falls at P, yet the sum is soon lower: 5000 + less than 3·90100 (θ* is 3
  // away from the offsets' optimum in every gain)
  s.offsets = {{0.3, 0.0, 0.0}, {0.3, 0.0, 0.0}, {0.3, 0.0, 0.0}};
  TablePoint p = point_at(3, {0, 0, 0});
  const RefinedPoint r = refine_point(p, ev, s);
  EXPECT_FALSE(r.replaced);
  // the better sum was found and checked at P (the last evaluation)
  EXPECT_EQ(r.evaluations, (12 * 8 + 1) * 4 + 1);
  EXPECT_EQ(r.E_robust_after, r.E_robust_before);
  EXPECT_EQ(p.theta.to_array(), baseline_theta().to_array());
  EXPECT_EQ(p.E, 100.0);
  EXPECT_TRUE(p.attempts.empty());
}

TEST(RobustnessPass, SameSeedSameResultOtherSeedOther) {
  const auto run = [](std::uint64_t seed) {
    NearbyEvaluator ev;
    RobustnessSettings s = quick_settings();
    s.seed = seed;
    TablePoint p = point_at(5, {0, 0, 0});
    refine_point(p, ev, s);
    return p.theta.to_array();
  };
  EXPECT_EQ(run(1), run(1));
  EXPECT_NE(run(1), run(2));
}

TEST(RobustnessPass, RecordsRoundTripAndBadOnesAreRefused) {
  RefinedPoint r{4, 9711.0, 904.8, true, 25, 2401, 812.5};
  const RefinedPoint back = refined_point_from_json(to_json(r), "t.json", "points[0]");
  EXPECT_EQ(to_json(back), to_json(r));
  nlohmann::json bad = to_json(r);
  bad["E_robust_after"] = "x";
  EXPECT_THROW(refined_point_from_json(bad, "t.json", "points[0]"), InputError);
  bad = to_json(r);
  bad.erase("replaced");
  EXPECT_THROW(refined_point_from_json(bad, "t.json", "points[0]"), InputError);
  // every point: no radius, written as null
  EXPECT_TRUE(to_json(RobustnessSettings{})["radius_m"].is_null());
}

}  // namespace
}  // namespace kw
