#pragma once
// RateLimit: a token bucket per client. Input events (mouse moves arrive at the display's
// rate, 60-240 a second) pass while the client stays under `per_second` on average with bursts
// of `burst`; the excess is dropped, so one client cannot flood the session's event queue.
#include <algorithm>
#include <chrono>

namespace ambient::web {

class RateLimit {
 public:
  using Clock = std::chrono::steady_clock;
  RateLimit(double per_second, double burst) : rate_(per_second), burst_(burst), tokens_(burst) {}

  // Whether one more event at `now` is allowed (and counts it).
  bool allow(Clock::time_point now = Clock::now()) {
    if (started_) tokens_ = std::min(burst_, tokens_ + rate_ * std::chrono::duration<double>(now - last_).count());
    started_ = true;
    last_ = now;
    if (tokens_ < 1) return false;
    tokens_ -= 1;
    return true;
  }

 private:
  double rate_, burst_, tokens_;
  Clock::time_point last_{};
  bool started_ = false;
};

}  // namespace ambient::web
