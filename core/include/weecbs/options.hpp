#pragma once
// Everything that configures a solve. The CLI, the viewer and the tests fill this.
#include <cstdint>
#include <functional>
#include <string>

#include "weecbs/policy.hpp"

namespace weecbs {

enum class HighLevel : uint8_t { CBS, ECBS, EECBS, PP };
// Admissible high-level heuristic: none, cardinal conflict graph, dependency graph, weighted DG.
enum class HeuristicKind : uint8_t { Zero, CG, DG, WDG };
// Rectangle reasoning: SG needs both paths Manhattan-optimal from start to goal; RM takes
// the rectangle from the Manhattan stretches of the paths around the conflict.
enum class RectangleKind : uint8_t { SG, RM };

const char* to_string(HighLevel h);
bool parse_high_level(const std::string& s, HighLevel& out);
const char* to_string(HeuristicKind h);
bool parse_heuristic(const std::string& s, HeuristicKind& out);
const char* to_string(RectangleKind k);
bool parse_rectangle(const std::string& s, RectangleKind& out);

struct SolverOptions {
  HighLevel high_level = HighLevel::EECBS;
  Policy policy;                  // low-level policy; policy.w_so is the suboptimality bound
  bool target_conflicts = false;  // count "target" conflicts in the low level (the paper's original code)
  bool prioritize = true;         // classify conflicts with MDDs and split cardinal ones first
  bool bypass = true;
  bool target_reasoning = true;   // length constraints for agents resting at their goals
  bool corridor_reasoning = true; // range constraints for agents crossing a corridor
  bool rectangle_reasoning = true;// barrier constraints for agents crossing a rectangle
  RectangleKind rectangle_kind = RectangleKind::RM;
  HeuristicKind heuristic = HeuristicKind::WDG;
  uint64_t seed = 0;
  double time_limit = 60;         // seconds, including preprocessing
  int64_t node_limit = -1;        // CT nodes generated (-1: none)
  int64_t memory_limit_mb = -1;   // approximate solver memory (-1: none)

  double w_so() const { return policy.w_so; }
};

// Checks option values; returns an empty string when valid, else the problem.
std::string check_options(const SolverOptions& o);

}  // namespace weecbs
