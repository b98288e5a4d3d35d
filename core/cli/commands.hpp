#pragma once
// The `weecbs` commands. Each returns the process exit code:
// 0 solved / valid, 3 no solution within the limits, 2 bad input or usage, 1 internal error.
#include <ostream>

#include "args.hpp"

namespace weecbs {

int run_solve(const CliArgs& a, std::ostream& out, std::ostream& err);
int run_validate(const CliArgs& a, std::ostream& out, std::ostream& err);
int run_trace_info(const CliArgs& a, std::ostream& out);
int run_cli(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace weecbs
