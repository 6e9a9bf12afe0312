#include "live/soak_client.h"

#include <chrono>

namespace kw {

SoakClient::SoakClient(int port) : port_(port), thread_([this] { run(); }) {}

SoakClient::~SoakClient() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void SoakClient::send(Kind kind, std::string payload) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back({kind, std::move(payload)});
  }
  wake_.notify_one();
}

void SoakClient::run() {
  auto client = std::make_unique<RawWsClient>();
  client->connect(port_);
  while (true) {
    std::deque<Action> actions;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(10), [&] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      actions.swap(queue_);
    }
    for (const Action& a : actions) {
      if (!act(a, *client)) {
        ++send_failures_;
        reconnect(client);
      }
    }
    // the server's state stream: read and drop what is there; a close frame or the end of
    // the connection (after an oversized message) means connecting again
    bool closed = client->closed_by_server();
    while (!closed) {
      const auto m = client->receive(0.0);
      if (!m) break;
      closed = m->opcode == 8;
    }
    if (closed || client->closed_by_server()) reconnect(client);
  }
}

void SoakClient::reconnect(std::unique_ptr<RawWsClient>& client) {
  client = std::make_unique<RawWsClient>();
  client->connect(port_);
  ++reconnects_;
}

// false when the connection failed
bool SoakClient::act(const Action& a, RawWsClient& client) {
  switch (a.kind) {
    case Kind::kText:
      return client.send_text(a.payload);
    case Kind::kBinary:
      return client.send_frame(2, a.payload);
    case Kind::kOversized:
      // over the size limit: the server refuses it and closes the connection
      client.send_text(std::string(200 * 1024, ' '));
      return true;
    case Kind::kHalfFrameThenVanish: {
      RawWsClient other;
      if (other.connect(port_)) {
        other.send_frame_header(1, 2000);
        other.send_raw(a.payload.substr(0, 100));
      }
      other.drop();
      return true;
    }
    case Kind::kFloodThenVanish: {
      RawWsClient other;
      if (other.connect(port_)) {
        for (int i = 0; i < 400; ++i) other.send_text(a.payload);
        other.send_frame_header(1, a.payload.size());
        other.send_raw(a.payload.substr(0, a.payload.size() / 2));
      }
      other.drop();
      return true;
    }
  }
  return true;
}

}  // namespace kw
