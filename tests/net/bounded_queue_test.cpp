#include "net/bounded_queue.h"

#include <gtest/gtest.h>

#include <string>

namespace kw {
namespace {

TEST(BoundedQueue, FifoAndFull) {
  BoundedQueue<std::string> queue(3);
  EXPECT_TRUE(queue.push("a"));
  EXPECT_TRUE(queue.push("b"));
  EXPECT_TRUE(queue.push("c"));
  EXPECT_FALSE(queue.push("d"));  // full: refused, nothing lost from the queue
  std::string out;
  EXPECT_TRUE(queue.try_pop(&out));
  EXPECT_EQ(out, "a");
  EXPECT_TRUE(queue.push("e"));  // wraps around
  for (const char* expected : {"b", "c", "e"}) {
    EXPECT_TRUE(queue.try_pop(&out));
    EXPECT_EQ(out, expected);
  }
  EXPECT_FALSE(queue.try_pop(&out));
}

}  // namespace
}  // namespace kw
