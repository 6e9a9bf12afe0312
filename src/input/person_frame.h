// One body frame of the person (the performer), as every input source delivers it
// (docs/design.md §10): the 25 joints of the Kinect v2 SDK's body model, whichever device or file
// it came from.
//
// Positions are in the source's camera space converted to one convention: metres, right-handed,
// y up (roughly: the camera may be tilted, calibration finds the true up), z from the sensor toward
// the person, x to the sensor's left — the Kinect v2 camera space. Sources without a joint
// (BlazePose has no spine-mid) fill it from their neighbours and mark it kInferred.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "core/conventions.h"

namespace kw {

// Kinect v2 SDK JointType order (the order of every Kinect v2 file format).
enum class Joint : int {
  kSpineBase = 0,
  kSpineMid,
  kNeck,
  kHead,
  kShoulderLeft,
  kElbowLeft,
  kWristLeft,
  kHandLeft,
  kShoulderRight,
  kElbowRight,
  kWristRight,
  kHandRight,
  kHipLeft,
  kKneeLeft,
  kAnkleLeft,
  kFootLeft,
  kHipRight,
  kKneeRight,
  kAnkleRight,
  kFootRight,
  kSpineShoulder,
  kHandTipLeft,
  kThumbLeft,
  kHandTipRight,
  kThumbRight,
};
inline constexpr int kJointCount = 25;

// The SDK's TrackingState values.
enum class TrackingState : std::uint8_t { kNotTracked = 0, kInferred = 1, kTracked = 2 };

// The SDK's HandState values.
enum class HandState : std::uint8_t {
  kUnknown = 0,
  kNotTracked = 1,
  kOpen = 2,
  kClosed = 3,
  kLasso = 4
};

struct PersonFrame {
  PersonFrame() {
    positions.fill(Vec3::Zero());
    orientations.fill(Quat::Identity());
  }

  double time_s = 0.0;       // seconds from the start of the source
  bool body_present = true;  // false: the source saw no person in this frame
  std::array<Vec3, kJointCount> positions;
  std::array<TrackingState, kJointCount> tracking{};  // all kNotTracked by default
  // global joint orientations in camera space where the source has them (Kinect SDK
  // JointOrientation: the bone from the parent to this joint along +y); identity otherwise
  bool has_orientations = false;
  std::array<Quat, kJointCount> orientations;
  HandState hand_left = HandState::kUnknown, hand_right = HandState::kUnknown;

  const Vec3& at(Joint j) const { return positions[static_cast<int>(j)]; }
  Vec3& at(Joint j) { return positions[static_cast<int>(j)]; }
  TrackingState state(Joint j) const { return tracking[static_cast<int>(j)]; }
};

// The joint's SDK name ("SpineBase", ...), for messages and file headers.
std::string_view joint_name(Joint j);
inline std::string_view joint_name(int j) {
  return joint_name(static_cast<Joint>(j));
}

// Exact equality of every field (bit-for-bit numbers, -0 == 0), for round-trip checks.
bool operator==(const PersonFrame& a, const PersonFrame& b);

}  // namespace kw
