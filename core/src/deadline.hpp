#pragma once
// Wall-clock deadline shared by the high and the low level; also carries a cancel flag
// (the viewer's cancel button, the web page's time slices).
#include <atomic>
#include <chrono>

namespace weecbs {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  Deadline() : start_(Clock::now()), end_(Clock::time_point::max()) {}
  explicit Deadline(double seconds) : start_(Clock::now()) { set_limit(seconds); }

  void set_limit(double seconds) {
    end_ = seconds <= 0 || seconds > 1e9 ? Clock::time_point::max()
                                         : start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }
  void restart() { start_ = Clock::now(); }
  bool expired() const { return (cancel_ && cancel_->load(std::memory_order_relaxed)) || Clock::now() >= end_; }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  void set_cancel_flag(const std::atomic<bool>* flag) { cancel_ = flag; }
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }

 private:
  Clock::time_point start_;
  Clock::time_point end_;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace weecbs
