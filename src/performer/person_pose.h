// The person's pose in the character's world (docs/design.md §9): calibrated joint positions and,
// from the bone directions, the global orientation the person gives each upper-body segment of the
// character (the character's rest pose stands upright facing +x with the arms hanging, so a
// segment's rest axes are the world axes).
#pragma once

#include <array>

#include "character/character.h"
#include "input/person_frame.h"
#include "performer/calibration.h"

namespace kw {

struct PersonPose {
  std::array<Vec3, kJointCount> joints;  // world, scaled to the character
  bool upper_body_tracked = false;       // trunk, shoulders, elbows and wrists all seen
  // world orientations of the person's pelvis and upper-body segments, indexed by BodyId (only
  // kPelvis..kForearmR are set)
  std::array<Quat, kBodyCount> orientation;
  double pelvis_height = 0.0;  // spine base above the floor, character metres
};

PersonPose person_pose(const PersonFrame& frame, const Calibration& calibration);

// The rotation that takes the rest axes (a, b) to the directions (A, B): a onto A exactly, b onto
// B's part orthogonal to A. Falls back to the smallest rotation of a onto A when B is parallel to
// A.
Quat segment_orientation(const Vec3& a, const Vec3& A, const Vec3& b, const Vec3& B);

}  // namespace kw
