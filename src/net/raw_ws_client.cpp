#include "net/raw_ws_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

namespace kw {

namespace {

int connect_loopback(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(fd);
    return -1;
  }
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return fd;
}

bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

// reads what is there within timeout_s into *out; false on timeout, EOF or error
bool read_some(int fd, std::string* out, double timeout_s, bool* eof) {
  pollfd p{fd, POLLIN, 0};
  if (poll(&p, 1, static_cast<int>(timeout_s * 1000)) <= 0) return false;
  char buffer[65536];
  const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
  if (n <= 0) {
    *eof = true;
    return false;
  }
  out->append(buffer, static_cast<size_t>(n));
  return true;
}

int status_of(const std::string& head) {
  // "HTTP/1.1 200 OK"
  const size_t space = head.find(' ');
  if (space == std::string::npos) return 0;
  return std::atoi(head.c_str() + space + 1);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

HttpResponse http_request(int port, const std::string& target, const std::string& method,
                          const std::string& extra_headers) {
  HttpResponse response;
  const int fd = connect_loopback(port);
  if (fd < 0) return response;
  // extra_headers may bring their own Host
  const std::string host = extra_headers.find("Host:") == std::string::npos
                               ? "Host: 127.0.0.1:" + std::to_string(port) + "\r\n"
                               : std::string();
  const std::string request = method + " " + target + " HTTP/1.1\r\n" + host +
                              "Connection: close\r\n" + extra_headers + "\r\n";
  std::string received;
  if (write_all(fd, request)) {
    bool eof = false;
    const auto start = std::chrono::steady_clock::now();
    while (!eof && seconds_since(start) < 5.0) read_some(fd, &received, 0.5, &eof);
  }
  close(fd);
  const size_t end = received.find("\r\n\r\n");
  if (end == std::string::npos) return response;
  response.head = received.substr(0, end);
  response.body = received.substr(end + 4);
  response.status = status_of(response.head);
  return response;
}

RawWsClient::~RawWsClient() {
  drop();
}

bool RawWsClient::open(int port) {
  fd_ = connect_loopback(port);
  return fd_ >= 0;
}

bool RawWsClient::connect(int port, const std::string& path, const std::string& extra_headers) {
  fd_ = connect_loopback(port);
  if (fd_ < 0) return false;
  const std::string request = "GET " + path +
                              " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                              "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                              "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                              "Sec-WebSocket-Version: 13\r\n" +
                              extra_headers + "\r\n";
  if (!write_all(fd_, request)) return false;
  const auto start = std::chrono::steady_clock::now();
  size_t end = std::string::npos;
  while ((end = buffer_.find("\r\n\r\n")) == std::string::npos && seconds_since(start) < 5.0) {
    bool eof = false;
    read_some(fd_, &buffer_, 0.5, &eof);
    if (eof) break;
  }
  if (end == std::string::npos) return false;
  handshake_status_ = status_of(buffer_);
  buffer_.erase(0, end + 4);
  return handshake_status_ == 101;
}

bool RawWsClient::send_raw(std::string_view bytes) {
  return fd_ >= 0 && write_all(fd_, bytes);
}

bool RawWsClient::send_frame_header(int opcode, std::size_t payload_size, bool fin) {
  std::string header;
  header.push_back(static_cast<char>((fin ? 0x80 : 0x00) | (opcode & 0x0f)));
  if (payload_size < 126) {
    header.push_back(static_cast<char>(0x80 | payload_size));
  } else if (payload_size <= 0xffff) {
    header.push_back(static_cast<char>(0x80 | 126));
    header.push_back(static_cast<char>(payload_size >> 8));
    header.push_back(static_cast<char>(payload_size & 0xff));
  } else {
    header.push_back(static_cast<char>(0x80 | 127));
    for (int shift = 56; shift >= 0; shift -= 8) {
      header.push_back(static_cast<char>((static_cast<uint64_t>(payload_size) >> shift) & 0xff));
    }
  }
  header.append("\x11\x22\x33\x44", 4);  // the mask
  return send_raw(header);
}

bool RawWsClient::send_frame(int opcode, std::string_view payload, bool fin) {
  if (!send_frame_header(opcode, payload.size(), fin)) return false;
  static constexpr char kMask[4] = {0x11, 0x22, 0x33, 0x44};
  std::string masked(payload);
  for (size_t i = 0; i < masked.size(); ++i) masked[i] ^= kMask[i % 4];
  return send_raw(masked);
}

bool RawWsClient::read_more(double timeout_s) {
  bool eof = false;
  const bool got = read_some(fd_, &buffer_, timeout_s, &eof);
  if (eof) closed_ = true;
  return got;
}

std::optional<RawWsClient::Message> RawWsClient::receive(double timeout_s) {
  if (fd_ < 0) return std::nullopt;
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    // a whole frame in the buffer?
    if (buffer_.size() >= 2) {
      const auto* b = reinterpret_cast<const unsigned char*>(buffer_.data());
      uint64_t size = b[1] & 0x7f;
      size_t header = 2;
      if (size == 126 && buffer_.size() >= 4) {
        size = (uint64_t{b[2]} << 8) | b[3];
        header = 4;
      } else if (size == 127 && buffer_.size() >= 10) {
        size = 0;
        for (int i = 0; i < 8; ++i) size = (size << 8) | b[2 + i];
        header = 10;
      } else if (size >= 126) {
        header = 0;  // length not complete yet
      }
      if (header > 0 && buffer_.size() >= header + size) {
        Message message;
        message.opcode = b[0] & 0x0f;
        message.payload = buffer_.substr(header, size);
        buffer_.erase(0, header + size);
        return message;
      }
    }
    const double left = timeout_s - seconds_since(start);
    if (closed_ || left <= 0 || !read_more(left)) {
      if (closed_ || seconds_since(start) >= timeout_s) return std::nullopt;
    }
  }
}

std::optional<std::string> RawWsClient::receive_text_where(
    const std::function<bool(const std::string&)>& accept, double timeout_s) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const double left = timeout_s - seconds_since(start);
    if (left <= 0) return std::nullopt;
    const auto message = receive(left);
    if (!message) return std::nullopt;
    if (message->opcode == 1 && accept(message->payload)) return message->payload;
  }
}

void RawWsClient::drop() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
}

}  // namespace kw
