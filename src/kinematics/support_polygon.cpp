#include "kinematics/support_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kw {
namespace {

// z of (a - o) x (b - o): > 0 when o -> a -> b turns left
double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

Vec2 nearest_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - nearest_on_segment(p, a, b)).norm();
}

}  // namespace

std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  // lower hull left to right, then upper hull right to left; a point that does not turn left
  // is dropped
  std::vector<Vec2> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point is the first again
  return hull;
}

double distance_outside(const std::vector<Vec2>& hull, const Vec2& p) {
  if (hull.empty()) return std::numeric_limits<double>::infinity();
  if (hull.size() == 1) return (p - hull[0]).norm();
  const size_t n = hull.size();
  bool inside = n >= 3;
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % n];
    if (cross(a, b, p) < 0) inside = false;
    nearest = std::min(nearest, distance_to_segment(p, a, b));
  }
  return inside ? 0.0 : nearest;
}

Vec2 nearest_inside(const std::vector<Vec2>& hull, const Vec2& p, double margin) {
  if (hull.empty()) return p;
  const size_t n = hull.size();
  Vec2 centroid = Vec2::Zero();
  for (const Vec2& v : hull) centroid += v / static_cast<double>(n);
  if (n == 1) return hull[0];
  bool inside = n >= 3;
  Vec2 nearest = hull[0];
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % n];
    if (cross(a, b, p) < 0) inside = false;
    const Vec2 q = nearest_on_segment(p, a, b);
    if ((p - q).norm() < best) {
      best = (p - q).norm();
      nearest = q;
    }
  }
  if (inside || best < 1e-12) return p;
  const Vec2 in = centroid - nearest;
  const double d = in.norm();
  return d > 0 ? Vec2(nearest + std::min(margin, 0.5 * d) * in / d) : nearest;
}

}  // namespace kw
