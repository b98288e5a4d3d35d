#pragma once
// A 4-connected grid map (MovingAI .map format). Cells are numbered row * width + col.
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace weecbs {

struct Grid {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> free;       // 1 = traversable
  std::vector<int32_t> adj_begin;  // CSR adjacency: neighbours of c are adj[adj_begin[c] .. adj_begin[c+1])
  std::vector<int32_t> adj;
  std::string name;  // file name the grid came from (for messages and traces)

  int cells() const { return width * height; }
  int cell(int row, int col) const { return row * width + col; }
  int row(int c) const { return c / width; }
  int col(int c) const { return c % width; }
  bool in_bounds(int row, int col) const { return row >= 0 && col >= 0 && row < height && col < width; }
  bool is_free(int c) const { return c >= 0 && c < cells() && free[c] != 0; }
  int free_count() const;
  bool adjacent(int a, int b) const;  // 4-neighbours (not equal)

  // Builds adjacency from `free`; call after filling width, height and free.
  void finalize();
};

// Parses a MovingAI map. Throws InputError naming file:line:col on any problem.
Grid parse_map(std::istream& in, const std::string& filename);
Grid load_map(const std::string& path);
// Builds a grid from rows of '.'/'@' characters (tests and generated instances).
Grid grid_from_rows(const std::vector<std::string>& rows, const std::string& name = "inline");

}  // namespace weecbs
