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

// a clock at `rate_hz`, paced or not, started now; how long `ticks` waits take
std::chrono::nanoseconds waits(double rate_hz, bool paced, int ticks) {
  PaceClock clock({.paced = paced, .rate_hz = rate_hz});
  const Clock::time_point t0 = Clock::now();
  clock.start(t0);
  for (int k = 0; k < ticks; ++k) clock.wait();
  return Clock::now() - t0;
}

TEST(PaceClock, PacedWaitsTakeTheirTimeAndUnpacedOnesNone) {
  EXPECT_GE(waits(100.0, true, 5), std::chrono::milliseconds(50));
  EXPECT_LT(waits(100.0, false, 1000), std::chrono::milliseconds(50));
}

}  // namespace
}  // namespace kw
