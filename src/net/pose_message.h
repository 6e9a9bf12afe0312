// The live pose message (docs/protocol.md, "pose"): one body frame of the person as JSON text, sent
// by any tracker or bridge over the WebSocket. Two variants share the message:
//   "format": "kinect"    (default) 25 Kinect v2 joints in camera space, optional tracking states,
//                         orientations and hand states;
//   "format": "blazepose" 33 BlazePose world landmarks, mapped onto the 25 joints as BlazePose
//                         files are (input/blazepose.h).
// Validation is complete (types, counts, finite numbers, ranges, unknown fields); the parser never
// crashes on any input and throws only InputError.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "input/person_frame.h"

namespace kw {

// largest |coordinate| accepted in a pose, m (a Kinect sees up to ~8 m; this only refuses garbage)
inline constexpr double kMaxPoseCoordinate_m = 100.0;
// largest time stamp accepted, s
inline constexpr double kMaxPoseTime_s = 1e9;

// The frame in a pose message's text. Throws InputError (source "message") naming the field,
// e.g. "message: joints[3]: expected 3 elements, got 2".
PersonFrame parse_pose_message(std::string_view text);

// The same from an already parsed message object whose "type" is "pose".
PersonFrame pose_from_json(const nlohmann::json& message);

// What of a frame write_pose_message puts in the message besides the time and the joints.
struct PoseMessageParts {
  bool tracking = true;      // the 25 tracking states (left out, the reader takes all as tracked)
  bool orientations = true;  // the joint orientations, where the frame has them
  bool hands = true;         // the hand states the frame knows (not "unknown")
};

// The "kinect" pose message of `frame` as a bridge would send it, the inverse of pose_from_json
// (a frame without a body as "body": false, no joints); non-finite numbers become null (and the
// reader refuses them).
nlohmann::json pose_message_json(const PersonFrame& frame, const PoseMessageParts& parts = {});
// the same as text
std::string write_pose_message(const PersonFrame& frame, const PoseMessageParts& parts = {});

}  // namespace kw
