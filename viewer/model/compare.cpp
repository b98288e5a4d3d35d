#include "model/compare.hpp"

#include "model/describe.hpp"
#include "model/run.hpp"

#include <algorithm>
#include <tuple>

namespace weecbs::viewer {
namespace {

using Key = std::vector<std::tuple<int32_t, int, int32_t, int32_t, int32_t, int32_t>>;

Key branch_key(const TraceData& d, int n) {
  Key k;
  for (const Constraint& c : d.constraints_of(n))
    k.emplace_back(c.agent, static_cast<int>(c.type), c.cell, c.cell2, c.t0, c.t1);
  std::sort(k.begin(), k.end());
  if (d.nodes[n].is_bypass) k.emplace_back(-1, -1, -1, -1, -1, -1);  // bypass children match bypass children
  return k;
}

std::string same_instance(const TraceData& a, const TraceData& b) {
  if (a.grid.width != b.grid.width || a.grid.height != b.grid.height || a.grid.free != b.grid.free)
    return "the maps differ";
  if (a.starts != b.starts || a.goals != b.goals)
    return "the agents differ (" + std::to_string(a.agents()) + " vs " + std::to_string(b.agents()) + ")";
  return "";
}

}  // namespace

int64_t node_pops(const TraceData& d, int node) {
  if (node < 0 || node >= static_cast<int>(d.nodes.size())) return 0;
  int64_t p = 0;
  for (int s : d.nodes[node].searches) p += static_cast<int64_t>(d.searches[s].expanded);
  return p;
}

void build_comparison(const Run& ra, const Run& rb, Comparison& c) {
  c = Comparison{};
  c.a = &ra, c.b = &rb;
  c.a_serial = ra.serial, c.b_serial = rb.serial;
  if (!ra.data || !rb.data) return;
  const TraceData& A = *ra.data;
  const TraceData& B = *rb.data;
  c.problem = same_instance(A, B);
  const int na = ra.nodes(), nb = rb.nodes();
  c.a_to_b.assign(na, -1), c.b_to_a.assign(nb, -1);
  c.a_m.assign(na, -1), c.b_m.assign(nb, -1);

  auto add = [&](int pa, int pb, int parent, Side s) {
    const int id = static_cast<int>(c.m_a.size());
    c.m_a.push_back(pa), c.m_b.push_back(pb), c.side.push_back(s), c.diverges.push_back(0);
    TraceNode n;
    n.id = id;
    n.parent = parent;
    n.depth = parent < 0 ? 0 : c.merged.nodes[parent].depth + 1;
    c.merged.set_node(n, {}, {});
    if (pa >= 0) c.a_m[pa] = id;
    if (pb >= 0) c.b_m[pb] = id;
    return id;
  };
  // a run's unmatched subtree goes in whole, on its own side
  auto add_subtree = [&](const TraceData& d, bool is_a, int root, int parent) {
    std::vector<std::pair<int, int>> stack{{root, parent}};
    while (!stack.empty()) {
      auto [x, p] = stack.back();
      stack.pop_back();
      const int id = add(is_a ? x : -1, is_a ? -1 : x, p, is_a ? Side::OnlyA : Side::OnlyB);
      const auto& ch = d.nodes[x].children;
      for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back({*it, id});
    }
  };
  if (na == 0 && nb == 0) return;
  if (na == 0 || nb == 0 || !c.problem.empty()) {
    if (na) add_subtree(A, true, 0, -1);
    if (nb) add_subtree(B, false, 0, -1);
  } else {
    std::vector<std::tuple<int, int, int>> queue{{0, 0, add(0, 0, -1, Side::Both)}};
    c.a_to_b[0] = 0, c.b_to_a[0] = 0;
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const auto [x, y, m] = queue[qi];
      const auto& ca = A.nodes[x].children;
      const auto& cb = B.nodes[y].children;
      std::vector<Key> kb;
      kb.reserve(cb.size());
      for (int v : cb) kb.push_back(branch_key(B, v));
      std::vector<uint8_t> used(cb.size(), 0);
      bool differ = ca.size() != cb.size();
      for (int u : ca) {
        const Key ku = branch_key(A, u);
        int hit = -1;
        for (size_t j = 0; j < cb.size(); ++j)
          if (!used[j] && kb[j] == ku) {
            hit = static_cast<int>(j);
            break;
          }
        if (hit < 0) {
          differ = true;
          add_subtree(A, true, u, m);
          continue;
        }
        used[hit] = 1;
        const int v = cb[hit];
        c.a_to_b[u] = v, c.b_to_a[v] = u;
        queue.push_back({u, v, add(u, v, m, Side::Both)});
      }
      for (size_t j = 0; j < cb.size(); ++j)
        if (!used[j]) differ = true, add_subtree(B, false, cb[j], m);
      c.diverges[m] = differ;
    }
    // nodes of either run not reached from the root (a dropped record's descendants)
  }
  for (int u = 0; u < na; ++u)
    if (c.a_m[u] < 0 && A.nodes[u].parent < 0 && u != 0) add_subtree(A, true, u, -1);
  for (int v = 0; v < nb; ++v)
    if (c.b_m[v] < 0 && B.nodes[v].parent < 0 && v != 0) add_subtree(B, false, v, -1);

  build_tree_layout(c.merged, {}, c.layout);

  // summary: where each run's work went
  auto side = [&](const Run& r, const std::vector<int32_t>& to_other, CompareSide& s) {
    const TraceData& d = *r.data;
    s.nodes = r.nodes();
    s.expansions = static_cast<int64_t>(d.expansions.size());
    s.calls = d.result.stats.ll_calls;
    for (int n = 0; n < r.nodes(); ++n) {
      const int64_t p = node_pops(d, n);
      s.pops += p;
      const bool shared = to_other[n] >= 0;
      (shared ? s.shared : s.only)++;
      (shared ? s.shared_pops : s.only_pops) += p;
      if (n == 0) s.root_pops = p;
      if (shared && r.sequence_pos[n] >= 0 && d.nodes[n].expansion >= 0) ++s.shared_expansions;
    }
  };
  side(ra, c.a_to_b, c.sa);
  side(rb, c.b_to_a, c.sb);
  // the shallowest divergence (rows are by depth, left to right)
  for (const TreeRow& row : c.layout.rows) {
    for (int m : row.ids)
      if (c.diverges[m]) {
        c.first_divergence = m;
        break;
      }
    if (c.first_divergence >= 0) break;
  }
  if (!c.problem.empty()) {
    c.summary = "not the same instance: " + c.problem;
  } else if (c.first_divergence < 0) {
    c.summary = "the two CTs are the same (every node matches)";
  } else {
    const int x = c.m_a[c.first_divergence], y = c.m_b[c.first_divergence];
    const TraceNode& na_ = A.nodes[x];
    const TraceNode& nb_ = B.nodes[y];
    std::string s = "diverge at ";
    s += x == 0 ? "the root" : "A's node " + std::to_string(x) + " / B's node " + std::to_string(y);
    s += " (depth " + std::to_string(na_.depth) + "): ";
    if (na_.cost != nb_.cost || na_.num_conflicts != nb_.num_conflicts)
      s += "its paths differ (cost " + std::to_string(na_.cost) + " vs " + std::to_string(nb_.cost) + ", conflicts " +
           std::to_string(na_.num_conflicts) + " vs " + std::to_string(nb_.num_conflicts) + "); ";
    if (na_.has_split && nb_.has_split)
      s += "A splits on " + conflict_text(A.grid, na_.split) + ", B on " + conflict_text(B.grid, nb_.split);
    else if (na_.has_split != nb_.has_split)
      s += na_.has_split ? "only A expands it" : "only B expands it";
    else
      s += "different children";
    c.summary = s;
  }
}

int counterpart(const Comparison& c, bool from_a, int node) {
  const Run* r = from_a ? c.a : c.b;
  const auto& to = from_a ? c.a_to_b : c.b_to_a;
  if (!r || !r->data) return -1;
  for (int x = node, guard = 0; x >= 0 && x < static_cast<int>(to.size()) && guard <= r->nodes();
       x = r->data->nodes[x].parent, ++guard)
    if (to[x] >= 0) return to[x];
  return -1;
}

}  // namespace weecbs::viewer
