// The play loop's clock (docs/design.md §9): one tick per 30 Hz frame, paced to the wall clock,
// or as fast as possible (the same results, docs/live.md). A tick that starts more than a period
// after it was due counts as late; after a stall (or a pause) the clock restarts from now rather
// than racing through the missed ticks.
#pragma once

#include <chrono>

#include "core/conventions.h"

namespace kw {

struct PaceOptions {
  bool paced = true;             // false: as fast as possible, never waiting
  double rate_hz = kPoseRateHz;  // ticks per second
  // a tick this many periods behind restarts the clock from now; 0: never (the soak measures how
  // far behind the loop falls)
  double restart_after_periods = 4.0;
};

class PaceClock {
 public:
  using Clock = std::chrono::steady_clock;

  explicit PaceClock(const PaceOptions& options = {});

  // the schedule starts at `now`: the first tick is due a period later
  void start(Clock::time_point now);
  // waits until the next tick is due (returns at once when not paced)
  void wait();
  // The next tick's due time when it is `now`: advances the schedule, counts a late tick and
  // restarts after a stall. wait() sleeps until it.
  Clock::time_point next_due(Clock::time_point now);

  bool paced() const { return options_.paced; }
  Clock::duration period() const { return period_; }
  long late_ticks() const { return late_ticks_; }  // ticks begun more than a period late
  long restarts() const { return restarts_; }

 private:
  PaceOptions options_;
  Clock::duration period_;
  Clock::time_point next_;
  long late_ticks_ = 0;
  long restarts_ = 0;
};

}  // namespace kw
