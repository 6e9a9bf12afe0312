#include "net/server_replies.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace kw {
namespace {

TEST(ServerReplies, ErrorNamesCodeAndProblem) {
  const auto reply = nlohmann::json::parse(
      write_error_reply(ReplyError::kBadMessage, "joints[3] (Head): expected 3 elements"));
  EXPECT_EQ(reply["type"], "error");
  EXPECT_EQ(reply["code"], "bad_message");
  EXPECT_EQ(reply["message"], "joints[3] (Head): expected 3 elements");
}

TEST(ServerReplies, ProblemIsCutAndInvalidUtf8Replaced) {
  const std::string long_problem(1000, 'x');
  const auto reply = nlohmann::json::parse(write_error_reply(ReplyError::kTooLarge, long_problem));
  EXPECT_EQ(reply["message"].get<std::string>().size(), 300u);
  EXPECT_NO_THROW(nlohmann::json::parse(write_error_reply(ReplyError::kBusy, "a\xff\xfe")));
}

TEST(ServerReplies, HelloCarriesTheLimits) {
  NetLimits limits;
  limits.max_message_bytes = 1234;
  const auto hello = nlohmann::json::parse(write_hello(limits));
  EXPECT_EQ(hello["type"], "hello");
  EXPECT_EQ(hello["protocol"], "kinectwalker");
  EXPECT_EQ(hello["version"], 1);
  EXPECT_EQ(hello["limits"]["max_message_bytes"], 1234);
}

}  // namespace
}  // namespace kw
