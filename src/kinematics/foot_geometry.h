// The world corners of a foot's box and the lowest point of the feet: what touches the floor.
#pragma once

#include <array>

#include "kinematics/pose.h"

namespace kw {

// The 8 corners of a body's box geom in the world; the first 4 are its sole (bottom face).
std::array<Vec3, 8> box_corners(const Skeleton& skeleton, const GlobalPose& g, int body);

// The lower sole corner at each end of a foot's box (the heel end, -x, and the toe end, +x), m:
// level when the sole is flat; the foot's lowest point is the smaller.
struct SoleHeights {
  double heel, toe;
  double lowest() const { return heel < toe ? heel : toe; }
};
SoleHeights sole_heights(const Skeleton& skeleton, const GlobalPose& g, int foot);

// Lowest point (z) of both feet's boxes, m.
double lowest_foot_point(const Skeleton& skeleton, const GlobalPose& g);

}  // namespace kw
