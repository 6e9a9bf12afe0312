// The server's own messages to a client (docs/protocol.md, "Server messages"): a "hello" when the
// WebSocket opens, and an "error" reply naming the problem with a client's message. After an error
// the stream continues (except "too_large", after which the server closes the connection).
#pragma once

#include <string>
#include <string_view>

#include "net/net_limits.h"

namespace kw {

// error codes of the "error" reply
enum class ReplyError {
  kBadMessage,   // not JSON, wrong type or version, a bad field (message names it)
  kTooLarge,     // over NetLimits::max_message_bytes; the connection is closed
  kRateLimited,  // over NetLimits::max_messages_per_s; messages are being dropped
  kNotText,      // a binary or fragmented frame; send each message as one text frame
  kBusy,         // the control queue is full; send the command again later
};

// "bad_message", "too_large", ...
const char* reply_error_code(ReplyError error);

// {"type":"hello","protocol":"kinectwalker","version":1,"limits":{...}}
std::string write_hello(const NetLimits& limits);

// {"type":"error","version":1,"code":"bad_message","message":"joints[3] ..."}; `problem` is cut
// to 300 bytes and invalid UTF-8 in it replaced.
std::string write_error_reply(ReplyError error, std::string_view problem);

}  // namespace kw
