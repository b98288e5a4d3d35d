// The bytes of each export (the platform writes them: atomically on disk, or as a download).
#pragma once

#include "model/run.hpp"

#include <string>

namespace weecbs::viewer {

std::string export_name(const Run& run, const std::string& suffix);  // "<label><suffix>", safe characters
std::string stats_csv_text(const Run& run);                          // header + one row, as `weecbs --stats` writes
std::string paths_file_text(const Run& run, int node);               // "Agent i: (r,c)->..." of the node's paths
// The run's JSON trace (the loaded file, or the in-app solve's copy); false + error if none.
bool trace_json_text(const Run& run, std::string& out, std::string& error);

}  // namespace weecbs::viewer
