#pragma once
// Edge-weighted minimum vertex cover for the high-level heuristics (CG, DG, WDG): give each
// agent a non-negative integer x_v so that x_u + x_v >= w_uv for every edge, minimising the
// sum. Exact by branch and bound per connected component; components too large for that
// get a weighted matching, which is still a lower bound, so the heuristic stays admissible.
#include <cstdint>
#include <vector>

namespace weecbs {

struct WeightedEdge {
  int u, v, w;
};

// Vertices are 0..n-1. Returns the optimum (or a lower bound on it for components with more
// than `exact_limit` vertices).
int min_weighted_vertex_cover(int n, const std::vector<WeightedEdge>& edges, int exact_limit = 12);

}  // namespace weecbs
