#pragma once
// Conflicts of one agent's path against the paths in a PathTable, typed as the solver
// splits them (target conflicts when target reasoning is on). Shared by the solver and
// the trace model so the viewer shows exactly the conflicts the solver saw.
#include <vector>

#include "path_table.hpp"
#include "weecbs/conflict.hpp"

namespace weecbs {

void detect_conflicts(const PathTable& table, int agent, PathRef path, bool target_reasoning,
                      std::vector<Conflict>& out);

}  // namespace weecbs
