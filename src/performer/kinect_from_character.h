// A Kinect v2 body frame of the character itself: its pose seen by a virtual camera. The inverse
// of person_pose() up to the joints the camera cannot see; it makes the project's own
// performances (performance_script.h) and the synthetic recordings the tests calibrate on.
#pragma once

#include "character/skeleton.h"
#include "input/person_frame.h"
#include "kinematics/pose.h"

namespace kw {

// Where the virtual camera stands: `distance` in front of the world origin looking back at it
// (the person faces the camera), lens at `height`, pitched down by `tilt_deg`, turned by
// `roll_deg` about its viewing axis.
struct VirtualCamera {
  double distance = 2.6, height = 0.8;
  double tilt_deg = 8.0, roll_deg = 0.0;
  // world -> camera space (Kinect: x to the sensor's left, y up, z toward the person)
  Vec3 to_camera(const Vec3& world) const;
};

// The 25 joints of `pose` (all tracked) in `camera`'s space at time `t`.
PersonFrame kinect_frame(const Skeleton& skeleton, const Pose& pose, const VirtualCamera& camera,
                         double t);

}  // namespace kw
