#include "net/bind_address.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace kw {
namespace {

TEST(BindAddress, DefaultsToLoopback) {
  EXPECT_EQ(default_bind_address().host, "127.0.0.1");
  EXPECT_TRUE(is_loopback_host(default_bind_address().host));
}

TEST(BindAddress, Forms) {
  EXPECT_EQ(to_string(parse_bind_address("127.0.0.1:8080")), "127.0.0.1:8080");
  EXPECT_EQ(to_string(parse_bind_address("0.0.0.0:9000")), "0.0.0.0:9000");
  EXPECT_EQ(to_string(parse_bind_address("localhost:0")), "127.0.0.1:0");
  // a port alone stays on loopback, never all interfaces
  EXPECT_EQ(to_string(parse_bind_address("8081")), "127.0.0.1:8081");
  EXPECT_EQ(to_string(parse_bind_address(":8082")), "127.0.0.1:8082");
}

TEST(BindAddress, BadInputIsRefused) {
  for (const char* text : {"", "127.0.0.1:", "127.0.0.1:70000", "127.0.0.1:-1", "127.0.0.1:80x",
                           "example.com:80", "[::1]:80", "1.2.3:80", "http://127.0.0.1:80"}) {
    EXPECT_THROW(parse_bind_address(text), InputError) << text;
  }
}

TEST(BindAddress, Loopback) {
  EXPECT_TRUE(is_loopback_host("127.0.0.1"));
  EXPECT_TRUE(is_loopback_host("127.8.9.10"));
  EXPECT_FALSE(is_loopback_host("0.0.0.0"));
  EXPECT_FALSE(is_loopback_host("192.168.1.2"));
  EXPECT_FALSE(is_loopback_host("128.0.0.1"));
  EXPECT_FALSE(is_loopback_host("localhost"));  // numeric only
}

}  // namespace
}  // namespace kw
