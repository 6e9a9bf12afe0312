// The heading frame (docs/design.md §2, §7): origin below the pelvis on the floor plane's height 0,
// axes forward = the pelvis's forward (x) axis projected on the horizontal plane, up = world up,
// left = up x forward. The paper's P_z is along forward, P_x along left, P_y along up.
#pragma once

#include "core/conventions.h"

namespace kw {

struct HeadingFrame {
  Vec3 origin = Vec3::Zero();
  Quat rotation = Quat::Identity();  // yaw only: heading frame to world

  Vec3 forward() const { return rotation * kForward; }
  Vec3 left() const { return rotation * kLeft; }
  // world vector -> heading-frame coordinates (x forward, y left, z up)
  Vec3 to_local_vector(const Vec3& v) const { return rotation.conjugate() * v; }
  Vec3 to_local_point(const Vec3& p) const { return rotation.conjugate() * (p - origin); }
};

// yaw angle of a rotation's forward axis about world up, rad
double heading_angle(const Quat& orientation);
// yaw-only rotation of `orientation`'s heading
Quat heading_rotation(const Quat& orientation);
HeadingFrame heading_frame(const Vec3& pelvis_position, const Quat& pelvis_orientation);

}  // namespace kw
