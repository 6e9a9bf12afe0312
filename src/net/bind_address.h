// Where the web server listens: "HOST:PORT" from the command line (issue 5, `--serve`).
#pragma once

#include <string>
#include <string_view>

namespace kw {

struct BindAddress {
  std::string host = "127.0.0.1";  // numeric IPv4 address ("localhost" is read as 127.0.0.1)
  int port = 8080;                 // 0: the system picks a free port (the server reports it)
};

inline BindAddress default_bind_address() {
  return {};
}

// Parses "HOST:PORT", ":PORT" or "PORT" (the host then stays 127.0.0.1, never all interfaces).
// Throws InputError (source "bind address") on anything else, e.g. a port outside 0..65535 or a
// host that is not a numeric IPv4 address (this civetweb build has no IPv6).
BindAddress parse_bind_address(std::string_view text);

// Whether a numeric IPv4 host is a loopback address (127.0.0.0/8): only this machine can connect.
bool is_loopback_host(const std::string& host);

// "HOST:PORT", as civetweb's listening_ports option wants it.
std::string to_string(const BindAddress& address);

}  // namespace kw
