#include "live/pace_clock.h"

#include <thread>

namespace kw {

PaceClock::PaceClock(const PaceOptions& options)
    : options_(options),
      // whole microseconds, as the loop always counted them
      period_(std::chrono::microseconds(static_cast<long>(1e6 / options.rate_hz))),
      next_(Clock::now()) {}

void PaceClock::start(Clock::time_point now) {
  next_ = now;
}

PaceClock::Clock::time_point PaceClock::next_due(Clock::time_point now) {
  next_ += period_;
  if (now > next_ + period_) ++late_ticks_;
  const auto behind = std::chrono::duration_cast<Clock::duration>(
      options_.restart_after_periods * std::chrono::duration<double>(period_));
  if (options_.restart_after_periods > 0.0 && next_ < now - behind) {
    next_ = now;
    ++restarts_;
  }
  return next_;
}

void PaceClock::wait() {
  if (!options_.paced) return;
  std::this_thread::sleep_until(next_due(Clock::now()));
}

}  // namespace kw
