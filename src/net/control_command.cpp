#include "net/control_command.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "net/json_fields.h"

namespace kw {

namespace {

using net_detail::fail;
using nlohmann::json;

constexpr ControlKind kKinds[] = {
    ControlKind::kPause, ControlKind::kResume, ControlKind::kReset,     ControlKind::kController,
    ControlKind::kPush,  ControlKind::kGame,   ControlKind::kRecording, ControlKind::kFire};

bool name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

// a name the loop looks up in its own list: never a path
const std::string& safe_name(const json& value, const std::string& where) {
  const std::string& name = net_detail::string_field(value, where, kMaxControlNameLength);
  for (char c : name)
    if (!name_char(c)) fail(where + ": only letters, digits, '_', '-' and '.' are allowed");
  if (name.front() == '.') fail(where + ": may not start with '.'");
  return name;
}

}  // namespace

bool is_control_name(std::string_view name) {
  return !name.empty() && name.size() <= kMaxControlNameLength && name.front() != '.' &&
         std::all_of(name.begin(), name.end(), name_char);
}

const char* control_kind_name(ControlKind kind) {
  switch (kind) {
    case ControlKind::kPause:
      return "pause";
    case ControlKind::kResume:
      return "resume";
    case ControlKind::kReset:
      return "reset";
    case ControlKind::kController:
      return "controller";
    case ControlKind::kPush:
      return "push";
    case ControlKind::kGame:
      return "game";
    case ControlKind::kRecording:
      return "recording";
    case ControlKind::kFire:
      return "fire";
  }
  return "unknown";
}

const char* controller_choice_name(ControllerChoice choice) {
  return choice == ControllerChoice::kBaseline ? "baseline" : "parameterized";
}

ControlCommand control_from_json(const json& message) {
  if (!message.is_object()) fail("expected a JSON object, got " + std::string(message.type_name()));
  const std::string& command =
      net_detail::string_field(net_detail::required(message, "command"), "command", 16);
  ControlCommand out;
  bool known = false;
  for (ControlKind kind : kKinds) {
    if (command == control_kind_name(kind)) {
      out.kind = kind;
      known = true;
    }
  }
  if (!known)
    fail("command: expected pause, resume, reset, controller, push, game, recording or fire");

  switch (out.kind) {
    case ControlKind::kPause:
    case ControlKind::kResume:
    case ControlKind::kReset:
      net_detail::check_known_fields(message, {"type", "version", "command"});
      break;
    case ControlKind::kController: {
      net_detail::check_known_fields(message, {"type", "version", "command", "controller"});
      const std::string& choice =
          net_detail::string_field(net_detail::required(message, "controller"), "controller", 16);
      if (choice == "parameterized") {
        out.controller = ControllerChoice::kParameterized;
      } else if (choice == "baseline") {
        out.controller = ControllerChoice::kBaseline;
      } else {
        fail("controller: expected parameterized or baseline");
      }
      break;
    }
    case ControlKind::kPush: {
      net_detail::check_known_fields(
          message, {"type", "version", "command", "direction_deg", "force_n", "duration_s"});
      out.push_direction_deg = net_detail::number_in(net_detail::required(message, "direction_deg"),
                                                     "direction_deg", -360.0, 360.0);
      out.push_force_n = net_detail::number_in(net_detail::required(message, "force_n"), "force_n",
                                               0.0, kMaxPushForce_n);
      if (const json* duration = net_detail::optional(message, "duration_s")) {
        out.push_duration_s =
            net_detail::number_in(*duration, "duration_s", 0.0, kMaxPushDuration_s);
      }
      break;
    }
    case ControlKind::kGame:
    case ControlKind::kRecording:
      net_detail::check_known_fields(message, {"type", "version", "command", "name"});
      out.name = safe_name(net_detail::required(message, "name"), "name");
      break;
    case ControlKind::kFire: {
      net_detail::check_known_fields(message, {"type", "version", "command", "hand"});
      const std::string& hand =
          net_detail::string_field(net_detail::required(message, "hand"), "hand", 16);
      if (hand != "left" && hand != "right") fail("hand: expected left or right");
      out.fire_left = hand == "left";
      break;
    }
  }
  return out;
}

}  // namespace kw
