// What the web server lets a client do (docs/protocol.md, "Limits"). Every limit is a field with a
// default; the command line or a test may change them.
#pragma once

#include <cstddef>

namespace kw {

struct NetLimits {
  // largest WebSocket message (one frame) accepted from a client, bytes; a larger one is refused
  // with a "too_large" error and the connection is closed (RFC 6455 code 1009)
  std::size_t max_message_bytes = 64 * 1024;
  // sustained messages per second per client (token bucket); messages beyond are dropped and
  // counted, with at most one "rate_limited" error reply per second
  double max_messages_per_s = 120.0;
  // messages a client may send at once above the sustained rate (the bucket's size)
  double message_burst = 60.0;
  // WebSocket clients connected at once; one more is refused before the handshake (HTTP 503)
  int max_clients = 8;
  // control commands waiting for the real-time loop; one more gets a "busy" error reply
  std::size_t control_queue_capacity = 64;
  // threads serving plain HTTP (static files) besides one thread per WebSocket client
  int http_threads = 4;
  // how often a WebSocket worker wakes to check for shutdown when its client is silent, ms
  int websocket_poll_ms = 200;
  // an HTTP request or a blocked write to a client gives up after this long, ms
  int request_timeout_ms = 5000;
};

inline NetLimits default_net_limits() {
  return {};
}

}  // namespace kw
