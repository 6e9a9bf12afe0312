// Mirroring in the sagittal plane (docs/design.md §4): reflect in the world's x-z plane (the walk
// frame's sagittal plane: every reference walks along +x) and swap left and right bodies.
#pragma once

#include "kinematics/pose.h"

namespace kw {

// reflection of a rotation in the x-z plane: R -> M R M with M = diag(1, -1, 1)
inline Quat mirror_rotation(const Quat& q) {
  return Quat(q.w(), -q.x(), q.y(), -q.z());
}
inline Vec3 mirror_vector(const Vec3& v) {
  return {v.x(), -v.y(), v.z()};
}

Pose mirror_pose(const Skeleton& skeleton, const Pose& pose);

}  // namespace kw
