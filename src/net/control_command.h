// Commands from the viewer to the real-time loop (docs/protocol.md, "control"): pause, resume,
// reset, switch controller, push the character, choose a game, choose a recording, fire a gun. The
// network thread parses and validates them; the loop receives them from WebServer::pop_command().
//
// No file path or shell command is ever taken from a client: game and recording are short names
// (letters, digits, '_', '-', '.'; not starting with '.') that the loop looks up in its own list.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

namespace kw {

enum class ControlKind {
  kPause,       // stop advancing the simulation (state keeps streaming)
  kResume,      // continue after a pause
  kReset,       // put the biped back upright at the start
  kController,  // switch between the parameterised controller and the baseline θ
  kPush,        // push the character's pelvis
  kGame,        // start a game by name ("none" ends it)
  kRecording,   // play a recording by name from the loop's list ("live" returns to live input)
  kFire,        // the boxes game: one hand's gun fires a bullet (a key for players without hand
                // states)
};

enum class ControllerChoice { kParameterized, kBaseline };

// push limits: the force, its duration
inline constexpr double kMaxPushForce_n = 2000.0;
inline constexpr double kMaxPushDuration_s = 2.0;
inline constexpr double kDefaultPushDuration_s = 0.2;
// longest game or recording name
inline constexpr size_t kMaxControlNameLength = 64;

// whether `name` may be sent as a game or recording name (docs/protocol.md, "Names"): 1 to
// kMaxControlNameLength letters, digits, '_', '-' and '.', not starting with '.'
bool is_control_name(std::string_view name);

struct ControlCommand {
  ControlKind kind = ControlKind::kPause;
  ControllerChoice controller = ControllerChoice::kParameterized;  // kController
  // kPush: horizontal direction in the character's heading frame, degrees (0 forward, 90 left),
  // force in newtons on the pelvis, for duration_s seconds
  double push_direction_deg = 0.0;
  double push_force_n = 0.0;
  double push_duration_s = kDefaultPushDuration_s;
  std::string name;        // kGame, kRecording: the chosen name
  bool fire_left = false;  // kFire: the left hand's gun (else the right's)
};

// The command in an already parsed message object whose "type" is "control". Throws InputError
// (source "message") naming the field.
ControlCommand control_from_json(const nlohmann::json& message);

// "pause", "resume", ... (the protocol's spelling)
const char* control_kind_name(ControlKind kind);
// "parameterized" or "baseline"
const char* controller_choice_name(ControllerChoice choice);

}  // namespace kw
