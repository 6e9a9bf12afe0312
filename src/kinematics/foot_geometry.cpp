#include "kinematics/foot_geometry.h"

#include <algorithm>

#include "character/character.h"
#include "kinematics/forward_kinematics.h"

namespace kw {

std::array<Vec3, 8> box_corners(const Skeleton& skeleton, const GlobalPose& g, int body) {
  const Geom& box = skeleton[body].geom;
  std::array<Vec3, 8> c;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);  // i < 4: z = -1, the sole
    c[i] = body_point(g, body, box.from + corner.cwiseProduct(box.half_size));
  }
  return c;
}

SoleHeights sole_heights(const Skeleton& skeleton, const GlobalPose& g, int foot) {
  const auto c = box_corners(skeleton, g, foot);  // sole corners 0..3; odd: the toe end (+x)
  return {std::min(c[0].z(), c[2].z()), std::min(c[1].z(), c[3].z())};
}

double lowest_foot_point(const Skeleton& skeleton, const GlobalPose& g) {
  double z = 1e300;
  for (int foot : {kFootL, kFootR})
    for (const Vec3& c : box_corners(skeleton, g, foot)) z = std::min(z, c.z());
  return z;
}

}  // namespace kw
