#include "kinematics/support_polygon.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kw {
namespace {

TEST(SupportPolygon, HullOfASquareWithInnerAndCollinearPointsIsItsCorners) {
  const std::vector<Vec2> hull = convex_hull(
      {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}, {1, 0.5}, {0, 0}, {0.2, 0.7}});
  ASSERT_EQ(hull.size(), 4u);
  // counter-clockwise from the lowest-left point
  EXPECT_EQ(hull[0], Vec2(0, 0));
  EXPECT_EQ(hull[1], Vec2(1, 0));
  EXPECT_EQ(hull[2], Vec2(1, 1));
  EXPECT_EQ(hull[3], Vec2(0, 1));
}

TEST(SupportPolygon, DistanceIsZeroInsideAndToTheNearestEdgeOutside) {
  const std::vector<Vec2> hull = convex_hull({{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  EXPECT_EQ(distance_outside(hull, Vec2(1, 0.5)), 0.0);
  EXPECT_EQ(distance_outside(hull, Vec2(2, 0.5)), 0.0);  // on the boundary
  EXPECT_NEAR(distance_outside(hull, Vec2(1, -0.3)), 0.3, 1e-12);
  EXPECT_NEAR(distance_outside(hull, Vec2(3, 2)), std::sqrt(2.0), 1e-12);  // nearest a corner
}

TEST(SupportPolygon, DegenerateHullsHaveNoInside) {
  const std::vector<Vec2> segment = convex_hull({{0, 0}, {1, 0}, {0.5, 0}});
  ASSERT_EQ(segment.size(), 2u);
  EXPECT_NEAR(distance_outside(segment, Vec2(0.5, 0.2)), 0.2, 1e-12);
  EXPECT_EQ(distance_outside(segment, Vec2(0.5, 0)), 0.0);
  EXPECT_TRUE(std::isinf(distance_outside({}, Vec2(0, 0))));
}

TEST(SupportPolygon, NearestInsideKeepsInsidePointsAndPullsOutsideOnesInByTheMargin) {
  const std::vector<Vec2> hull = convex_hull({{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  EXPECT_EQ(nearest_inside(hull, Vec2(1.5, 0.5), 0.1), Vec2(1.5, 0.5));
  // below the bottom edge: onto it at x = 1.8, then 0.1 towards the centroid (1, 0.5)
  const Vec2 q = nearest_inside(hull, Vec2(1.8, -0.4), 0.1);
  const Vec2 in = (Vec2(1, 0.5) - Vec2(1.8, 0)).normalized();
  EXPECT_NEAR((q - (Vec2(1.8, 0) + 0.1 * in)).norm(), 0.0, 1e-12);
  EXPECT_EQ(distance_outside(hull, q), 0.0);
  // a segment (a foot on its heel edge): the nearest point on it, pulled towards its middle
  const std::vector<Vec2> edge = convex_hull({{0, -0.05}, {0, 0.05}});
  const Vec2 e = nearest_inside(edge, Vec2(0.3, 0.2), 0.01);
  EXPECT_NEAR(e.x(), 0.0, 1e-12);
  EXPECT_NEAR(e.y(), 0.04, 1e-12);
  EXPECT_EQ(nearest_inside({}, Vec2(3, 4)), Vec2(3, 4));
}

}  // namespace
}  // namespace kw
