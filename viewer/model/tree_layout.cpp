#include "model/tree_layout.hpp"

#include <algorithm>

namespace weecbs::viewer {
namespace {

// Working arrays of the algorithm, indexed by node id; index n is a virtual root above all
// real roots, so a trace with several roots (or none recorded) still lays out in one pass.
struct Walker {
  int n = 0;
  std::vector<int32_t> kid_begin, kids;  // visible children, CSR
  std::vector<int32_t> parent, number;   // number: 1-based index among siblings
  std::vector<double> x, mod, shift, change, mid;
  std::vector<int32_t> thread, ancestor;
  static constexpr double kDistance = 1.0;

  int count(int v) const { return kid_begin[v + 1] - kid_begin[v]; }
  int kid(int v, int i) const { return kids[kid_begin[v] + i]; }
  int next_left(int v) const { return count(v) ? kid(v, 0) : thread[v]; }
  int next_right(int v) const { return count(v) ? kid(v, count(v) - 1) : thread[v]; }

  void move_subtree(int wl, int wr, double s) {
    const double subtrees = number[wr] - number[wl];
    change[wr] -= s / subtrees;
    shift[wr] += s;
    change[wl] += s / subtrees;
    x[wr] += s;
    mod[wr] += s;
  }

  int apportion(int v, int i, int default_ancestor) {
    if (i == 0) return default_ancestor;
    const int p = parent[v];
    int vir = v, vor = v, vil = kid(p, i - 1), vol = kid(p, 0);
    double sir = mod[vir], sor = mod[vor], sil = mod[vil], sol = mod[vol];
    while (next_right(vil) >= 0 && next_left(vir) >= 0) {
      vil = next_right(vil);
      vir = next_left(vir);
      vol = next_left(vol);
      vor = next_right(vor);
      ancestor[vor] = v;
      const double s = (x[vil] + sil) - (x[vir] + sir) + kDistance;
      if (s > 0) {
        const int a = parent[ancestor[vil]] == p ? ancestor[vil] : default_ancestor;
        move_subtree(a, v, s);
        sir += s;
        sor += s;
      }
      sil += mod[vil];
      sir += mod[vir];
      sol += mod[vol];
      sor += mod[vor];
    }
    if (next_right(vil) >= 0 && next_right(vor) < 0) {
      thread[vor] = next_right(vil);
      mod[vor] += sil - sor;
    }
    if (next_left(vir) >= 0 && next_left(vol) < 0) {
      thread[vol] = next_left(vir);
      mod[vol] += sir - sol;
      default_ancestor = v;
    }
    return default_ancestor;
  }

  void execute_shifts(int v) {
    double s = 0, c = 0;
    for (int i = count(v) - 1; i >= 0; --i) {
      const int w = kid(v, i);
      x[w] += s;
      mod[w] += s;
      c += change[w];
      s += shift[w] + c;
    }
  }

  // The first walk's work at v once its children's subtrees are done: place each child
  // next to its left brother, push its subtree clear of the ones on its left, centre v.
  void finish(int v) {
    const int k = count(v);
    if (k == 0) return;
    int default_ancestor = kid(v, 0);
    for (int i = 0; i < k; ++i) {
      const int w = kid(v, i);
      const bool leaf = count(w) == 0;
      if (i > 0) {
        x[w] = x[kid(v, i - 1)] + kDistance;
        if (!leaf) mod[w] = x[w] - mid[w];
      } else {
        x[w] = leaf ? 0.0 : mid[w];
      }
      default_ancestor = apportion(w, i, default_ancestor);
    }
    execute_shifts(v);
    mid[v] = (x[kid(v, 0)] + x[kid(v, k - 1)]) / 2;
  }
};

}  // namespace

void build_tree_layout(const TraceData& d, const std::vector<uint8_t>& folded, TreeLayout& out) {
  const int n = static_cast<int>(d.nodes.size());
  auto is_folded = [&](int id) { return id < static_cast<int>(folded.size()) && folded[id]; };
  out = TreeLayout{};
  out.x.assign(n, 0.0f);
  out.depth.assign(n, 0);
  out.visible.assign(n, 0);
  out.subtree.assign(n, 1);

  std::vector<int32_t> par(n + 1, -1);
  for (int i = 0; i < n; ++i) {
    const int p = d.nodes[i].parent;
    if (p >= 0 && p < n && p != i)
      par[i] = p;
    else
      out.roots.push_back(i);
  }
  // Children as recorded (generation order); a child listed under a wrong parent is ignored.
  auto children_of = [&](int v, auto&& fn) {
    if (v == n) {
      for (int r : out.roots) fn(r);
      return;
    }
    for (int c : d.nodes[v].children)
      if (c >= 0 && c < n && par[c] == v) fn(c);
  };

  // Pre-order from the virtual root over all nodes (for depth and subtree sizes), and the
  // visible subset (not below a folded node). Explicit stack: trees can be thousands deep.
  std::vector<int32_t> order;
  order.reserve(n + 1);
  std::vector<uint8_t> vis(n + 1, 0);
  std::vector<int32_t> stack{n};
  vis[n] = 1;
  std::vector<int32_t> tmp;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    order.push_back(v);
    tmp.clear();
    children_of(v, [&](int c) { tmp.push_back(c); });
    for (auto it = tmp.rbegin(); it != tmp.rend(); ++it) {
      const int c = *it;
      out.depth[c] = v == n ? 0 : out.depth[v] + 1;
      vis[c] = vis[v] && !(v != n && is_folded(v));
      stack.push_back(c);
    }
  }
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    if (*it != n && par[*it] >= 0) out.subtree[par[*it]] += out.subtree[*it];

  Walker w;
  w.n = n;
  w.kid_begin.assign(n + 2, 0);
  w.parent.assign(n + 1, -1);
  w.number.assign(n + 1, 1);
  for (int v : order) {
    if (!vis[v]) continue;
    int k = 0;
    if (v == n || !is_folded(v))
      children_of(v, [&](int c) {
        w.parent[c] = v;
        w.number[c] = ++k;
      });
    w.kid_begin[v + 1] = k;
  }
  for (int v = 0; v <= n; ++v) w.kid_begin[v + 1] += w.kid_begin[v];
  w.kids.resize(w.kid_begin[n + 1]);
  {
    std::vector<int32_t> fill(w.kid_begin.begin(), w.kid_begin.end() - 1);
    for (int v : order)
      if (vis[v] && v != n && w.parent[v] >= 0) w.kids[fill[w.parent[v]]++] = v;
  }
  // kids must follow the sibling order of `number`, which the pre-order walk gives.
  w.x.assign(n + 1, 0);
  w.mod.assign(n + 1, 0);
  w.shift.assign(n + 1, 0);
  w.change.assign(n + 1, 0);
  w.mid.assign(n + 1, 0);
  w.thread.assign(n + 1, -1);
  w.ancestor.resize(n + 1);
  for (int v = 0; v <= n; ++v) w.ancestor[v] = v;

  // First walk in reverse pre-order: every node's subtree is finished before its parent.
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    if (vis[*it]) w.finish(*it);
  w.x[n] = w.mid[n];

  // Second walk: absolute x = preliminary x + the mods of all proper ancestors.
  std::vector<double> msum(n + 1, 0);
  double lo = 0, hi = 0;
  bool any = false;
  for (int v : order) {
    if (!vis[v] || v == n) continue;
    const int p = w.parent[v];
    msum[v] = msum[p] + w.mod[p];
    const double xv = w.x[v] + msum[v];
    out.x[v] = static_cast<float>(xv);
    out.visible[v] = 1;
    lo = any ? std::min(lo, xv) : xv;
    hi = any ? std::max(hi, xv) : xv;
    any = true;
    ++out.visible_count;
    out.max_depth = std::max(out.max_depth, out.depth[v]);
  }
  msum[n] = 0;
  // Shift so the leftmost node sits at 0.
  for (int v = 0; v < n; ++v)
    if (out.visible[v]) out.x[v] -= static_cast<float>(lo);
  out.min_x = 0;
  out.max_x = static_cast<float>(hi - lo);

  out.rows.assign(any ? out.max_depth + 1 : 0, TreeRow{});
  for (int v : order)
    if (v != n && out.visible[v]) out.rows[out.depth[v]].ids.push_back(v);
  for (TreeRow& r : out.rows) {
    std::stable_sort(r.ids.begin(), r.ids.end(), [&](int a, int b) { return out.x[a] < out.x[b]; });
    r.xs.resize(r.ids.size());
    for (size_t i = 0; i < r.ids.size(); ++i) r.xs[i] = out.x[r.ids[i]];
  }
}

}  // namespace weecbs::viewer
