#include "vertex_cover.hpp"

#include <algorithm>
#include <numeric>

namespace weecbs {
namespace {

// Exact branch and bound on one component (vertices 0..n-1, weights >= 1); -1 when it
// needs more than `budget` search nodes. Vertices go in order of degree; a vertex takes
// the least value its assigned neighbours need, or more up to its largest edge weight.
struct ExactCover {
  const std::vector<std::vector<std::pair<int, int>>>& adj;
  std::vector<int> x, order, pos;
  long budget;
  int best = 0;

  ExactCover(const std::vector<std::vector<std::pair<int, int>>>& a, long b)
      : adj(a), x(a.size(), 0), order(a.size()), pos(a.size()), budget(b) {
    std::iota(order.begin(), order.end(), 0);
    // ties by index: std::sort is not stable, and the budget makes the order matter
    std::sort(order.begin(), order.end(),
              [&](int p, int q) { return adj[p].size() != adj[q].size() ? adj[p].size() > adj[q].size() : p < q; });
    for (size_t i = 0; i < order.size(); ++i) pos[order[i]] = static_cast<int>(i);
    for (size_t v = 0; v < adj.size(); ++v)
      for (auto [u, w] : adj[v]) best += u > static_cast<int>(v) ? w : 0;  // one endpoint per edge: feasible
  }
  void dfs(int i, int sum) {
    if (sum >= best || --budget < 0) return;
    if (i == static_cast<int>(order.size())) {
      best = sum;
      return;
    }
    const int v = order[i];
    int need = 0, most = 0;
    for (auto [u, w] : adj[v]) {
      most = std::max(most, w);
      if (pos[u] < i) need = std::max(need, w - x[u]);
    }
    for (int val = need; val <= most; ++val) {
      x[v] = val;
      dfs(i + 1, sum + val);
    }
    x[v] = 0;
  }
};

int exact_cover(int, const std::vector<std::vector<std::pair<int, int>>>& adj, long budget) {
  ExactCover e(adj, budget);
  e.dfs(0, 0);
  return e.budget < 0 ? -1 : e.best;
}

}  // namespace

int min_weighted_vertex_cover(int n, const std::vector<WeightedEdge>& edges, int exact_limit) {
  std::vector<std::vector<std::pair<int, int>>> adj(n);
  for (const WeightedEdge& e : edges) {
    if (e.w <= 0 || e.u == e.v) continue;
    adj[e.u].push_back({e.v, e.w});
    adj[e.v].push_back({e.u, e.w});
  }
  std::vector<int> comp(n, -1);
  int total = 0;
  for (int s = 0; s < n; ++s) {
    if (comp[s] >= 0 || adj[s].empty()) continue;
    std::vector<int> members = {s};
    comp[s] = s;
    for (size_t i = 0; i < members.size(); ++i)
      for (auto [u, w] : adj[members[i]])
        if (comp[u] < 0) comp[u] = s, members.push_back(u);
    const int m = static_cast<int>(members.size());
    if (m <= exact_limit) {
      std::vector<int> local(n, -1);
      for (int i = 0; i < m; ++i) local[members[i]] = i;
      std::vector<std::vector<std::pair<int, int>>> ladj(m);
      for (int i = 0; i < m; ++i)
        for (auto [u, w] : adj[members[i]]) ladj[i].push_back({local[u], w});
      const int exact = exact_cover(m, ladj, 200000);
      if (exact >= 0) {
        total += exact;
        continue;
      }
    }
    {
      // greedy matching by weight: disjoint edges each need their own increase
      std::vector<WeightedEdge> es;
      for (int v : members)
        for (auto [u, w] : adj[v])
          if (u > v) es.push_back({v, u, w});
      std::sort(es.begin(), es.end(), [](const WeightedEdge& a, const WeightedEdge& b) {
        return a.w != b.w ? a.w > b.w : (a.u != b.u ? a.u < b.u : a.v < b.v);  // total: same on every std library
      });
      std::vector<char> used(n, 0);
      for (const WeightedEdge& e : es)
        if (!used[e.u] && !used[e.v]) used[e.u] = used[e.v] = 1, total += e.w;
    }
  }
  return total;
}

}  // namespace weecbs
