#pragma once
// h for the low level: BFS distance to each agent's goal on the static grid.
// Stored as uint16 per cell per agent (half the memory of int; 1000 agents on a
// 256x256 map take 131 MB). Distances above kMaxDist saturate, which keeps h
// admissible and consistent; kUnreachable marks cells that cannot reach the goal.
#include <cstdint>
#include <vector>

#include "big_buffer.hpp"
#include "weecbs/grid.hpp"

namespace weecbs {

class Deadline;

struct DistanceTables {
  static constexpr uint16_t kUnreachable = 0xFFFF;
  static constexpr uint16_t kMaxDist = 0xFFFE;
  int cells = 0;
  BigBuffer<uint16_t> data;  // agent-major: data[a * cells + c]

  const uint16_t* of(int agent) const { return data.data() + static_cast<size_t>(agent) * cells; }
};

// BFS on a copy of the grid padded with a blocked border, so neighbours are fixed offsets
// without bounds checks or adjacency lookups (4x faster than walking the CSR lists; it
// dominates preprocessing on the 256x256 maps). One instance per thread.
class GridBfs {
 public:
  explicit GridBfs(const Grid& g);
  // Distances from `source` to every cell into out[0 .. cells), kUnreachable where unreachable.
  void run(int source, uint16_t* out);

 private:
  int width_, height_, pw_;
  std::vector<uint16_t> init_;     // padded: kUnreachable on free cells, 0 on blocked ones
  std::vector<uint16_t> blocked_;  // unpadded: 0xFFFF on blocked cells
  std::vector<uint16_t> dist_;
  std::vector<int32_t> queue_;
};

// One BFS per goal. Returns false if the deadline passed first.
bool compute_distances(const Grid& g, const std::vector<int>& goals, DistanceTables& out, const Deadline* deadline);

}  // namespace weecbs
