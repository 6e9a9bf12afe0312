// A token bucket: up to `rate_per_s` events per second sustained, `burst` at once. One per client,
// used only by that client's network thread.
#pragma once

#include <algorithm>

namespace kw {

class RateLimiter {
 public:
  RateLimiter(double rate_per_s, double burst)
      : rate_per_s_(rate_per_s), burst_(std::max(burst, 1.0)), tokens_(burst_) {}

  // Whether an event at time now_s (seconds on any monotonic clock, non-decreasing) is allowed;
  // an allowed event spends one token.
  bool allow(double now_s) {
    if (has_time_)
      tokens_ = std::min(burst_, tokens_ + std::max(0.0, now_s - last_s_) * rate_per_s_);
    has_time_ = true;
    last_s_ = now_s;
    if (tokens_ < 1.0) return false;
    tokens_ -= 1.0;
    return true;
  }

 private:
  double rate_per_s_;
  double burst_;
  double tokens_;
  double last_s_ = 0.0;
  bool has_time_ = false;
};

}  // namespace kw
