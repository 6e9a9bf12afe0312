#include "live/pace_clock.h"

#include <gtest/gtest.h>

namespace kw {
namespace {

using Clock = PaceClock::Clock;

TEST(PaceClock, TicksArePeriodsApartWhileTheLoopKeepsUp) {
  PaceClock clock;
  const Clock::time_point t0 = Clock::now();
  clock.start(t0);
  EXPECT_EQ(clock.period(), std::chrono::microseconds(33333));
  for (int k = 1; k <= 5; ++k)
    EXPECT_EQ(clock.next_due(t0 + (k - 1) * clock.period()), t0 + k * clock.period());
  EXPECT_EQ(clock.late_ticks(), 0);
  EXPECT_EQ(clock.restarts(), 0);
}

TEST(PaceClock, AStallIsOneLateTickAndTheClockRestartsFromNow) {
  PaceClock clock;
  const Clock::time_point t0 = Clock::now();
  clock.start(t0);
  const Clock::time_point stalled = t0 + 10 * clock.period();
  EXPECT_EQ(clock.next_due(stalled), stalled);  // no racing through the missed ticks
  EXPECT_EQ(clock.late_ticks(), 1);
  EXPECT_EQ(clock.restarts(), 1);
  EXPECT_EQ(clock.next_due(stalled), stalled + clock.period());
  EXPECT_EQ(clock.late_ticks(), 1);
}

TEST(PaceClock, WithoutRestartsEveryTickBehindCountsAsLate) {
  PaceOptions o;
  o.restart_after_periods = 0.0;
  PaceClock clock(o);
  const Clock::time_point t0 = Clock::now();
  clock.start(t0);
  const Clock::time_point stalled = t0 + 10 * clock.period();
  // the schedule stays: the ticks due at 1..8 periods are all more than a period late
  for (int k = 1; k <= 8; ++k) EXPECT_EQ(clock.next_due(stalled), t0 + k * clock.period());
  EXPECT_EQ(clock.late_ticks(), 8);
  EXPECT_EQ(clock.next_due(stalled), t0 + 9 * clock.period());  // within a period: not late
  EXPECT_EQ(clock.late_ticks(), 8);
  EXPECT_EQ(clock.restarts(), 0);
}

TEST(PaceClock, PacedWaitsTakeTheirTimeAndUnpacedOnesNone) {
  PaceOptions o;
  o.rate_hz = 100.0;
  PaceClock paced(o);
  const Clock::time_point t0 = Clock::now();
  paced.start(t0);
  for (int k = 0; k < 5; ++k) paced.wait();
  EXPECT_GE(Clock::now() - t0, std::chrono::milliseconds(50));
  o.paced = false;
  PaceClock fast(o);
  const Clock::time_point t1 = Clock::now();
  fast.start(t1);
  for (int k = 0; k < 1000; ++k) fast.wait();
  EXPECT_LT(Clock::now() - t1, std::chrono::milliseconds(50));
}

}  // namespace
}  // namespace kw
