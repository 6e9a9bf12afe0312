#include "net/server_replies.h"

#include <nlohmann/json.hpp>

#include "net/client_message.h"

namespace kw {

const char* reply_error_code(ReplyError error) {
  switch (error) {
    case ReplyError::kBadMessage:
      return "bad_message";
    case ReplyError::kTooLarge:
      return "too_large";
    case ReplyError::kRateLimited:
      return "rate_limited";
    case ReplyError::kNotText:
      return "not_text";
    case ReplyError::kBusy:
      return "busy";
  }
  return "error";
}

std::string write_hello(const NetLimits& limits) {
  const nlohmann::json message = {{"type", "hello"},
                                  {"protocol", kProtocolName},
                                  {"version", kProtocolVersion},
                                  {"limits",
                                   {{"max_message_bytes", limits.max_message_bytes},
                                    {"max_messages_per_s", limits.max_messages_per_s},
                                    {"message_burst", limits.message_burst}}}};
  return message.dump();
}

std::string write_error_reply(ReplyError error, std::string_view problem) {
  constexpr size_t kMaxProblemBytes = 300;
  const nlohmann::json message = {{"type", "error"},
                                  {"version", kProtocolVersion},
                                  {"code", reply_error_code(error)},
                                  {"message", std::string(problem.substr(0, kMaxProblemBytes))}};
  return message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace kw
