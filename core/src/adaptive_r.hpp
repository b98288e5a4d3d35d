#pragma once
// --r adaptive: the relative conflict weight r of the wf low level chosen per low-level
// search from what the solve has observed so far (docs/solver.md, "Adaptive r").
//
// The paper's trade-off: a larger r spends more low-level nodes per call to return paths
// with fewer conflicts, which the high level would otherwise resolve with CT nodes. The rule
// prices both in low-level nodes. For each r of a ladder it keeps running means, per unit of
// the agent's start-goal distance, of the nodes a call expanded and the conflicts its path
// was left with, and picks the r minimising
//     cost(r) = E[nodes / (d + 1) | r] + kappa * E[conflicts / (d + 1) | r],
// where kappa, the price of one conflict, is the solve's own low-level nodes (planning and
// heuristic) per CT expansion so far (each expansion resolves one conflict). Exploration is
// deterministic: every kExplorePeriod-th call tries a ladder neighbour of the current best,
// alternating down and up (cost(r) is close to unimodal in log r, so a local walk suffices).
//
// r only reorders FOCAL, so the w_so bound holds whatever r is picked. No clock and no
// randomness: the same solve makes the same choices. Fixed-size state, no allocation.
#include <cstdint>
#include <limits>

namespace weecbs {

class AdaptiveR {
 public:
  static constexpr int kArms = 7;
  static constexpr double kLadder[kArms] = {1, 2, 4, 8, 16, 32, std::numeric_limits<double>::infinity()};
  static constexpr int kStartArm = 2;        // r = 4, next to the paper's default r = 5
  static constexpr int kExplorePeriod = 4;   // every 4th call explores a neighbour
  static constexpr int kKappaWarmup = 8;     // CT expansions before kappa is measured
  static constexpr double kMinWeight = 1.0 / 32;  // running means forget: weight >= 1/32

  // The arm (index into kLadder) for the next search. ll_nodes: low-level nodes of the
  // solve so far (planning plus heuristic searches), ll_calls: planning calls, ct_expanded:
  // CT expansions.
  int choose(int64_t ll_nodes, int64_t ll_calls, int64_t ct_expanded);
  // A search run with `arm` found a path: `expanded` pops, `conflicts` left, for an agent
  // whose start-goal distance is `dist`.
  void observe(int arm, uint64_t expanded, int conflicts, int dist);

  static double r_of(int arm) { return kLadder[arm]; }
  int best() const { return best_; }
  double kappa() const { return kappa_; }
  double cost(int arm) const { return arms_[arm].nodes + kappa_ * arms_[arm].conflicts; }
  int64_t samples(int arm) const { return arms_[arm].n; }

 private:
  struct Arm {
    double nodes = 0, conflicts = 0;  // running means per unit of distance
    int64_t n = 0;
  };
  Arm arms_[kArms];
  int best_ = kStartArm;
  int64_t calls_ = 0;
  int64_t explored_ = 0;
  double kappa_ = 0;
};

}  // namespace weecbs
