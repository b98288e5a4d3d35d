// The one linked cursor of a run: which CT node, low-level search, pop and plan time the
// views show. Every pane reads and moves this one struct, so selecting anywhere moves the
// others: a search belongs to one CT node, a pop to one search and one plan time
// (model/replay.hpp moves them together).
#pragma once

#include <cstdint>

namespace weecbs::viewer {

struct Cursor {
  int32_t node = -1;    // selected CT node (-1: none)
  int32_t search = -1;  // selected low-level search (TraceData::searches id) of that node (-1: none)
  int64_t pop = -1;     // selected pop within the search, 0-based (-1: none)
  double t = 0;         // plan time on the map; fractional between steps while playing
  int32_t agent = -1;   // highlighted agent, also the conflict list's filter (-1: all)
};

}  // namespace weecbs::viewer
