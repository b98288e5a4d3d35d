#include "adaptive_r.hpp"

#include <algorithm>

namespace weecbs {

double AdaptiveR::cost(const Sums& s) const {
  if (s.n == 0) return 0;
  const double n = s.nodes / s.n, c = s.conflicts / s.n;
  return n + c * (k_ * n + h_);
}

int AdaptiveR::choose(const Work& w) {
  const int64_t ct_calls = w.ll_calls - w.root_calls;
  k_ = w.ct_expanded > 0 && ct_calls > 0 ? static_cast<double>(ct_calls) / static_cast<double>(w.ct_expanded) : 2.0;
  h_ = w.ct_expanded > 0
           ? static_cast<double>(w.heuristic_nodes) / static_cast<double>(w.ct_expanded) / (w.mean_dist + 1)
           : 0.0;

  if (probe_arm_ >= 0 && probe_.n >= kSamples) {  // judge the neighbour against the concurrent calls
    if (cur_.n > 0 && cost(probe_) < (1 - kMargin) * cost(cur_)) {
      best_ = probe_arm_;
      ++moves_;
      cur_ = probe_;
    }
    probe_ = Sums{};
    probe_arm_ = -1;
  }

  const int64_t call = calls_++;
  if (call % kExplorePeriod != kExplorePeriod - 1) return best_;
  if (probe_arm_ < 0) {  // a new neighbour: alternate down and up
    const int64_t e = explored_++;
    int arm = (e % 2 == 0) ? best_ - 1 : best_ + 1;
    if (arm < 0) arm = best_ + 1;
    if (arm >= kArms) arm = best_ - 1;
    probe_arm_ = arm;
    cur_ = Sums{};  // compare with the current arm's calls from now on
  }
  return probe_arm_;
}

void AdaptiveR::observe(int arm, uint64_t expanded, int conflicts, int dist) {
  const double per = 1.0 / (std::max(dist, 0) + 1.0);
  Sums& s = arm == probe_arm_ && arm != best_ ? probe_ : cur_;
  if (&s == &cur_ && arm != best_) return;  // a probe judged while its search ran
  s.nodes += static_cast<double>(expanded) * per;
  s.conflicts += static_cast<double>(conflicts) * per;
  ++s.n;
}

}  // namespace weecbs
