// Human-readable text for cells, conflicts and constraints: (row,col) as the paths file and
// the MovingAI tools write them, the paper's terms for the rest.
#pragma once

#include "weecbs/conflict.hpp"
#include "weecbs/constraint.hpp"
#include "weecbs/grid.hpp"
#include "weecbs/observer.hpp"
#include "weecbs/stats.hpp"

#include <span>
#include <string>

namespace weecbs::viewer {

std::string cell_text(const Grid& g, int cell);
std::string conflict_text(const Grid& g, const Conflict& c);
std::string constraint_text(const Grid& g, const Constraint& c);
std::string path_text(const Grid& g, std::span<const int32_t> path, size_t max_cells = 64);
const char* queue_name(Queue q);  // "CLEANUP", "OPEN", "FOCAL"

}  // namespace weecbs::viewer
