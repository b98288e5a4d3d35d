// Breakpoints: conditions on the run's timeline (expansions and low-level searches in the
// order they happened). One scanner serves both uses: replaying a finished run (scan it
// once, then jump to the next / previous hit from the cursor) and running a solve until a
// condition (the solve job scans what each solver step added and pauses on a hit).
#pragma once

#include "model/work.hpp"

#include "weecbs/conflict.hpp"
#include "weecbs/observer.hpp"
#include "weecbs/trace_data.hpp"

#include <cstdint>
#include <queue>
#include <string>
#include <vector>

namespace weecbs::viewer {

struct Run;

enum class BreakKind : uint8_t {
  AgentConstrained,  // a branch adds a constraint on `agent` (hit at its replanning search)
  SearchOver,        // a low-level search pops more than `pops` nodes (hit at that pop)
  ConflictSplit,     // the high level splits on a conflict of type `conflict` (and cardinality)
  CostRises,         // the chosen node's cost is above the previous chosen node's
  LbRises,           // the LB (min f over open CT nodes) goes up
  ChosenFrom,        // a node is chosen from `queue` (CLEANUP, OPEN or FOCAL)
};

struct Breakpoint {
  BreakKind kind = BreakKind::AgentConstrained;
  bool enabled = true;
  int32_t agent = 0;
  int64_t pops = 1000;
  ConflictType conflict = ConflictType::Target;
  int cardinality = -1;  // -1 any, else a Cardinality
  Queue queue = Queue::Cleanup;
};

std::string describe(const Breakpoint& b);

struct BreakHit {
  ItemKind kind = ItemKind::Search;
  int32_t index = -1;  // search id, or choice position (expansions, then the solution)
  int32_t node = -1;   // CT node to select
  int64_t pop = -1;    // pop to select (SearchOver), else -1
  int32_t which = -1;  // index of the breakpoint that fired
  std::string why;
};

// Walks a TraceData in timeline order; scan() resumes where the last call stopped, so a
// live solve's data can be scanned after every step (items are complete at step ends).
class BreakScanner {
 public:
  void reset(std::vector<Breakpoint> bps);
  // Appends hits of the items added since the last call; `done`: the run has ended (its
  // solution choice may be scanned).
  void scan(const TraceData& d, bool done, std::vector<BreakHit>& hits);
  bool any_enabled() const;

 private:
  void on_search(const TraceData& d, int s, std::vector<BreakHit>& hits);
  void on_choice(const TraceData& d, int pos, int node, std::vector<BreakHit>& hits);
  void admit(const TraceData& d, int before);

  std::vector<Breakpoint> bps_;
  size_t next_search_ = 0, next_exp_ = 0, next_node_ = 0;
  bool solution_done_ = false;
  int64_t last_cost_ = -1;
  double last_lb_ = -1;
  int32_t tree_root_ = 0;  // the newest CT root admitted (a restart's, if any): nodes below it are closed
  using Entry = std::pair<double, int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
};

// All hits of `bps` in a finished run (cached in the run by the caller), in timeline order.
std::vector<BreakHit> find_hits(const Run& run, const std::vector<Breakpoint>& bps);
// The first hit after (dir > 0) or before (dir < 0) the cursor; -1 if none.
int next_hit(const Run& run, const std::vector<BreakHit>& hits, int dir);
// Timeline position of a hit and of the cursor (search items carry the pop as a tie-break).
int64_t hit_position(const Run& run, const BreakHit& h);
int64_t cursor_position(const Run& run);
// Moves the cursor to the hit (CT node, search, pop).
void go_to_hit(Run& run, const BreakHit& h);

}  // namespace weecbs::viewer
