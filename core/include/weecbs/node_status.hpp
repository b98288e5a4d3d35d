#pragma once
// Where a constraint-tree node is in its life (the solver's CTNode and the trace's TraceNode).
#include <cstdint>

namespace weecbs {

enum class NodeStatus : uint8_t {
  Open,        // generated, waiting in the queues
  Expanded,    // split into children (or found to be the solution)
  Infeasible,  // some agent had no path under the branch's constraints
  Discarded,   // a child generated while its parent adopted a bypass instead
};

// The name the trace writes ("open", "expanded", "infeasible", "discarded").
inline const char* node_status_name(NodeStatus s) {
  switch (s) {
    case NodeStatus::Open: return "open";
    case NodeStatus::Expanded: return "expanded";
    case NodeStatus::Infeasible: return "infeasible";
    case NodeStatus::Discarded: return "discarded";
  }
  return "?";
}

}  // namespace weecbs
