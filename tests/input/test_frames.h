// Synthetic body frames for the input-layer tests.
#pragma once

#include <cmath>
#include <string>

#include "input/person_frame.h"

namespace kw::test {

// A standing person 2.5 m in front of the sensor, every joint tracked, joint j at its own place
// (so a swapped or shifted joint shows), moved by `offset`.
inline PersonFrame standing_frame(double time_s, const Vec3& offset = Vec3::Zero()) {
  PersonFrame frame;
  frame.time_s = time_s;
  for (int j = 0; j < kJointCount; ++j) {
    frame.positions[j] = Vec3(0.013 * j - 0.15, 0.051 * j - 0.6, 2.5 + 0.0021 * j) + offset;
    frame.tracking[j] = TrackingState::kTracked;
  }
  return frame;
}

// As standing_frame, with orientations: joint j turned by `angle` + 0.01 j about y.
inline PersonFrame oriented_frame(double time_s, double angle) {
  PersonFrame frame = standing_frame(time_s);
  frame.has_orientations = true;
  for (int j = 0; j < kJointCount; ++j) {
    frame.orientations[j] = Quat(Eigen::AngleAxisd(angle + 0.01 * j, Vec3::UnitY()));
  }
  return frame;
}

inline std::string input_data(const std::string& relative) {
  return std::string(KW_TEST_DATA_DIR) + "/input/" + relative;
}

}  // namespace kw::test
