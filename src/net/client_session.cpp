#include "net/client_session.h"

#include <civetweb.h>

namespace kw {

ClientSession::ClientSession(mg_connection* conn, int id, RateLimiter limiter, Counters counters)
    : conn_(conn), id_(id), limiter_(limiter), counters_(counters) {}

ClientSession::~ClientSession() {
  stop();
}

void ClientSession::start() {
  writer_ = std::thread([this] { write_loop(); });
}

void ClientSession::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (writer_.joinable()) writer_.join();
}

void ClientSession::offer_state(const std::shared_ptr<const std::string>& text) {
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || stopping_ || write_failed_.load(std::memory_order_relaxed)) {
    counters_.states_dropped->fetch_add(1, std::memory_order_relaxed);
    return;
  }
  if (pending_) counters_.states_dropped->fetch_add(1, std::memory_order_relaxed);
  pending_ = text;
  lock.unlock();
  wake_.notify_one();
}

bool ClientSession::send_text(std::string_view text) {
  return mg_websocket_write(conn_, MG_WEBSOCKET_OPCODE_TEXT, text.data(), text.size()) > 0;
}

void ClientSession::write_loop() {
  for (;;) {
    std::shared_ptr<const std::string> text;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || pending_ != nullptr; });
      if (stopping_) return;
      text = std::move(pending_);
      pending_.reset();
    }
    // may block on a slow client: only this thread waits
    if (!send_text(*text)) {
      write_failed_.store(true, std::memory_order_relaxed);
      return;
    }
    counters_.states_sent->fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace kw
