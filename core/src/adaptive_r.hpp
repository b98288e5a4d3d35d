#pragma once
// --r adaptive: the relative conflict weight r of the wf low level chosen per low-level
// search from what the solve has observed so far (docs/solver.md, "Adaptive r").
//
// The paper's trade-off: a larger r spends more low-level nodes per call to return paths
// with fewer conflicts, which the high level then resolves with CT expansions, each of which
// costs low-level calls again. The rule prices a call made with r, in low-level nodes per
// unit of the agent's start-goal distance d, as
//     cost(r) = N(r) + C(r) * (K * N(r) + H)
// N(r), C(r): the call's nodes and the conflicts its path is left with, per (d + 1);
// K: planning calls per CT expansion so far (after the root; 2 before any expansion);
// H: heuristic low-level nodes per CT expansion, per (d + 1) of the mean agent.
// So a conflict costs the K calls (at the same r) and the heuristic work its expansion needs.
//
// It walks a ladder of r values: most calls use the current r; every kExplorePeriod-th call
// tries a neighbour on the ladder (alternating down and up). Calls late in a solve cost more
// than early ones (more constraints, more paths to conflict with), so a neighbour is compared
// only with the current r's calls of the same stretch of the solve: once a neighbour has
// kSamples samples and is cheaper by kMargin than the concurrent calls of the current r, the
// walk moves there; either way its samples are then discarded.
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
  static constexpr int kStartArm = 2;       // r = 4, next to the paper's default r = 5
  static constexpr int kExplorePeriod = 4;  // every 4th call tries a neighbour
  static constexpr int kSamples = 4;        // a neighbour's samples before it is judged
  static constexpr double kMargin = 0.1;    // it must be 10% cheaper to be taken

  struct Work {  // the solve so far
    int64_t ll_calls = 0, ct_expanded = 0, root_calls = 0, heuristic_nodes = 0;
    double mean_dist = 0;  // mean start-goal distance of the agents
  };
  // The arm (index into kLadder) for the next search.
  int choose(const Work& w);
  // The search run with `arm` found a path: `expanded` pops, `conflicts` left, for an agent
  // whose start-goal distance is `dist`.
  void observe(int arm, uint64_t expanded, int conflicts, int dist);

  static double r_of(int arm) { return kLadder[arm]; }
  int best() const { return best_; }
  int moves() const { return moves_; }
  double calls_per_expansion() const { return k_; }

 private:
  struct Sums {
    double nodes = 0, conflicts = 0;
    int n = 0;
  };
  double cost(const Sums& s) const;
  Sums cur_;    // the current arm's calls since the last judgement
  Sums probe_;  // the neighbour's samples
  int probe_arm_ = -1;
  int best_ = kStartArm;
  int moves_ = 0;
  int64_t calls_ = 0, explored_ = 0;
  double k_ = 2, h_ = 0;
};

}  // namespace weecbs
