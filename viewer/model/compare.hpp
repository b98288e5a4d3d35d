// Two runs of one instance compared (as CP-Profiler compares search trees): CT nodes are
// aligned by their branch constraint sequences -- the roots match, and a child of matched
// nodes matches the other run's child that added the same constraints (bypass children
// match bypass children in order). The merged CT holds every node once: shared, only in
// A, or only in B; a shared node whose children differ is where the runs diverge. The
// summary says where each run's work (expansions, low-level pops) went.
#pragma once

#include "model/tree_layout.hpp"

#include "weecbs/trace_data.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace weecbs::viewer {

struct Run;

enum class Side : uint8_t { Both, OnlyA, OnlyB };

struct CompareSide {
  int64_t nodes = 0, shared = 0, only = 0;
  int64_t expansions = 0, shared_expansions = 0;
  int64_t pops = 0, root_pops = 0, shared_pops = 0, only_pops = 0;  // low-level pops (all, not only recorded)
  int64_t calls = 0;
};

struct Comparison {
  const Run* a = nullptr;
  const Run* b = nullptr;
  uint64_t a_serial = 0, b_serial = 0;  // the runs it was built for (pointers may be reused)
  std::string problem;                  // not the same instance: why ("" = same)
  std::vector<int32_t> a_to_b, b_to_a;  // matched node of the other run (-1)
  std::vector<int32_t> a_m, b_m;        // node -> merged node
  std::vector<int32_t> m_a, m_b;        // merged node -> node of A / B (-1)
  std::vector<Side> side;               // by merged node
  std::vector<uint8_t> diverges;        // by merged node: shared, children differ
  TraceData merged;                     // the merged tree's shape (parents, children) for the layout
  TreeLayout layout;
  CompareSide sa, sb;
  int32_t first_divergence = -1;  // merged node (shallowest, then leftmost)
  std::string summary;            // the divergence in words
};

void build_comparison(const Run& a, const Run& b, Comparison& out);

// The other run's node for `node` of run A (from_a) or B: its match, else the match of its
// nearest matched ancestor (the place the other run has that is closest).
int counterpart(const Comparison& c, bool from_a, int node);

// LL pops of the searches run for a node (all pops, not only the recorded ones).
int64_t node_pops(const TraceData& d, int node);

}  // namespace weecbs::viewer
