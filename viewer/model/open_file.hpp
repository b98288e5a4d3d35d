// What a file is and where a scen's map lives, for every way of opening (command line,
// drop, picker, recent list, bundled list).
#pragma once

#include "weecbs/grid.hpp"

#include <string>
#include <vector>

namespace weecbs::viewer {

enum class FileKind { Trace, Scen, Map, Unknown };

// By extension (.json, .scen, .map), else by the first bytes ('{', "version", "type").
FileKind file_kind(const std::string& path);

// The map a scen uses: the name in its first row, looked up next to the scen, in ../maps
// (MovingAI's layout) and in `extra_dirs`; else <scen stem minus -random-N/-even-N>.map.
// Returns "" when none exists; `tried` lists the candidates (for the error message).
std::string find_map_for_scen(const std::string& scen_path, const std::vector<std::string>& extra_dirs,
                              std::vector<std::string>* tried = nullptr);

// Rows of a scen against its map (throws InputError like the core parsers).
int count_scen_rows(const std::string& scen_path, const Grid& grid);

// Whole file as bytes; false (and `error`) when it cannot be read.
bool read_file_bytes(const std::string& path, std::string& out, std::string* error = nullptr);

}  // namespace weecbs::viewer
