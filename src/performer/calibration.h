// Calibration on the first ~1 s of a performance, while the person stands upright
// (docs/design.md §9): the camera's up direction and the floor (cameras are often tilted), which
// way the person faces, the standing pelvis height and the leg length that scales the person to the
// character.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "character/skeleton.h"
#include "core/conventions.h"
#include "input/person_frame.h"

namespace kw {

struct Calibration {
  // camera space -> character world (z up, x the way the person faced, y their left), metres of
  // the person; then `scale` turns the person's metres into the character's
  Quat camera_to_world = Quat::Identity();
  Vec3 origin = Vec3::Zero();  // camera-space point that maps to the world origin (the floor
                               // under the standing pelvis)
  double scale = 1.0;          // character leg length / person leg length
  double standing_pelvis_height = 0.0;  // person's spine base above the floor, m (the person's)
  double leg_length = 0.0;              // person's hip-knee-ankle length, m
  double tilt_deg = 0.0;                // angle between the camera's y axis and the found up
  int frames_used = 0;
  bool legs_tracked = true;  // false: floor and leg length estimated from the trunk instead

  // a camera-space point in the character's world, scaled to the character
  Vec3 to_world(const Vec3& camera_point) const {
    return scale * (camera_to_world * (camera_point - origin));
  }
};

struct CalibrationOptions {
  double seconds = 1.0;  // the standing span at the start
  int min_frames = 5;    // frames with the trunk tracked needed within it
};

// Calibrates on the frames within the first `seconds` of `frames` that see a body with its trunk
// tracked, scaling the person to `skeleton`'s legs. Throws std::invalid_argument (saying why)
// when too few usable frames exist.
Calibration calibrate(const std::vector<PersonFrame>& frames, const Skeleton& skeleton,
                      const CalibrationOptions& options = {});

// The hip-to-ankle length of the character's legs in the rest pose, m.
double character_leg_length(const Skeleton& skeleton);

}  // namespace kw
