// The one place that fixes the project's frames and units (docs/design.md §2).
//
// World: MuJoCo's z up, x forward (the walking direction of every reference motion), y left.
// Units: SI (metres, kilograms, seconds, radians); readers convert at the file boundary.
// Quaternions: Eigen::Quaterniond in memory; (w, x, y, z) wherever they are written out, as MuJoCo.
// The paper's parameter axes (Lee & Kwon 2017, §4.1) in the character's heading frame:
//   P_x lateral (along heading_left), P_y vertical (pelvis height offset), P_z sagittal
//   (heading_forward).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kw {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;

inline const Vec3 kForward = Vec3::UnitX();
inline const Vec3 kLeft = Vec3::UnitY();
inline const Vec3 kUp = Vec3::UnitZ();

// standard gravity, m/s^2
inline constexpr double kGravity = 9.81;

// default rates (docs/design.md §2): target poses per second and physics substeps per target pose.
inline constexpr double kPoseRateHz = 30.0;
inline constexpr int kSubstepsPerPose = 30;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double deg(double degrees) {
  return degrees * kPi / 180.0;
}
inline constexpr double to_deg(double radians) {
  return radians * 180.0 / kPi;
}

// horizontal part of a world vector
inline Vec3 horizontal(const Vec3& v) {
  return {v.x(), v.y(), 0.0};
}

}  // namespace kw
