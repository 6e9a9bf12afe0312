// The soak's connected client (./kw soak, docs/reliability.md): on its own thread it sends what
// the soak hands it (poses, garbage, oversized messages, a second client that floods or sends
// half a frame and vanishes), reads and drops the server's state stream, and connects again when
// the server closed the connection (after an oversized message).
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "net/raw_ws_client.h"

namespace kw {

class SoakClient {
 public:
  // connects to the server on 127.0.0.1:`port` at once
  explicit SoakClient(int port);
  ~SoakClient();

  enum class Kind { kText, kBinary, kOversized, kHalfFrameThenVanish, kFloodThenVanish };
  // queues one action; `payload` is the message (for a flood: the message flooded)
  void send(Kind kind, std::string payload = {});
  long reconnects() const { return reconnects_; }
  long send_failures() const { return send_failures_; }

 private:
  struct Action {
    Kind kind;
    std::string payload;
  };

  void run();
  void reconnect(std::unique_ptr<RawWsClient>& client);
  bool act(const Action& a, RawWsClient& client);

  int port_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Action> queue_;
  bool stop_ = false;
  std::atomic<long> reconnects_{0}, send_failures_{0};
  std::thread thread_;
};

}  // namespace kw
