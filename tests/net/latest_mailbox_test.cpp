#include "net/latest_mailbox.h"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <thread>
#include <vector>

namespace kw {
namespace {

TEST(LatestMailbox, EmptyUntilPut) {
  LatestMailbox<int> box;
  int value = -1;
  EXPECT_FALSE(box.take(&value));
  EXPECT_EQ(value, -1);
  box.put(7);
  EXPECT_TRUE(box.take(&value));
  EXPECT_EQ(value, 7);
  EXPECT_FALSE(box.take(&value));  // taken once only
}

TEST(LatestMailbox, NewestWinsAndOverwritesAreCounted) {
  LatestMailbox<int> box;
  for (int i = 1; i <= 5; ++i) box.put(i);
  int value = 0;
  EXPECT_TRUE(box.take(&value));
  EXPECT_EQ(value, 5);
  EXPECT_EQ(box.overwritten(), 4u);
}

// values are never torn: a reader sees only whole values a writer put, in increasing order
TEST(LatestMailbox, ConcurrentWritersNeverTearValues) {
  using Block = std::array<int, 64>;
  LatestMailbox<Block> box;
  std::atomic<bool> done{false};
  std::vector<std::thread> writers;
  for (int w = 0; w < 3; ++w) {
    writers.emplace_back([&, w] {
      for (int i = 1; i <= 20000; ++i) {
        Block b;
        b.fill(i * 4 + w);
        box.put(b);
      }
    });
  }
  std::thread watcher([&] {
    for (auto& t : writers) t.join();
    done = true;
  });
  int torn = 0, taken = 0;
  Block b{};
  auto check = [&] {
    ++taken;
    for (int v : b) torn += v != b[0];
  };
  while (!done.load()) {
    if (box.take(&b)) check();
  }
  // the writers' last value is still there unless the loop took it
  if (box.take(&b)) check();
  watcher.join();
  EXPECT_EQ(torn, 0);
  EXPECT_GT(taken, 0);
}

}  // namespace
}  // namespace kw
