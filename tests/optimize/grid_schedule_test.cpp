// Tests for the grid schedule (optimize/grid_schedule.h; Lee & Kwon 2017 §4.2): the paper's 45
// points, nearest-first order, the 0.8 scaling and the k1-NN initial mean.
#include "optimize/grid_schedule.h"

#include <gtest/gtest.h>

namespace kw {
namespace {

TablePoint done_point(const ModulationParams& p, double theta_value, bool success = true) {
  TablePoint t;
  t.requested_P = t.effective_P = p;
  std::array<double, Theta::kSize> v;
  v.fill(theta_value);
  t.theta = Theta::from_array(v);
  t.success = success;
  return t;
}

TEST(GridSchedule, PaperGridIsTheFortyFivePointsOfTheRanges) {
  const GridDefinition g = paper_grid();
  EXPECT_EQ(g.size(), 45);
  EXPECT_EQ(g.x, (std::vector<double>{0.0, 0.1, 0.2}));
  EXPECT_EQ(g.y, (std::vector<double>{-0.2, -0.1, 0.0}));
  EXPECT_EQ(g.z, (std::vector<double>{-0.2, -0.1, 0.0, 0.1, 0.2}));
  EXPECT_EQ(smoke_grid().size(), 3);
}

// Nearest the origin first; equal distances in grid order.
TEST(GridSchedule, OrderIsByDistanceFromTheOriginTiesInGridOrder) {
  const GridDefinition g = paper_grid();
  const std::vector<int> order = schedule_order(g);
  ASSERT_EQ(order.size(), 45u);
  EXPECT_EQ(g.point(order[0]).vec(), Vec3(0, 0, 0));
  // the four at 0.1 m: (0,-0.1,0), (0,0,-0.1), (0,0,0.1), (0.1,0,0), in grid order
  EXPECT_EQ(g.point(order[1]).vec(), Vec3(0, -0.1, 0));
  EXPECT_EQ(g.point(order[2]).vec(), Vec3(0, 0, -0.1));
  EXPECT_EQ(g.point(order[3]).vec(), Vec3(0, 0, 0.1));
  EXPECT_EQ(g.point(order[4]).vec(), Vec3(0.1, 0, 0));
  EXPECT_EQ(g.point(order[44]).vec().norm(), Vec3(0.2, -0.2, 0.2).norm());
  std::vector<bool> seen(45, false);
  for (size_t i = 0; i < order.size(); ++i) {
    seen[order[i]] = true;
    if (i > 0) EXPECT_LE(g.point(order[i - 1]).vec().norm(), g.point(order[i]).vec().norm());
  }
  for (bool s : seen) EXPECT_TRUE(s);
}

TEST(GridSchedule, StagesScaleTowardTheOriginByPointEight) {
  const ModulationParams p{0.2, -0.1, 0.2};
  EXPECT_EQ(stage_point(p, 0.8, 0).vec(), p.vec());
  EXPECT_NEAR((stage_point(p, 0.8, 2).vec() - 0.64 * p.vec()).norm(), 0.0, 1e-15);
}

TEST(GridSchedule, InitialMeanIsTheBaselineWithoutNeighbours) {
  EXPECT_EQ(knn_initial_mean({}, {0, 0, 0}, 4), baseline_theta().to_array());
  // failed points do not count
  EXPECT_EQ(knn_initial_mean({done_point({0, 0, 0}, 1.0, false)}, {0, 0, 0}, 4),
            baseline_theta().to_array());
}

// k-NN regression: the plain mean of the k1 = 4 nearest successful points' θ*.
TEST(GridSchedule, InitialMeanIsTheMeanOfTheFourNearest) {
  std::vector<TablePoint> done = {
      done_point({0, 0, 0}, 1.0),           done_point({0, 0, 0.1}, 2.0),
      done_point({0, 0, -0.1}, 3.0),        done_point({0.1, 0, 0}, 4.0),
      done_point({0.2, 0, 0.2}, 100.0),        // far: not among the 4 nearest
      done_point({0, 0, 0.05}, 50.0, false)};  // near but failed
  const auto m = knn_initial_mean(done, {0.0, 0.0, 0.02}, 4);
  for (double v : m) EXPECT_DOUBLE_EQ(v, (1.0 + 2.0 + 3.0 + 4.0) / 4);
  // with fewer than k1 successful points: their mean
  done.resize(2);
  for (double v : knn_initial_mean(done, {0, 0, 0.3}, 4)) EXPECT_DOUBLE_EQ(v, 1.5);
}

}  // namespace
}  // namespace kw
