// The project's own performances (issue "Real time"): scripted routines of the character — stand,
// wave, lean, squat and a mixed minute — seen by a virtual Kinect v2 (kinect_from_character.h).
// Each starts with 1.5 s of standing still for calibration. Deterministic: the small sensor
// noise comes from a seeded generator.
#pragma once

#include <string>
#include <vector>

#include "performer/kinect_from_character.h"
#include "sim/mujoco_model.h"

namespace kw {

// What the character does at one instant; angles in degrees.
struct PerformanceKey {
  double t = 0.0;
  double lean_forward = 0.0, lean_left = 0.0;  // trunk (abdomen + chest), + forward / + left
  double pelvis_drop = 0.0;                    // m, knees bent by leg IK
  double arm_raise_left = 0.0, arm_raise_right = 0.0;      // shoulder abduction (0 hanging)
  double arm_forward_left = 0.0, arm_forward_right = 0.0;  // shoulder flexion
  double elbow_left = 0.0, elbow_right = 0.0;
};

// The routines' names: stand, wave, lean_sideways, lean_forward_back, squat, mixed.
const std::vector<std::string>& performance_names();

// The keys of a routine, piecewise smooth between them. Throws std::invalid_argument for an
// unknown name.
std::vector<PerformanceKey> performance_keys(const std::string& name);

// The routine's key at time `t` (s), blended between its neighbours; the last key after the end.
PerformanceKey performance_key_at(const std::vector<PerformanceKey>& keys, double t);

// The character's pose at `key` (standing at the origin, facing +x).
Pose performance_pose(const Skeleton& skeleton, const PerformanceKey& key);

// The routine's poses at 30 Hz from `from_s` to `to_s` (s, both included) as `model`'s qpos, each
// posed by pose_to_qpos (sim/mujoco_model.h); empty unless 0 <= from_s <= to_s.
std::vector<std::vector<double>> performance_qpos(const Skeleton& skeleton, const mjModel* model,
                                                  const std::vector<PerformanceKey>& keys,
                                                  double from_s, double to_s);

// The routine as 30 Hz Kinect v2 frames, with `noise_m` of sensor noise per joint coordinate.
std::vector<PersonFrame> render_performance(const Skeleton& skeleton, const std::string& name,
                                            const VirtualCamera& camera = {},
                                            double noise_m = 0.004, unsigned seed = 1);
// The same for any keys (at least two, the first at t = 0, standing still for 1.5 s).
std::vector<PersonFrame> render_performance_keys(const Skeleton& skeleton,
                                                 const std::vector<PerformanceKey>& keys,
                                                 const VirtualCamera& camera = {},
                                                 double noise_m = 0.004, unsigned seed = 1);

}  // namespace kw
