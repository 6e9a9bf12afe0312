#include "net/rate_limiter.h"

#include <gtest/gtest.h>

namespace kw {
namespace {

TEST(RateLimiter, BurstThenSustainedRate) {
  RateLimiter limiter(100.0, 10.0);
  int allowed = 0;
  for (int i = 0; i < 50; ++i) allowed += limiter.allow(0.0);
  EXPECT_EQ(allowed, 10);  // the burst, all at t = 0
  // one second later: 100 more tokens, but the bucket holds only 10
  allowed = 0;
  for (int i = 0; i < 50; ++i) allowed += limiter.allow(1.0);
  EXPECT_EQ(allowed, 10);
  // just under 100/s every event passes
  allowed = 0;
  for (int i = 1; i <= 1000; ++i) allowed += limiter.allow(1.0 + i * 0.0101);
  EXPECT_EQ(allowed, 1000);
}

TEST(RateLimiter, FloodIsHeldToTheRate) {
  RateLimiter limiter(120.0, 60.0);
  int allowed = 0;
  // 10 000 events/s for 2 s
  for (int i = 0; i < 20000; ++i) allowed += limiter.allow(i * 1e-4);
  EXPECT_NEAR(allowed, 60 + 2 * 120, 2);
}

}  // namespace
}  // namespace kw
