#include "input/person_frame.h"

namespace kw {

std::string_view joint_name(Joint j) {
  // in SDK JointType order
  static constexpr std::array<std::string_view, kJointCount> kNames = {
      "SpineBase",     "SpineMid",    "Neck",      "Head",          "ShoulderLeft",
      "ElbowLeft",     "WristLeft",   "HandLeft",  "ShoulderRight", "ElbowRight",
      "WristRight",    "HandRight",   "HipLeft",   "KneeLeft",      "AnkleLeft",
      "FootLeft",      "HipRight",    "KneeRight", "AnkleRight",    "FootRight",
      "SpineShoulder", "HandTipLeft", "ThumbLeft", "HandTipRight",  "ThumbRight"};
  const int index = static_cast<int>(j);
  if (index < 0 || index >= kJointCount) return "UnknownJoint";
  return kNames[index];
}

bool operator==(const PersonFrame& a, const PersonFrame& b) {
  if (a.time_s != b.time_s || a.body_present != b.body_present ||
      a.has_orientations != b.has_orientations || a.hand_left != b.hand_left ||
      a.hand_right != b.hand_right || a.tracking != b.tracking) {
    return false;
  }
  for (int j = 0; j < kJointCount; ++j) {
    if (a.positions[j] != b.positions[j]) return false;
    if (a.orientations[j].coeffs() != b.orientations[j].coeffs()) return false;
  }
  return true;
}

}  // namespace kw
