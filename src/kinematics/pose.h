// A pose of the character: root position and one rotation per body (skeleton.h conventions).
#pragma once

#include <vector>

#include "character/skeleton.h"

namespace kw {

struct Pose {
  Vec3 root_position = Vec3::Zero();  // world position of the root (pelvis) frame, m
  std::vector<Quat> rotations;        // [0]: root in the world; others: relative to the parent

  // the rest pose with the root at `root_position`
  static Pose rest(const Skeleton& skeleton, const Vec3& root_position = Vec3::Zero());
};

// Body positions and orientations in the world.
struct GlobalPose {
  std::vector<Vec3> positions;     // joint (body frame origin) positions, m
  std::vector<Quat> orientations;  // body frame orientations
};

// Hinge joints store a rotation about their axis; these convert to and from the angle.
Quat hinge_rotation(const Vec3& axis, double angle);
// signed angle in (-pi, pi] of the twist of q about axis (the part of q a hinge can realise)
double hinge_angle(const Quat& q, const Vec3& axis);
// replaces every hinge's rotation by its twist about the hinge axis
void project_to_hinges(const Skeleton& skeleton, Pose& pose);

// Sets `body`'s local rotation so that its world orientation is `desired` under a parent whose
// world orientation is `parent_world` (the feedback rules' targets, docs/design.md §5).
inline void set_world_orientation(Pose& pose, int body, const Quat& parent_world,
                                  const Quat& desired) {
  pose.rotations[body] = (parent_world.conjugate() * desired).normalized();
}

// Interpolation: root position linear, rotations by slerp (shortest path), 0 <= t <= 1.
Pose interpolate(const Pose& a, const Pose& b, double t);

// The pose one frame before p0 on the quadratic through p0, p1, p2 (equally spaced frames): root
// 3p0 − 3p1 + p2; each rotation q0 · Exp(−(2a − b)) with
// a = log(q0⁻¹ q1), b = log(q1⁻¹ q2) (local frames). Central differences at p0 through it are the
// second-order one-sided differences: ω = (3a − b) / 2Δt, ω̇ = (b − a) / Δt².
Pose extrapolate_before(const Pose& p0, const Pose& p1, const Pose& p2);

}  // namespace kw
