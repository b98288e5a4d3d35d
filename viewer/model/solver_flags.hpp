// Solver parameters as the `weecbs` CLI spells them (--high-level ecbs -w 1.5 --r inf ...):
// the core's one flag table (weecbs/solver_flags.hpp: SolverFlags, parse_solver_flags,
// flags_text), so the viewer, the CLI and the .presets files agree.
#pragma once

#include "weecbs/solver_flags.hpp"

#include <string>
#include <vector>

namespace weecbs::viewer {

using weecbs::flags_text;
using weecbs::parse_solver_flags;
using weecbs::SolverFlags;

// A flag line ("--high-level ecbs -w 2") split at white space.
std::vector<std::string> split_flags(const std::string& line);

}  // namespace weecbs::viewer
