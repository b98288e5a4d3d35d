#pragma once
// Formats the JSON trace (docs/trace.md) event by event onto a stream. Shared by the
// streaming file sink (events from the running solver) and write_trace (a whole TraceData,
// e.g. the viewer's live run), so there is one definition of the format's text.
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "ct_node.hpp"
#include "json_out.hpp"
#include "weecbs/conflict.hpp"
#include "weecbs/constraint.hpp"
#include "weecbs/trace_data.hpp"

namespace weecbs {

struct TraceNodeView {
  int id = 0, parent = -1, depth = 0;
  NodeStatus status = NodeStatus::Open;
  bool is_bypass = false;
  int64_t cost = 0, lb = 0;
  int32_t h = 0;
  double h_hat = 0;
  int32_t d = 0, num_conflicts = 0;
  std::span<const Constraint> constraints;
  struct Delta {
    int agent, lb;
    std::span<const int32_t> path;
  };
  std::vector<Delta> deltas;
};

class TraceJsonWriter {
 public:
  explicit TraceJsonWriter(std::ostream& out) : out_(out), j_(out) {}
  void header(const std::string& instance_json, const std::string& params_json);
  void node(const TraceNodeView& n);
  void expand(int node, int order, Queue q, const Conflict& split, double t_us);
  void solution(int node, Queue q, double t_us);
  void bypass(int node, int of);
  // r, w_h: NaN to leave them out
  void search_begin(int id, int node, int agent, int constraints, double r, double w_h, double t_us);
  void pop(int32_t cell, int32_t t, int32_t g, int32_t h, int32_t c, double f_open, double f_focal, uint32_t open,
           uint32_t focal, double f_best);
  void search_end(bool found, bool aborted, int lb, int conflicts, uint64_t expanded, uint64_t generated,
                  uint64_t pops_recorded, double dur_us, std::span<const int32_t> path);
  void finish(const std::string& truncation_json, const std::string& result_json);  // flushes; check the stream after

 private:
  static constexpr size_t kChunk = 4096;  // pops per column chunk: bounded memory
  void sep();
  void flush_pops();
  std::ostream& out_;
  JsonOut j_;
  PopColumns cols_;
  uint64_t events_ = 0;
  int chunks_ = 0;
};

}  // namespace weecbs
