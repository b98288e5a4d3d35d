// The breakpoints panel: add conditions (an agent gets constrained, a search exceeds N pops,
// a split on a conflict type, cost or LB rises, a node chosen from a queue), then replay to
// the next / previous hit in the open run (keys b / B), or solve until one fires (the solve
// pauses with a snapshot run; Continue goes on to the next hit).
#pragma once

#include "model/breakpoints.hpp"
#include "model/run.hpp"

#include <string>
#include <vector>

namespace weecbs::viewer {

struct BreakUi {
  std::vector<Breakpoint> list;
  Breakpoint draft;
  uint64_t version = 0;  // bumped on every change of `list`
  // hits in the active run (rebuilt when the run or the list changes)
  uint64_t hits_for = 0;  // Run::serial
  uint64_t hits_version = ~0ull;
  std::vector<BreakHit> hits;
  int last_hit = -1;
};

struct BreakActions {
  bool run_until = false;  // solve the form's instance until a breakpoint fires
  bool resume = false;     // a paused solve goes on
  bool cancel = false;
};

// The hits of the list in `run` (cached in `ui`).
const std::vector<BreakHit>& break_hits(BreakUi& ui, const Run& run);
// Moves the run's cursor to the next (dir > 0) or previous hit; false if none.
bool step_break(BreakUi& ui, Run& run, int dir);

BreakActions draw_breakpoint_view(BreakUi& ui, Run* run, const BreakHit* paused, bool can_solve);

}  // namespace weecbs::viewer
