// One connected WebSocket client, as the web server keeps it (internal to src/net).
//
// Two threads touch a session: civetweb's worker for this connection (reads, replies, the rate
// limiter) and the session's own writer thread, which sends the latest state broadcast. The loop
// only offers a state (offer_state), which never blocks: a state the writer has not sent yet is
// replaced by the newer one, so a slow client skips frames instead of holding anyone up.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

#include "net/rate_limiter.h"

struct mg_connection;

namespace kw {

class ClientSession {
 public:
  // counters the session adds to: states written, states skipped
  struct Counters {
    std::atomic<std::uint64_t>* states_sent;
    std::atomic<std::uint64_t>* states_dropped;
  };

  ClientSession(mg_connection* conn, int id, RateLimiter limiter, Counters counters);
  ~ClientSession();  // stops and joins the writer
  ClientSession(const ClientSession&) = delete;
  ClientSession& operator=(const ClientSession&) = delete;

  // Starts the writer thread.
  void start();
  // Stops and joins the writer thread (before civetweb frees the connection).
  void stop();

  // Hands the writer `text` to send. Never blocks: if the session is busy at this instant, or an
  // earlier state is still unsent (then replaced), it counts one dropped state.
  void offer_state(const std::shared_ptr<const std::string>& text);

  // Sends a text message now from the calling (civetweb worker) thread; false if the write failed.
  bool send_text(std::string_view text);

  int id() const { return id_; }
  // used only by the connection's worker thread
  RateLimiter& limiter() { return limiter_; }
  double last_rate_reply_s = -1e9;  // when the last "rate_limited" reply went out

 private:
  void write_loop();

  mg_connection* conn_;
  const int id_;
  RateLimiter limiter_;
  Counters counters_;

  std::mutex mutex_;
  std::condition_variable wake_;
  std::shared_ptr<const std::string> pending_;  // the newest state not yet sent (guarded)
  bool stopping_ = false;                       // guarded
  std::atomic<bool> write_failed_{false};
  std::thread writer_;
};

}  // namespace kw
