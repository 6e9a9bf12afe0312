// What the web server has seen, for the viewer's status, `./kw play --json` and the tests. A
// snapshot: WebServer::counters() copies the live atomic counters.
#pragma once

#include <cstdint>

namespace kw {

struct NetCounters {
  // pose messages
  std::uint64_t poses_received = 0;     // valid pose messages put in the mailbox
  std::uint64_t poses_overwritten = 0;  // replaced by a newer pose before the loop took them
  // control messages
  std::uint64_t commands_received = 0;  // valid commands queued for the loop
  std::uint64_t commands_dropped = 0;   // refused because the queue was full ("busy")
  // refused messages
  std::uint64_t messages_rejected = 0;  // malformed: not JSON, bad type, version or field
  std::uint64_t rate_limited = 0;       // dropped for exceeding the per-client rate
  std::uint64_t too_large = 0;          // over the size limit (connection closed)
  std::uint64_t not_text = 0;           // binary, fragmented or continuation frames
  // clients
  std::uint64_t clients_connected = 0;  // WebSocket clients connected now
  std::uint64_t clients_total = 0;      // WebSocket clients accepted since the start
  std::uint64_t clients_refused = 0;    // over max_clients, or a foreign Origin or Host
  // state stream
  std::uint64_t states_sent = 0;     // state messages written to a client
  std::uint64_t states_dropped = 0;  // skipped for a client still busy with an earlier one
};

}  // namespace kw
