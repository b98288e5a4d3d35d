#pragma once
// Deadline shared by the high and the low level, on the solve's clock (wall: steady_clock;
// cpu: the process CPU clock, CLOCK_PROCESS_CPUTIME_ID, which counts every thread of the
// process); also carries a cancel flag (the viewer's cancel button, the web page's time slices).
#include <time.h>

#include <atomic>
#include <chrono>
#include <limits>

#include "weecbs/options.hpp"

namespace weecbs {

// Seconds on `c` since an arbitrary origin.
inline double clock_seconds(SolverClock c) {
  if (c == SolverClock::Cpu) {
    timespec ts{};
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) == 0)
      return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class Deadline {
 public:
  Deadline() : start_(clock_seconds(clock_)) {}
  explicit Deadline(double seconds) : start_(clock_seconds(clock_)) { set_limit(seconds); }

  void set_clock(SolverClock c) { clock_ = c, start_ = clock_seconds(c); }
  void set_limit(double seconds) { end_ = seconds <= 0 || seconds > 1e9 ? kNever : start_ + seconds; }
  void restart() { start_ = clock_seconds(clock_); }
  bool expired() const {
    return (cancel_ && cancel_->load(std::memory_order_relaxed)) || clock_seconds(clock_) >= end_;
  }
  double elapsed() const { return clock_seconds(clock_) - start_; }
  void set_cancel_flag(const std::atomic<bool>* flag) { cancel_ = flag; }
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }

 private:
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  SolverClock clock_ = SolverClock::Wall;
  double start_ = 0;
  double end_ = kNever;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace weecbs
