// Tests for the run-time blend θ(P) (params/idw.h; Lee & Kwon 2017 §6): exact at table points, a
// convex inverse-distance blend between them, the mirrored lean, clamping to the grid's box.
#include "params/idw.h"

#include <gtest/gtest.h>

#include <cmath>

#include "params/test_table.h"

namespace kw {
namespace {

using test::make_test_table;
using test::theta_for;

void expect_theta_eq(const Theta& a, const Theta& b, double tol = 0.0) {
  const auto x = a.to_array(), y = b.to_array();
  for (int i = 0; i < Theta::kSize; ++i) EXPECT_NEAR(x[i], y[i], tol) << Theta::names()[i];
}

// At a table point the blend is that point's θ*, bit for bit.
TEST(Idw, ExactAtEveryTablePoint) {
  const ParamTable t = make_test_table();
  for (const TablePoint& p : t.points) {
    const auto got = blend_theta(t, p.effective_P).to_array();
    const auto want = p.theta.to_array();
    for (int i = 0; i < Theta::kSize; ++i) EXPECT_EQ(got[i], want[i]);
  }
}

// Between points: the Shepard formula over the 4 nearest, a convex combination of them.
TEST(Idw, ConvexInverseDistanceBlendOfTheFourNearest) {
  const ParamTable t = make_test_table();
  const ModulationParams q{0.03, -0.07, 0.12};
  // by hand: the 4 nearest grid points and weights 1/d²
  std::vector<std::pair<double, const TablePoint*>> near;
  for (const TablePoint& p : t.points)
    near.emplace_back((p.effective_P.vec() - q.vec()).norm(), &p);
  std::sort(near.begin(), near.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::array<double, Theta::kSize> want{};
  double wsum = 0;
  for (int k = 0; k < 4; ++k) {
    const double w = 1.0 / (near[k].first * near[k].first);
    const auto v = near[k].second->theta.to_array();
    for (int i = 0; i < Theta::kSize; ++i) want[i] += w * v[i];
    wsum += w;
  }
  const auto got = blend_theta(t, q).to_array();
  for (int i = 0; i < Theta::kSize; ++i) {
    EXPECT_NEAR(got[i], want[i] / wsum, 1e-12);
    // convex: within the range of the four neighbours
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < 4; ++k) {
      lo = std::min(lo, near[k].second->theta.to_array()[i]);
      hi = std::max(hi, near[k].second->theta.to_array()[i]);
    }
    EXPECT_GE(got[i], lo - 1e-12);
    EXPECT_LE(got[i], hi + 1e-12);
    EXPECT_GT(hi - lo, 0.0);  // the neighbours do differ: the test could fail
  }
}

// Halfway between two points only (a two-point table): the plain average.
TEST(Idw, MidpointOfTwoPointsIsTheirAverage) {
  ParamTable t = make_test_table();
  t.points = {t.points[0], t.points[1]};
  const ModulationParams a = t.points[0].effective_P, b = t.points[1].effective_P;
  const ModulationParams mid{(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2};
  const auto got = blend_theta(t, mid).to_array();
  const auto ta = t.points[0].theta.to_array(), tb = t.points[1].theta.to_array();
  for (int i = 0; i < Theta::kSize; ++i) EXPECT_NEAR(got[i], 0.5 * (ta[i] + tb[i]), 1e-12);
}

// A lean to the other side uses the θ of |P_x| (the optimiser evaluated the mirror too).
TEST(Idw, NegativePxUsesTheThetaOfItsMirror) {
  const ParamTable t = make_test_table();
  for (const ModulationParams p : {ModulationParams{0.07, -0.05, 0.03}, {0.2, -0.2, 0.2}}) {
    expect_theta_eq(blend_theta(t, {-p.x, p.y, p.z}), blend_theta(t, p));
    EXPECT_EQ(blend_query(t, {-p.x, p.y, p.z}).x, p.x);
  }
}

// Outside the optimised region P is clamped to its box: far out equals the box's face.
TEST(Idw, ClampedToTheGridBox) {
  const ParamTable t = make_test_table();
  const ModulationParams q = blend_query(t, {0.5, -0.6, 0.35});
  EXPECT_EQ(q.x, 0.2);
  EXPECT_EQ(q.y, -0.2);
  EXPECT_EQ(q.z, 0.2);
  expect_theta_eq(blend_theta(t, {0.5, -0.6, 0.35}), theta_for({0.2, -0.2, 0.2}));
  expect_theta_eq(blend_theta(t, {0.05, 0.3, -0.9}), blend_theta(t, {0.05, 0.0, -0.2}));
}

// Failed points are not blended, even at an exact hit; a table of failures is refused.
TEST(Idw, OnlySuccessfulPointsAreBlended) {
  ParamTable t = make_test_table();
  ParamTable without = t;
  without.points.erase(without.points.begin() + 7);
  TablePoint& failed = t.points[7];  // a grid point
  failed.success = false;
  failed.theta = Theta::from_array({9, 9, 9, 9, 9, 9, 9, 9, 9, 9});
  expect_theta_eq(blend_theta(t, failed.effective_P), blend_theta(without, failed.effective_P));
  for (TablePoint& p : t.points) p.success = false;
  EXPECT_THROW(blend_theta(t, {0, 0, 0}), std::invalid_argument);
}

// θ changes continuously: a query 1e-6 m from a point is within 1e-4 of its θ.
TEST(Idw, ContinuousNearAPoint) {
  const ParamTable t = make_test_table();
  const ModulationParams p = t.points[22].effective_P;
  expect_theta_eq(blend_theta(t, {p.x + 1e-6, p.y, p.z}), t.points[22].theta, 1e-4);
}

}  // namespace
}  // namespace kw
