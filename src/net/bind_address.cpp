#include "net/bind_address.h"

#include <arpa/inet.h>

#include <charconv>

#include "core/error.h"

namespace kw {

namespace {

constexpr const char* kSource = "bind address";

int parse_port(std::string_view text, std::string_view whole) {
  int port = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), port);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || port < 0 ||
      port > 65535) {
    throw InputError(kSource, 0,
                     "'" + std::string(whole) + "': port must be a number from 0 to 65535");
  }
  return port;
}

}  // namespace

BindAddress parse_bind_address(std::string_view text) {
  BindAddress address = default_bind_address();
  const size_t colon = text.rfind(':');
  if (colon == std::string_view::npos) {
    // a port alone: stay on loopback
    address.port = parse_port(text, text);
    return address;
  }
  std::string host(text.substr(0, colon));
  address.port = parse_port(text.substr(colon + 1), text);
  if (host.empty()) return address;
  if (host == "localhost") host = "127.0.0.1";
  if (host.front() == '[' || host.find(':') != std::string::npos) {
    throw InputError(kSource, 0,
                     "'" + std::string(text) + "': IPv6 is not supported by this civetweb build");
  }
  in_addr parsed{};
  if (inet_pton(AF_INET, host.c_str(), &parsed) != 1) {
    throw InputError(kSource, 0,
                     "'" + std::string(text) + "': host must be a numeric IPv4 address");
  }
  address.host = host;
  return address;
}

bool is_loopback_host(const std::string& host) {
  in_addr parsed{};
  if (inet_pton(AF_INET, host.c_str(), &parsed) != 1) return false;
  // 127.0.0.0/8, in network byte order
  return (ntohl(parsed.s_addr) >> 24) == 127;
}

std::string to_string(const BindAddress& address) {
  return address.host + ":" + std::to_string(address.port);
}

}  // namespace kw
