#include "net/web_server.h"

#include <arpa/inet.h>
#include <civetweb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string_view>
#include <thread>
#include <vector>

#include "core/error.h"
#include "net/bounded_queue.h"
#include "net/client_message.h"
#include "net/client_session.h"
#include "net/latest_mailbox.h"
#include "net/server_replies.h"
#include "net/static_files.h"

namespace kw {

namespace {

// RFC 6455 §7.4.1: the message was too big to process
constexpr unsigned kCloseMessageTooBig = 1009;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Whether a Host header names this machine: localhost, 127.x.x.x or [::1], with or without port.
bool is_loopback_host_header(std::string_view host) {
  if (host.empty()) return false;
  if (host.front() == '[') return host.substr(0, 5) == "[::1]";
  const std::string name(host.substr(0, host.find(':')));
  return name == "localhost" || is_loopback_host(name);
}

// Opens and closes a connection to host:port (0.0.0.0 is reached through 127.0.0.1).
void wake_listener(const std::string& host, int port) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  if (host == "0.0.0.0" || inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1) {
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  close(fd);
}

}  // namespace

struct WebServer::Impl {
  WebServerConfig config;
  std::string web_root;  // real path, or empty
  mg_context* ctx = nullptr;
  int port = 0;
  bool loopback = true;

  LatestMailbox<ReceivedPose> poses;
  BoundedQueue<ControlCommand> commands;
  std::atomic<std::uint64_t> pose_sequence{0};
  std::atomic<int> next_client_id{0};

  // counters (relaxed atomics; counters() copies them)
  std::atomic<std::uint64_t> poses_received{0}, commands_received{0}, commands_dropped{0},
      messages_rejected{0}, rate_limited{0}, too_large{0}, not_text{0}, clients_connected{0},
      clients_total{0}, clients_refused{0}, states_sent{0}, states_dropped{0};

  std::mutex clients_mutex;  // guards clients; the loop only try_locks it
  std::vector<std::shared_ptr<ClientSession>> clients;

  explicit Impl(const WebServerConfig& c) : config(c), commands(c.limits.control_queue_capacity) {}

  // whether a request may proceed: Host (and for WebSockets, Origin) as DNS rebinding and
  // cross-site pages would not send them
  bool request_allowed(const mg_connection* conn, bool websocket) const {
    if (!config.check_host_and_origin) return true;
    const char* host = mg_get_header(conn, "Host");
    if (loopback && host && !is_loopback_host_header(host)) return false;
    if (!websocket) return true;
    const char* origin = mg_get_header(conn, "Origin");
    if (!origin) return true;  // not a browser page
    return host && std::string_view(origin) == std::string("http://") + host;
  }

  std::size_t client_count() const { return clients_connected.load(std::memory_order_relaxed); }

  // --- civetweb callbacks ---

  int on_http_request(mg_connection* conn) {
    const mg_request_info* request = mg_get_request_info(conn);
    const bool head = std::strcmp(request->request_method, "HEAD") == 0;
    if (!head && std::strcmp(request->request_method, "GET") != 0) {
      return send_static_file(conn, {405, {}}, false);
    }
    if (!request_allowed(conn, false)) return send_static_file(conn, {403, {}}, false);
    if (web_root.empty()) return send_static_file(conn, {404, {}}, false);
    const char* path = request->local_uri_raw ? request->local_uri_raw : request->local_uri;
    return send_static_file(conn, resolve_static_path(web_root, path ? path : ""), head);
  }

  int on_ws_connect(const mg_connection* conn) {
    // a first look; on_ws_ready enforces the client limit exactly
    if (!request_allowed(conn, true)) {
      return refuse_handshake(conn, "403 Forbidden", "a foreign Origin or Host");
    }
    if (client_count() >= static_cast<std::size_t>(config.limits.max_clients)) {
      return refuse_handshake(conn, "503 Service Unavailable", "too many clients");
    }
    return 0;
  }

  // Answers a WebSocket handshake with an HTTP error; returns 1 (civetweb: do not proceed).
  int refuse_handshake(const mg_connection* conn, const char* status, const char* reason) {
    clients_refused.fetch_add(1, std::memory_order_relaxed);
    // civetweb has already switched the connection to WebSocket mode, in which its HTTP error
    // helpers write nothing: the refusal is written by hand
    const std::string body = std::string("WebSocket refused: ") + reason + "\n";
    const std::string refusal =
        std::string("HTTP/1.1 ") + status +
        "\r\nContent-Type: text/plain\r\nContent-Length: " + std::to_string(body.size()) +
        "\r\nConnection: close\r\n\r\n" + body;
    mg_write(const_cast<mg_connection*>(conn), refusal.data(), refusal.size());
    return 1;
  }

  void on_ws_ready(mg_connection* conn) {
    auto session = std::make_shared<ClientSession>(
        conn, next_client_id.fetch_add(1) + 1,
        RateLimiter(config.limits.max_messages_per_s, config.limits.message_burst),
        ClientSession::Counters{&states_sent, &states_dropped});
    mg_set_user_connection_data(conn, nullptr);
    // hello before the session joins the broadcast list, so no state overtakes it; written
    // outside the lock, which the loop's broadcast must never find held for long
    session->send_text(write_hello(config.limits));
    {
      std::lock_guard<std::mutex> lock(clients_mutex);
      if (clients.size() < static_cast<std::size_t>(config.limits.max_clients)) {
        clients.push_back(session);
        clients_connected.fetch_add(1, std::memory_order_relaxed);
      } else {
        session.reset();
      }
    }
    if (!session) {
      // lost a race with another client: refused after the handshake (on_ws_data closes it)
      clients_refused.fetch_add(1, std::memory_order_relaxed);
      const std::string busy = write_error_reply(ReplyError::kBusy, "too many clients");
      mg_websocket_write(conn, MG_WEBSOCKET_OPCODE_TEXT, busy.data(), busy.size());
      return;
    }
    clients_total.fetch_add(1, std::memory_order_relaxed);
    mg_set_user_connection_data(conn, session.get());
    session->start();
  }

  // Returns 1 to keep the connection, 0 to close it.
  int on_ws_data(mg_connection* conn, int flags, const char* data, std::size_t size) {
    auto* session = static_cast<ClientSession*>(mg_get_user_connection_data(conn));
    if (!session) return 0;  // refused in on_ws_ready
    const int opcode = flags & 0x0f;
    const bool final_frame = (flags & 0x80) != 0;

    if (opcode == MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE) {
      // echo the close (RFC 6455 §5.5.1)
      mg_websocket_write(conn, MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE, data,
                         std::min<size_t>(size, 2));
      return 0;
    }
    if (size > config.limits.max_message_bytes) {
      too_large.fetch_add(1, std::memory_order_relaxed);
      session->send_text(write_error_reply(ReplyError::kTooLarge,
                                           std::to_string(size) + " bytes; the limit is " +
                                               std::to_string(config.limits.max_message_bytes)));
      const unsigned char close_code[2] = {kCloseMessageTooBig >> 8, kCloseMessageTooBig & 0xff};
      mg_websocket_write(conn, MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE,
                         reinterpret_cast<const char*>(close_code), 2);
      return 0;
    }
    // every frame but a close counts toward the rate, pings included
    const double now = now_s();
    if (!session->limiter().allow(now)) {
      rate_limited.fetch_add(1, std::memory_order_relaxed);
      if (now - session->last_rate_reply_s >= 1.0) {
        session->last_rate_reply_s = now;
        session->send_text(write_error_reply(
            ReplyError::kRateLimited,
            "over " + std::to_string(static_cast<int>(config.limits.max_messages_per_s)) +
                " messages/s; dropping messages"));
      }
      return 1;
    }
    if (opcode == MG_WEBSOCKET_OPCODE_PING) {
      mg_websocket_write(conn, MG_WEBSOCKET_OPCODE_PONG, data, size);
      return 1;
    }
    if (opcode == MG_WEBSOCKET_OPCODE_PONG) return 1;
    // fragments and binary frames: one error for the message's first frame
    if (opcode == MG_WEBSOCKET_OPCODE_CONTINUATION) {
      not_text.fetch_add(1, std::memory_order_relaxed);
      return 1;
    }
    if (opcode != MG_WEBSOCKET_OPCODE_TEXT || !final_frame) {
      not_text.fetch_add(1, std::memory_order_relaxed);
      session->send_text(write_error_reply(
          ReplyError::kNotText, opcode == MG_WEBSOCKET_OPCODE_TEXT
                                    ? "fragmented messages are not accepted; send one frame"
                                    : "binary frames are not accepted; send JSON text"));
      return 1;
    }
    handle_text(session, std::string_view(data, size), now);
    return 1;
  }

  void handle_text(ClientSession* session, std::string_view text, double received_s) {
    ClientMessage message;
    try {
      message = parse_client_message(text);
    } catch (const InputError& e) {
      messages_rejected.fetch_add(1, std::memory_order_relaxed);
      session->send_text(write_error_reply(ReplyError::kBadMessage, e.problem()));
      return;
    } catch (const std::exception& e) {
      // the parser throws only InputError; anything else is a bug, but must not end the server
      messages_rejected.fetch_add(1, std::memory_order_relaxed);
      session->send_text(write_error_reply(ReplyError::kBadMessage, e.what()));
      return;
    }
    if (message.kind == ClientMessage::Kind::kPose) {
      ReceivedPose pose;
      pose.frame = message.pose;
      pose.sequence = pose_sequence.fetch_add(1, std::memory_order_relaxed) + 1;
      pose.received_s = received_s;
      pose.client_id = session->id();
      poses.put(pose);
      poses_received.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    if (!commands.push(message.control)) {
      commands_dropped.fetch_add(1, std::memory_order_relaxed);
      session->send_text(write_error_reply(ReplyError::kBusy, "control queue full; try again"));
      return;
    }
    commands_received.fetch_add(1, std::memory_order_relaxed);
  }

  void on_ws_close(const mg_connection* conn) {
    auto* session = static_cast<ClientSession*>(mg_get_user_connection_data(conn));
    if (!session) return;
    std::shared_ptr<ClientSession> owned;
    {
      std::lock_guard<std::mutex> lock(clients_mutex);
      const auto it = std::find_if(clients.begin(), clients.end(),
                                   [&](const auto& c) { return c.get() == session; });
      if (it != clients.end()) {
        owned = *it;
        clients.erase(it);
        clients_connected.fetch_sub(1, std::memory_order_relaxed);
      }
    }
    // join the writer before civetweb frees the connection
    if (owned) owned->stop();
  }

  // civetweb's C callbacks, cbdata being the Impl
  static int http_callback(mg_connection* conn, void* cbdata) {
    return static_cast<Impl*>(cbdata)->on_http_request(conn);
  }
  static int connect_callback(const mg_connection* conn, void* cbdata) {
    return static_cast<Impl*>(cbdata)->on_ws_connect(conn);
  }
  static void ready_callback(mg_connection* conn, void* cbdata) {
    static_cast<Impl*>(cbdata)->on_ws_ready(conn);
  }
  static int data_callback(mg_connection* conn, int flags, char* data, size_t size, void* cbdata) {
    return static_cast<Impl*>(cbdata)->on_ws_data(conn, flags, data, size);
  }
  static void close_callback(const mg_connection* conn, void* cbdata) {
    static_cast<Impl*>(cbdata)->on_ws_close(conn);
  }
};

namespace {

int log_quiet(const mg_connection*, const char*) {
  return 1;  // handled: nothing printed
}
int log_stderr(const mg_connection*, const char* message) {
  std::fprintf(stderr, "[kw net] civetweb: %s\n", message);
  return 1;
}

}  // namespace

WebServer::WebServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

WebServer::~WebServer() {
  if (!impl_ || !impl_->ctx) return;
  // civetweb's listener polls in 2 s quanta; connecting to our own port while mg_stop waits
  // wakes it, so stopping takes milliseconds
  std::atomic<bool> stopped{false};
  std::thread waker([&] {
    while (!stopped.load()) {
      wake_listener(impl_->config.bind.host, impl_->port);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  mg_stop(impl_->ctx);
  stopped = true;
  waker.join();
}

std::unique_ptr<WebServer> WebServer::start(const WebServerConfig& config) {
  static std::once_flag library_once;
  std::call_once(library_once, [] { mg_init_library(0); });
  if (!(mg_check_feature(16) & 16)) {
    throw InputError("web server", 0, "this civetweb has no WebSocket support");
  }
  if (config.websocket_path.empty() || config.websocket_path.front() != '/') {
    throw InputError("web server", 0, "the WebSocket path must start with '/'");
  }
  auto impl = std::make_unique<Impl>(config);
  if (!config.web_root.empty()) impl->web_root = real_web_root(config.web_root);
  impl->loopback = is_loopback_host(config.bind.host);

  const std::string ports = to_string(config.bind);
  const std::string threads =
      std::to_string(config.limits.max_clients + config.limits.http_threads);
  const std::string poll_ms = std::to_string(config.limits.websocket_poll_ms);
  const std::string timeout_ms = std::to_string(config.limits.request_timeout_ms);
  // no document_root: civetweb serves no files (nor CGI, SSI, listings) by itself
  const char* options[] = {"listening_ports",
                           ports.c_str(),
                           "num_threads",
                           threads.c_str(),
                           "websocket_timeout_ms",
                           poll_ms.c_str(),
                           "request_timeout_ms",
                           timeout_ms.c_str(),
                           "enable_keep_alive",
                           "no",
                           "enable_directory_listing",
                           "no",
                           nullptr};
  mg_callbacks callbacks{};
  callbacks.log_message = config.log_civetweb_errors ? log_stderr : log_quiet;
  char error_text[256] = "";
  mg_init_data init{};
  init.callbacks = &callbacks;
  init.user_data = impl.get();
  init.configuration_options = options;
  mg_error_data error{};
  error.text = error_text;
  error.text_buffer_size = sizeof error_text;
  impl->ctx = mg_start2(&init, &error);
  if (!impl->ctx) {
    throw InputError("web server", 0,
                     "cannot listen on " + ports + ": " +
                         (error_text[0] ? std::string(error_text) : std::string("unknown error")));
  }
  mg_server_port listening[4];
  const int count = mg_get_server_ports(impl->ctx, 4, listening);
  impl->port = count > 0 ? listening[0].port : config.bind.port;

  mg_set_request_handler(impl->ctx, "/", Impl::http_callback, impl.get());
  mg_set_websocket_handler(impl->ctx, config.websocket_path.c_str(), Impl::connect_callback,
                           Impl::ready_callback, Impl::data_callback, Impl::close_callback,
                           impl.get());

  if (!impl->loopback) {
    std::fprintf(stderr,
                 "[kw net] WARNING: listening on %s:%d, which is NOT loopback: other machines can "
                 "reach this server and drive the character. Use 127.0.0.1 unless you mean it.\n",
                 config.bind.host.c_str(), impl->port);
  }
  return std::unique_ptr<WebServer>(new WebServer(std::move(impl)));
}

int WebServer::port() const {
  return impl_->port;
}

std::string WebServer::url() const {
  return "http://" + impl_->config.bind.host + ":" + std::to_string(impl_->port) + "/";
}

bool WebServer::take_pose(ReceivedPose* out) {
  return impl_->poses.take(out);
}

bool WebServer::pop_command(ControlCommand* out) {
  return impl_->commands.try_pop(out);
}

int WebServer::broadcast(std::string text) {
  std::unique_lock<std::mutex> lock(impl_->clients_mutex, std::try_to_lock);
  if (!lock.owns_lock()) {
    // a client is connecting or leaving at this instant: skip this state for everyone
    impl_->states_dropped.fetch_add(1, std::memory_order_relaxed);
    return 0;
  }
  if (impl_->clients.empty()) return 0;
  const auto shared = std::make_shared<const std::string>(std::move(text));
  for (const auto& client : impl_->clients) client->offer_state(shared);
  return static_cast<int>(impl_->clients.size());
}

NetCounters WebServer::counters() const {
  const auto get = [](const std::atomic<std::uint64_t>& c) {
    return c.load(std::memory_order_relaxed);
  };
  NetCounters out;
  out.poses_received = get(impl_->poses_received);
  out.poses_overwritten = impl_->poses.overwritten();
  out.commands_received = get(impl_->commands_received);
  out.commands_dropped = get(impl_->commands_dropped);
  out.messages_rejected = get(impl_->messages_rejected);
  out.rate_limited = get(impl_->rate_limited);
  out.too_large = get(impl_->too_large);
  out.not_text = get(impl_->not_text);
  out.clients_connected = get(impl_->clients_connected);
  out.clients_total = get(impl_->clients_total);
  out.clients_refused = get(impl_->clients_refused);
  out.states_sent = get(impl_->states_sent);
  out.states_dropped = get(impl_->states_dropped);
  return out;
}

}  // namespace kw
