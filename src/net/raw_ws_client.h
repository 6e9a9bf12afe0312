// A small WebSocket and HTTP client on raw sockets: it sends exactly the bytes it is asked for
// (unnormalised paths, broken frames, a vanishing peer), which a full client library would not.
// The server tests and the soak (./kw soak) play their clients, well-behaved and hostile, with it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace kw {

struct HttpResponse {
  int status = 0;  // 0: no answer
  std::string head;
  std::string body;
};

// GET (or `method`) of `target` sent verbatim to 127.0.0.1:port; reads until the server closes.
HttpResponse http_request(int port, const std::string& target, const std::string& method = "GET",
                          const std::string& extra_headers = "");

class RawWsClient {
 public:
  struct Message {
    int opcode = 0;  // 1 text, 2 binary, 8 close, 9 ping, 10 pong
    std::string payload;
  };

  RawWsClient() = default;
  ~RawWsClient();
  RawWsClient(const RawWsClient&) = delete;
  RawWsClient& operator=(const RawWsClient&) = delete;

  // Connects to 127.0.0.1:port and asks to upgrade `path`; true when the server answers 101.
  // extra_headers: whole header lines, each ending in "\r\n".
  bool connect(int port, const std::string& path = "/ws", const std::string& extra_headers = "");
  int handshake_status() const { return handshake_status_; }
  // Only the TCP connection to 127.0.0.1:port, no handshake (to send a broken one by hand).
  bool open(int port);

  // One masked frame (fin: whether it ends the message); false if the socket write failed.
  bool send_frame(int opcode, std::string_view payload, bool fin = true);
  bool send_text(std::string_view text) { return send_frame(1, text); }
  // bytes as they are (e.g. half a frame)
  bool send_raw(std::string_view bytes);
  // a frame's header and mask announcing `payload_size` bytes, without the payload
  bool send_frame_header(int opcode, std::size_t payload_size, bool fin = true);

  // The next frame from the server, or nothing after timeout_s or when the connection closed.
  std::optional<Message> receive(double timeout_s);
  // The next text message for which `accept` holds (others are skipped), or nothing.
  std::optional<std::string> receive_text_where(
      const std::function<bool(const std::string&)>& accept, double timeout_s);
  // Whether the server closed the connection (EOF seen by receive).
  bool closed_by_server() const { return closed_; }

  // Closes the socket at once, without a close frame.
  void drop();

 private:
  bool read_more(double timeout_s);

  int fd_ = -1;
  int handshake_status_ = 0;
  bool closed_ = false;
  std::string buffer_;  // bytes received but not yet parsed
};

}  // namespace kw
