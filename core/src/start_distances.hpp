#pragma once
// BFS distances from agents' starts, computed when first asked for and kept in a small
// least-recently-used cache. Rectangle reasoning needs them to prove that an agent cannot
// reach a rectangle ahead of its path's clock; few agents ever get that far, so a cache of a
// fixed byte budget serves them without a table per agent on the large maps.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "heuristic.hpp"

namespace weecbs {

class StartDistances {
 public:
  void init(int cells, int agents, size_t budget_bytes);
  // Distances from `start` (agent's start cell) to every cell. The tables of the last two
  // calls stay valid (at least two slots, least recently used evicted first).
  const uint16_t* get(int agent, int start, GridBfs& bfs);
  size_t bytes() const { return tables_.size() * static_cast<size_t>(cells_) * sizeof(uint16_t); }

 private:
  int cells_ = 0, capacity_ = 0;
  std::vector<std::vector<uint16_t>> tables_;  // up to capacity_ slots, one allocation each
  std::vector<int32_t> slot_of_;               // per agent, -1 when not cached
  std::vector<int32_t> agent_in_;              // per slot, -1 when free
  std::vector<uint64_t> used_;                 // per slot, last use (LRU)
  uint64_t clock_ = 0;
};

}  // namespace weecbs
