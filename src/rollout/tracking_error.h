// E_track (Lee & Kwon 2017, eq. 1; docs/design.md §8): per 30 Hz frame, a weighted sum of squared
// joint rotation errors between the simulated and the reference pose, the squared root height error
// and the squared error of the root's horizontal velocity (each in its own heading frame), so a
// walk that tracks the poses but shuffles along slowly does not score as a good one.
#pragma once

#include "kinematics/pose.h"

namespace kw {

struct TrackingErrorWeights {
  double leg_joint = 1.0;      // per rad² of each hip, knee, ankle
  double upper_joint = 0.5;    // per rad² of each spine, neck, shoulder, elbow
  double pelvis = 2.0;         // per rad² of the pelvis orientation (heading removed)
  double root_height = 50.0;   // per m² of pelvis height error
  double root_velocity = 2.0;  // per (m/s)² of horizontal pelvis velocity error
};

// One frame's error; the reference's heading is turned onto the simulation's first.
// The velocities are horizontal pelvis velocities in the world (simulation, reference).
double tracking_error(const Skeleton& skeleton, const Pose& simulated, const Pose& reference,
                      const Vec3& simulated_velocity, const Vec3& reference_velocity,
                      const TrackingErrorWeights& weights = {});

}  // namespace kw
