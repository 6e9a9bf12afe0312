// The support polygon of a standing or walking body: the convex hull, on the floor plane, of the
// points of its feet that touch the floor; and how far a point (a centre of pressure) lies outside
// it.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace kw {

using Vec2 = Eigen::Vector2d;

// The convex hull of `points`, counter-clockwise, without collinear points (Andrew's monotone
// chain). Fewer than three distinct points give those points (a segment, a point or nothing).
std::vector<Vec2> convex_hull(std::vector<Vec2> points);

// Distance from `p` to the convex polygon `hull` (counter-clockwise, as convex_hull returns it):
// 0 inside or on the boundary. A degenerate hull (a segment or a point) has no inside: the
// distance to it. An empty hull gives infinity.
double distance_outside(const std::vector<Vec2>& hull, const Vec2& p);

// `p` if it lies inside the convex polygon `hull` (or on it, for a segment or a point); else the
// nearest point of the hull moved `margin` towards the hull's centroid (at most halfway there),
// so that it lies inside rather than on the edge. An empty hull gives p.
Vec2 nearest_inside(const std::vector<Vec2>& hull, const Vec2& p, double margin = 0.0);

}  // namespace kw
