// What the views need about the selected CT node, derived from the trace once per selection
// (paths, conflicts and constraints need walks up the tree and a conflict scan).
#pragma once

#include "weecbs/trace_data.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace weecbs::viewer {

struct AgentBox {
  int32_t r0 = 0, c0 = 0, r1 = -1, c1 = -1;  // rows/cols a path touches (empty when r1 < r0)
};

struct NodeDetail {
  int32_t node = -1;
  std::vector<std::span<const int32_t>> paths;  // by agent (empty span: not planned on this branch)
  std::vector<AgentBox> boxes;                  // bounding box of each path, for culling
  std::vector<int32_t> lbs;
  std::vector<Conflict> conflicts;                  // all conflicts among the node's paths
  std::vector<Constraint> constraints;              // on the branch root..node
  std::vector<std::span<const int32_t>> old_paths;  // by agent: the parent's path of each replanned agent
  std::vector<uint8_t> replanned;                   // by agent: planned at this node
  int32_t makespan = 0;                             // last time any agent moves
  int64_t path_cells = 0;                           // total cells over all paths (draw budget)
};

void build_node_detail(const TraceData& d, int node, NodeDetail& out);

// The cell of a path at time t (agents wait at their goal after arriving); -1 when empty.
inline int32_t cell_at(std::span<const int32_t> path, int64_t t) {
  if (path.empty()) return -1;
  if (t < 0) t = 0;
  return path[t < static_cast<int64_t>(path.size()) ? static_cast<size_t>(t) : path.size() - 1];
}

}  // namespace weecbs::viewer
