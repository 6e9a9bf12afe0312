// Any message a client sends over the WebSocket (docs/protocol.md): a JSON object with
// "type" ("pose" or "control") and "version" (kProtocolVersion). One parse, then the pose or
// control reader for its type.
#pragma once

#include <string_view>

#include "input/person_frame.h"
#include "net/control_command.h"

namespace kw {

// the protocol's name and version, sent in the server's "hello" and required in every message
inline constexpr const char* kProtocolName = "kinectwalker";
inline constexpr int kProtocolVersion = 1;

struct ClientMessage {
  enum class Kind { kPose, kControl };
  Kind kind = Kind::kPose;
  PersonFrame pose;        // kPose
  ControlCommand control;  // kControl
};

// The message in `text` (one WebSocket text message). Throws InputError (source "message") naming
// the problem: not JSON (with line and column), not an object, missing or unknown type, a version
// other than kProtocolVersion, or a bad field.
ClientMessage parse_client_message(std::string_view text);

}  // namespace kw
