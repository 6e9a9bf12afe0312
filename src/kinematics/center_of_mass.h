// Centres of mass: per body, the whole body, and the upper body (every body above the pelvis,
// docs/design.md §3), the quantity the paper parameterises (Lee & Kwon 2017, §4.1).
#pragma once

#include "kinematics/pose.h"

namespace kw {

Vec3 body_com(const Skeleton& skeleton, const GlobalPose& g, int body);
Vec3 whole_body_com(const Skeleton& skeleton, const GlobalPose& g);
Vec3 upper_body_com(const Skeleton& skeleton, const GlobalPose& g);
double upper_body_mass(const Skeleton& skeleton);

}  // namespace kw
