// Analytic two-link leg IK (docs/design.md §7, Lee & Kwon 2017 §4.1): places the ankle joint and
// orients the foot, the tool that lowers the pelvis by P_y while the feet stay where they were.
//
// Method: the classic analytic limb solver (e.g. Tolani, Goswami & Badler 2000, "Real-time inverse
// kinematics techniques for anthropomorphic limbs"; Kulpa & Multon's two-bone IK): the knee angle
// follows from the hip-ankle distance by the law of cosines, then the hip turns by the minimal
// rotation that takes the current hip->ankle vector onto the hip->target vector, which keeps the
// knee's swivel about the hip-ankle line close to the one the pose had.
#pragma once

#include "character/character.h"
#include "kinematics/pose.h"

namespace kw {

// World position of the leg's ankle joint (the foot body's frame origin) in `pose`.
Vec3 ankle_position(const Skeleton& skeleton, const Pose& pose, const Leg& leg);

// Moves `leg` of `pose` so that its ankle joint lands at `ankle_target` (world) and the foot's
// global orientation equals `foot_orientation`. Changes only the local rotations of the hip
// (leg.thigh, ball), the knee (leg.shin, hinge: stored as a rotation about its axis, flexion
// within [max(0, range_min), range_max]) and the ankle (leg.foot); the pelvis and everything else
// stay. Returns false when the target is out of reach: the leg is then straightened (too far) or
// bent to its knee limit (too near) and pointed at the target, the foot still oriented exactly.
bool solve_leg_ik(const Skeleton& skeleton, Pose& pose, const Leg& leg, const Vec3& ankle_target,
                  const Quat& foot_orientation);

}  // namespace kw
