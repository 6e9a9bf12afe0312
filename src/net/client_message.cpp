#include "net/client_message.h"

#include <nlohmann/json.hpp>
#include <string>

#include "net/json_fields.h"
#include "net/pose_message.h"

namespace kw {

namespace {

using net_detail::fail;
using nlohmann::json;

// nlohmann's parse error without its "[json.exception.parse_error.101] " prefix
std::string parse_problem(const json::parse_error& e) {
  std::string what = e.what();
  const size_t close = what.find("] ");
  if (close != std::string::npos) what = what.substr(close + 2);
  return "not valid JSON: " + what;
}

}  // namespace

ClientMessage parse_client_message(std::string_view text) {
  json message;
  try {
    message = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    fail(parse_problem(e));
  } catch (const json::exception& e) {
    // e.g. out_of_range for a number like 1e999
    fail(std::string("not valid JSON: ") + e.what());
  }
  if (!message.is_object()) fail("expected a JSON object, got " + std::string(message.type_name()));
  const std::string& type =
      net_detail::string_field(net_detail::required(message, "type"), "type", 16);
  const json& version = net_detail::required(message, "version");
  if (!version.is_number_integer() || version.get<long long>() != kProtocolVersion) {
    fail("version: this server speaks version " + std::to_string(kProtocolVersion) + " only");
  }

  ClientMessage out;
  try {
    if (type == "pose") {
      out.kind = ClientMessage::Kind::kPose;
      out.pose = pose_from_json(message);
    } else if (type == "control") {
      out.kind = ClientMessage::Kind::kControl;
      out.control = control_from_json(message);
    } else {
      fail("type: expected pose or control");
    }
  } catch (const json::exception& e) {
    // a reader's slip must not escape as anything but an input error
    fail(std::string("bad message: ") + e.what());
  }
  return out;
}

}  // namespace kw
