#include "adaptive_r.hpp"

#include <algorithm>

namespace weecbs {

int AdaptiveR::choose(int64_t ll_nodes, int64_t ll_calls, int64_t ct_expanded) {
  // The price of a conflict: low-level nodes per CT expansion. Before the high level has
  // expanded enough nodes, assume each expansion costs two planning calls (its two children).
  if (ct_expanded >= kKappaWarmup) kappa_ = static_cast<double>(ll_nodes) / static_cast<double>(ct_expanded);
  else kappa_ = ll_calls > 0 ? 2.0 * static_cast<double>(ll_nodes) / static_cast<double>(ll_calls) : 0.0;

  int best = best_;
  for (int a = 0; a < kArms; ++a)
    if (arms_[a].n > 0 && (arms_[best].n == 0 || cost(a) < cost(best))) best = a;
  best_ = best;

  const int64_t call = calls_++;
  if (call % kExplorePeriod != kExplorePeriod - 1) return best_;
  const int64_t e = explored_++;
  int arm = (e % 2 == 0) ? best_ - 1 : best_ + 1;
  if (arm < 0) arm = best_ + 1;
  if (arm >= kArms) arm = best_ - 1;
  return arm;
}

void AdaptiveR::observe(int arm, uint64_t expanded, int conflicts, int dist) {
  Arm& s = arms_[arm];
  const double per = 1.0 / (std::max(dist, 0) + 1.0);
  ++s.n;
  const double w = std::max(1.0 / static_cast<double>(s.n), kMinWeight);
  s.nodes += w * (static_cast<double>(expanded) * per - s.nodes);
  s.conflicts += w * (static_cast<double>(conflicts) * per - s.conflicts);
}

}  // namespace weecbs
