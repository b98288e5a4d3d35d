#pragma once
// Multi-valued decision diagrams, reduced to what conflict classification needs: for each
// timestep of an agent's cost-L paths, the single cell all of them use (or -1 when they
// use several). Built forward with h pruning, then backward from the goal at L.
#include <cstdint>
#include <vector>

#include "constraint_table.hpp"
#include "weecbs/grid.hpp"

namespace weecbs {

class MddBuilder {
 public:
  void reset(const Grid& g);
  // Fills `singletons` (size L + 1). Returns false when no path of cost L exists.
  bool build(int start, int goal, int L, const uint16_t* h, const ConstraintTable& ct,
             std::vector<int32_t>& singletons);

 private:
  const Grid* grid_ = nullptr;
  std::vector<std::vector<int32_t>> levels_;
  std::vector<uint32_t> mark_;
  uint32_t stamp_ = 0;
  uint32_t next_stamp();
};

}  // namespace weecbs
