// Pose messages for the tests, built as a bridge would build them (docs/protocol.md).
#pragma once

#include <nlohmann/json.hpp>

#include "input/person_frame.h"
#include "net/pose_message.h"

namespace kw::test {

// joint j at (0.01 j, 1 + 0.02 j, 2 - 0.03 j) m: every joint distinct and known
inline Vec3 test_joint_position(int j) {
  return {0.01 * j, 1.0 + 0.02 * j, 2.0 - 0.03 * j};
}

// a valid Kinect-format pose message: test_joint_position joints, all tracked but joint 3
// inferred, the left hand closed
inline nlohmann::json kinect_pose_json(double time_s = 1.5) {
  PersonFrame f;
  f.time_s = time_s;
  for (int j = 0; j < kJointCount; ++j) {
    f.positions[j] = test_joint_position(j);
    f.tracking[j] = j == 3 ? TrackingState::kInferred : TrackingState::kTracked;
  }
  f.hand_left = HandState::kClosed;
  return pose_message_json(f);
}

// a valid BlazePose-format message: landmark i at (0.01 i, -0.02 i, 0.005 i), visibility 0.9
inline nlohmann::json blazepose_json(double time_s = 2.0) {
  nlohmann::json landmarks = nlohmann::json::array();
  for (int i = 0; i < 33; ++i) landmarks.push_back({0.01 * i, -0.02 * i, 0.005 * i, 0.9});
  return {{"type", "pose"},
          {"version", 1},
          {"format", "blazepose"},
          {"time", time_s},
          {"landmarks", landmarks}};
}

}  // namespace kw::test
