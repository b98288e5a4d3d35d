#include "weecbs/grid.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "text_lines.hpp"
#include "weecbs/error.hpp"

namespace weecbs {

int Grid::free_count() const {
  int n = 0;
  for (uint8_t f : free) n += f;
  return n;
}

bool Grid::adjacent(int a, int b) const {
  if (a == b) return false;
  int ra = row(a), rb = row(b), ca = col(a), cb = col(b);
  return (ra == rb && (ca - cb == 1 || cb - ca == 1)) || (ca == cb && (ra - rb == 1 || rb - ra == 1));
}

void Grid::finalize() {
  adj_begin.assign(static_cast<size_t>(cells()) + 1, 0);
  adj.clear();
  static const int dr[4] = {-1, 1, 0, 0};
  static const int dc[4] = {0, 0, -1, 1};
  for (int c = 0; c < cells(); ++c) {
    adj_begin[c] = static_cast<int32_t>(adj.size());
    if (!free[c]) continue;
    for (int k = 0; k < 4; ++k) {
      int r = row(c) + dr[k], cc = col(c) + dc[k];
      if (in_bounds(r, cc) && free[cell(r, cc)]) adj.push_back(cell(r, cc));
    }
  }
  adj_begin[cells()] = static_cast<int32_t>(adj.size());
}

static bool is_free_char(char ch) { return ch == '.' || ch == 'G' || ch == 'S'; }
static bool is_blocked_char(char ch) { return ch == '@' || ch == 'O' || ch == 'T' || ch == 'W'; }

Grid parse_map(std::istream& in, const std::string& filename) {
  TextLines lines(in, filename);
  Grid g;
  g.name = filename;
  int height = -1, width = -1;
  bool saw_type = false;
  std::string line;
  // Header: "type X", "height H", "width W" in any order, then "map".
  while (true) {
    if (!lines.next(line))
      throw InputError(filename, lines.number(), 0,
                       "unexpected end of file in the map header (expected 'type', 'height', 'width', 'map')");
    if (line.empty()) continue;
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    if (key == "map") break;
    if (key == "type") {
      std::string t;
      if (!(ss >> t)) throw InputError(filename, lines.number(), 1, "'type' needs a value");
      saw_type = true;
      continue;
    }
    if (key == "height" || key == "width") {
      long long v = 0;
      std::string rest;
      if (!(ss >> v) || (ss >> rest)) throw InputError(filename, lines.number(), 1, "'" + key + "' needs one integer");
      if (v <= 0 || v > 8192)
        throw InputError(filename, lines.number(), 1,
                         "'" + key + "' must be between 1 and 8192, got " + std::to_string(v));
      (key == "height" ? height : width) = static_cast<int>(v);
      continue;
    }
    throw InputError(
        filename, lines.number(), 1,
        "unexpected header line '" + TextLines::shorten(line) + "' (expected 'type', 'height', 'width' or 'map')");
  }
  if (!saw_type) throw InputError(filename, lines.number(), 0, "map header has no 'type' line");
  if (height < 0) throw InputError(filename, lines.number(), 0, "map header has no 'height' line");
  if (width < 0) throw InputError(filename, lines.number(), 0, "map header has no 'width' line");
  if (static_cast<long long>(width) * height > (1LL << 24))
    throw InputError(filename, lines.number(), 0, "map is too large (more than 16M cells)");
  g.width = width;
  g.height = height;
  g.free.assign(static_cast<size_t>(width) * height, 0);
  for (int r = 0; r < height; ++r) {
    if (!lines.next(line))
      throw InputError(filename, lines.number() + 1, 0,
                       "map has " + std::to_string(r) + " rows, header says height " + std::to_string(height));
    if (static_cast<int>(line.size()) < width)
      throw InputError(filename, lines.number(), static_cast<int>(line.size()) + 1,
                       "row " + std::to_string(r) + " has " + std::to_string(line.size()) +
                           " cells, header says width " + std::to_string(width));
    if (static_cast<int>(line.size()) > width)
      throw InputError(filename, lines.number(), width + 1,
                       "row " + std::to_string(r) + " is longer than width " + std::to_string(width));
    for (int c = 0; c < width; ++c) {
      char ch = line[c];
      if (is_free_char(ch))
        g.free[g.cell(r, c)] = 1;
      else if (!is_blocked_char(ch))
        throw InputError(
            filename, lines.number(), c + 1,
            std::string("unknown map character ") + TextLines::describe(ch) + " (free: . G S, blocked: @ O T W)");
    }
  }
  while (lines.next(line)) {
    if (!line.empty())
      throw InputError(filename, lines.number(), 1,
                       "extra content after the last map row (height is " + std::to_string(height) + ")");
  }
  g.finalize();
  return g;
}

Grid load_map(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, 0, "is a folder, not a map file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot open map file");
  return parse_map(in, path);
}

Grid grid_from_rows(const std::vector<std::string>& rows, const std::string& name) {
  std::ostringstream s;
  s << "type octile\nheight " << rows.size() << "\nwidth " << (rows.empty() ? 0 : rows[0].size()) << "\nmap\n";
  for (auto& r : rows) s << r << "\n";
  std::istringstream in(s.str());
  return parse_map(in, name);
}

}  // namespace weecbs
