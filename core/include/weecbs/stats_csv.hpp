#pragma once
// One CSV row per run (the documented columns of --stats).
#include <string>

#include "weecbs/instance.hpp"
#include "weecbs/options.hpp"
#include "weecbs/stats.hpp"

namespace weecbs {

std::string stats_csv_header();
std::string stats_csv_row(const Instance& inst, const SolverOptions& opt, const Stats& s);
std::string stats_csv_row(const std::string& map, const std::string& scen, int agents, const SolverOptions& opt,
                          const Stats& s);
std::string stats_line(const Stats& s);  // the human-readable result line

}  // namespace weecbs
