#pragma once
// The parts of the trace format shared by the writers and the reader: names of enums
// and the header / result objects (small, so they use nlohmann_json).
#include <nlohmann/json.hpp>

#include "weecbs/solver.hpp"
#include "weecbs/trace.hpp"
#include "weecbs/trace_data.hpp"

namespace weecbs::trace_format {

nlohmann::json instance_json(const Instance& inst);
nlohmann::json instance_json(const TraceData& d);
nlohmann::json params_json(const TraceParams& p);
nlohmann::json params_json(const SolverOptions& o, const TraceOptions& t);
nlohmann::json result_json(const Stats& s);
nlohmann::json truncation_json(const TraceTruncation& t);

// The CT node fields every trace carries, copied by name (one place: CTNode -> TraceNode for
// the live model, CTNode or TraceNode -> TraceNodeView for the JSON writer; a field added to
// the node and the trace goes here; see docs/architecture.md).
template <class From, class To>
void copy_node_fields(const From& n, To& t) {
  t.id = n.id;
  t.parent = n.parent;
  t.depth = n.depth;
  t.status = n.status;
  t.is_bypass = n.is_bypass;
  t.cost = n.cost;
  t.lb = n.lb;
  t.h = n.h;
  t.h_hat = n.h_hat;
  t.d = n.d;
  t.num_conflicts = n.num_conflicts;
}

const char* status_name(NodeStatus s);
bool parse_node_status(const std::string& s, NodeStatus& out);
bool parse_queue(const std::string& s, Queue& out);
bool parse_status(const std::string& s, Status& out);
bool parse_conflict_type(const std::string& s, ConflictType& out);
bool parse_cardinality(const std::string& s, Cardinality& out);
// Constraint types are written as small integers (their enum values).

}  // namespace weecbs::trace_format
