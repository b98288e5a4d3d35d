// Where a run's work went, over time: which CT expansion each low-level search ran in, the
// chronological timeline of expansions and searches (the breakpoints and the linked cursor
// walk it), and the series the work-balance plots draw. Derived once per run on first use
// (a Run's trace no longer changes).
#pragma once

#include "weecbs/trace_data.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace weecbs::viewer {

struct Run;

enum class ItemKind : uint8_t { Search, Choice };

// One step of the run in the order it happened: a low-level search, or the high level
// choosing a node (an expansion, or the solution at the end).
struct TimelineItem {
  ItemKind kind = ItemKind::Search;
  int32_t index = 0;  // search id, or position in Run::sequence
};

struct WorkSeries {
  bool built = false;
  // by search id: the position in Run::sequence of the choice it ran after (-1: root planning)
  std::vector<int32_t> search_phase;
  std::vector<TimelineItem> timeline;
  std::vector<int32_t> search_item;  // by search id: index in timeline (-1: not recorded)
  std::vector<int32_t> choice_item;  // by sequence position: index in timeline

  // by sequence position (x of the "over expansions" plots)
  std::vector<float> cum_pops;  // LL pops (all, not only the recorded ones) so far, this choice's searches included
  std::vector<float> calls;     // LL calls made after this choice (its children's searches)
  std::vector<float> cost;      // the chosen node's sum of costs
  std::vector<float> f;         // its f = LB + h
  std::vector<float> lb;        // the run's LB at the choice: min f over the CT nodes still open
  // by search id (x of the "per low-level call" plots)
  std::vector<float> pops_per_call;        // pops (expanded) of each search
  std::vector<float> open_end, focal_end;  // OPEN and FOCAL sizes at its last recorded pop
  std::vector<float> r_per_call;           // wf's r of each search (inf as kRInf); empty when no search recorded one
  std::vector<float> wh_per_call;          // wf's w_h of each search (0: not recorded); empty when r_per_call is
  double r_min = NAN, r_max = NAN;         // over the searches that recorded an r (NaN: none)
  double wh_min = NAN, wh_max = NAN;       // over the searches that recorded a w_h
  std::vector<float> ct_per_call;          // CT expansions made before each search
  static constexpr float kRInf = 64;
  int64_t total_pops = 0, root_pops = 0;
  int64_t max_pops = 0;
  int32_t max_pops_search = -1;
  // a restart (restart_root): the first search and the first choice in the second tree (-1: none)
  int32_t restart_call = -1, restart_choice = -1;
};

void build_work(const Run& run, WorkSeries& out);

// The run's frontier LB rule, shared with the live breakpoint scanner: a node is open from
// the choice after its parent's (the root from the start) until it is chosen itself.
inline bool enters_frontier(const TraceNode& n) {
  return n.recorded && n.status != NodeStatus::Infeasible && n.status != NodeStatus::Discarded;
}
// A restart (--r adaptive, Stats::restart_at) starts a second CT: its root (parent -1, id > 0)
// is open from the first choice in it on, and every node of the first tree is closed from then.
inline bool is_restart_root(const TraceNode& n, int id) { return n.parent < 0 && id > 0; }
// The second root's id (-1: no restart).
int restart_root(const TraceData& d);
// A node leaves the frontier once it was chosen (at choice `chosen`, -1: never) before choice
// `pos`, or once it is older than the newest root admitted (`tree_root`: 0, or a restart's).
inline bool leaves_frontier(int node, int chosen, int pos, int tree_root) {
  return (chosen >= 0 && chosen < pos) || node < tree_root;
}

}  // namespace weecbs::viewer
