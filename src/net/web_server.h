// The viewer's server and the live pose endpoint in one process (issues 5, 6, 8;
// docs/design.md §10): civetweb serving static files from one web root and one WebSocket endpoint.
//
// Threads: civetweb's workers read and parse client messages; the real-time loop only calls
// take_pose, pop_command and broadcast, none of which ever blocks or waits on the network:
//   pose messages   -> a latest-value mailbox (the newest frame wins)
//   control messages -> a bounded queue (a full queue answers "busy")
//   state            -> offered to every client; a client still busy skips the frame
// Protocol and limits: docs/protocol.md.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "input/person_frame.h"
#include "net/bind_address.h"
#include "net/control_command.h"
#include "net/net_counters.h"
#include "net/net_limits.h"

namespace kw {

struct WebServerConfig {
  // where to listen; 127.0.0.1 by default (a non-loopback host is announced on stderr);
  // port 0 picks a free port (see WebServer::port)
  BindAddress bind = default_bind_address();
  // folder of the viewer's files; empty: no static files (every plain GET is 404)
  std::string web_root;
  std::string websocket_path = "/ws";  // the one WebSocket endpoint
  NetLimits limits = default_net_limits();
  // refuse requests whose Host is not a loopback name when bound to loopback (DNS rebinding) and
  // WebSocket handshakes whose Origin is another site than Host (cross-site pages in a browser)
  bool check_host_and_origin = true;
  bool log_civetweb_errors = false;  // civetweb's own error log lines on stderr
};

inline WebServerConfig default_web_server_config() {
  return {};
}

// A pose frame as the loop takes it from the mailbox.
struct ReceivedPose {
  PersonFrame frame;
  std::uint64_t sequence = 0;  // 1, 2, ... over all clients, in arrival order
  double received_s = 0.0;     // steady_clock time of arrival, s (for input-to-pose latency)
  int client_id = 0;           // which connection sent it (1, 2, ... since the start)
};

class WebServer {
 public:
  // Starts serving. Throws InputError naming the problem (bad web root, address in use, ...).
  static std::unique_ptr<WebServer> start(const WebServerConfig& config);
  ~WebServer();  // closes every connection and stops (within about websocket_poll_ms)
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  // the port listened on (the chosen one when the config asked for 0)
  int port() const;
  // "http://HOST:PORT/", for the user
  std::string url() const;

  // --- the real-time loop's side: wait-free or non-blocking, never touches a socket ---

  // The newest pose since the last call into *out; false if none arrived (reuse the previous).
  bool take_pose(ReceivedPose* out);
  // The oldest queued control command into *out; false if none (or the queue is busy just now).
  bool pop_command(ControlCommand* out);
  // Offers `text` (one message, e.g. write_state_message's) to every connected client; returns
  // how many were offered it. A client still sending an earlier state skips this one (counted).
  int broadcast(std::string text);

  // --- any thread ---
  NetCounters counters() const;

 private:
  struct Impl;
  explicit WebServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace kw
