#include "mdd.hpp"

namespace weecbs {

void MddBuilder::reset(const Grid& g) {
  grid_ = &g;
  mark_.assign(static_cast<size_t>(g.cells()), 0);
  stamp_ = 0;
}

uint32_t MddBuilder::next_stamp() {
  if (++stamp_ == 0) {
    std::fill(mark_.begin(), mark_.end(), 0);
    stamp_ = 1;
  }
  return stamp_;
}

bool MddBuilder::build(int start, int goal, int L, const uint16_t* h, const ConstraintTable& ct,
                       std::vector<int32_t>& singletons) {
  const Grid& G = *grid_;
  singletons.assign(static_cast<size_t>(L) + 1, -1);
  if (static_cast<int>(levels_.size()) < L + 1) levels_.resize(static_cast<size_t>(L) + 1);
  for (int t = 0; t <= L; ++t) levels_[t].clear();
  if (ct.vertex_blocked(start, 0) || h[start] > L) return false;
  levels_[0].push_back(start);
  for (int t = 0; t < L; ++t) {  // forward: cells that can still reach the goal by L
    const uint32_t s = next_stamp();
    auto& nxt = levels_[t + 1];
    for (int u : levels_[t]) {
      for (int k = G.adj_begin[u]; k <= G.adj_begin[u + 1]; ++k) {
        const int v = k < G.adj_begin[u + 1] ? G.adj[k] : u;
        if (mark_[v] == s || t + 1 + h[v] > L) continue;
        if (u == goal && v == goal && t + 1 == L) continue;  // arriving before L is a cheaper path
        if (ct.vertex_blocked(v, t + 1) || (u != v && ct.edge_blocked(u, v, t + 1))) continue;
        mark_[v] = s;
        nxt.push_back(v);
      }
    }
    if (nxt.empty()) return false;
  }
  {  // the last level holds only the goal
    bool has_goal = false;
    for (int v : levels_[L]) has_goal |= v == goal;
    if (!has_goal) return false;
    levels_[L].assign(1, goal);
  }
  for (int t = L - 1; t >= 0; --t) {  // backward: keep cells with a successor kept at t + 1
    const uint32_t s = next_stamp();
    for (int v : levels_[t + 1]) mark_[v] = s;
    auto& cur = levels_[t];
    size_t kept = 0;
    for (int u : cur) {
      bool ok = false;
      for (int k = G.adj_begin[u]; k <= G.adj_begin[u + 1] && !ok; ++k) {
        const int v = k < G.adj_begin[u + 1] ? G.adj[k] : u;
        if (mark_[v] != s) continue;
        if (u == goal && v == goal && t + 1 == L) continue;
        if (u != v && ct.edge_blocked(u, v, t + 1)) continue;
        ok = true;
      }
      if (ok) cur[kept++] = u;
    }
    cur.resize(kept);
    if (cur.empty()) return false;
  }
  for (int t = 0; t <= L; ++t)
    if (levels_[t].size() == 1) singletons[t] = levels_[t][0];
  return true;
}

}  // namespace weecbs
