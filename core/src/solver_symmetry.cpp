// Symmetry reasoning: turning a chosen vertex or edge conflict into a corridor conflict
// split with range constraints (Li et al., "Pairwise Symmetry Reasoning for MAPF Search").
//
// Two agents crossing a corridor (a chain of cells with exactly two free neighbours,
// between endpoints e1 and e2, k steps apart) in opposite directions can only pass one
// after the other, so either a1 reaches e2 after a2 could have left the corridor at e1, or
// a2 reaches e1 after a1 could have left at e2:
//   branch 1: a1 may not be at e2 during [0, min(t1' - 1, t2 + k)]
//   branch 2: a2 may not be at e1 during [0, min(t2' - 1, t1 + k)]
// with t1 the earliest time a1 can reach e2 and t1' the earliest without the corridor
// (a bypass must stay allowed), and t2, t2' alike for a2 and e1.
#include <algorithm>
#include <cstdlib>

#include "search.hpp"

namespace weecbs {

int Search::earliest_arrival(int agent, int node, int target, bool avoid_corridor) {
  build_constraints(agent, node, nullptr);
  if (avoid_corridor)
    for (int c : corridor_cells_) ct_.add_vertex_range(c, 0, kInfTime);
  reach_h_.resize(static_cast<size_t>(inst_.grid.cells()));
  bfs_->run(target, reach_h_.data());
  if (reach_h_[inst_.starts[agent]] == DistanceTables::kUnreachable) return kInfTime;
  LLQuery q;
  q.agent = agent;
  q.start = inst_.starts[agent];
  q.goal = target;
  q.h = reach_h_.data();
  q.constraints = &ct_;
  q.reach_only = true;
  Policy astar;
  astar.kind = LowLevelKind::Focal;
  astar.w_so = 1;
  const LLResult& r = ll_.run(q, astar, &deadline_, nullptr);
  ++stats_.heuristic_ll_calls;
  stats_.heuristic_ll_expanded += static_cast<int64_t>(r.expanded);
  if (r.aborted) finish_aborted(r);
  return r.found ? static_cast<int>(r.path.size()) - 1 : kInfTime;
}

bool Search::corridor_split(int node, const Conflict& c, Conflict& out, Branches& split) {
  if (c.type != ConflictType::Vertex && c.type != ConflictType::Edge) return false;
  const Grid& G = inst_.grid;
  auto degree = [&](int cell) { return G.adj_begin[cell + 1] - G.adj_begin[cell]; };
  int v = c.cell1;
  if (degree(v) != 2 && c.type == ConflictType::Edge) v = c.cell2;
  if (degree(v) != 2) return false;

  // The corridor: walk both ways along degree-2 cells to the endpoints.
  corridor_cells_.assign(1, v);
  int ends[2];
  for (int dir = 0; dir < 2; ++dir) {
    int prev = v, cur = G.adj[G.adj_begin[v] + dir];
    while (degree(cur) == 2) {
      if (cur == v) return false;  // a cycle, not a corridor
      corridor_cells_.push_back(cur);
      const int a = G.adj[G.adj_begin[cur]], b = G.adj[G.adj_begin[cur] + 1];
      const int next = a == prev ? b : a;
      prev = cur;
      cur = next;
    }
    ends[dir] = cur;
  }
  if (ends[0] == ends[1]) return false;
  const int k = static_cast<int>(corridor_cells_.size()) + 1;  // steps from one endpoint to the other
  if (++corridor_stamp_ == 0) std::fill(corridor_mark_.begin(), corridor_mark_.end(), 0), corridor_stamp_ = 1;
  for (int x : corridor_cells_) corridor_mark_[x] = corridor_stamp_;
  auto inside = [&](int cell) { return corridor_mark_[cell] == corridor_stamp_; };

  // Each agent must cross it: enter at one endpoint, leave at the other.
  int entry[2], exit[2];
  const int agent[2] = {c.a1, c.a2};
  for (int i = 0; i < 2; ++i) {
    const PathRef p = cur_path_[agent[i]];
    int t = std::min(c.t, p.size - 1);
    if (!inside(p.cells[t]) && t > 0) --t;
    if (!inside(p.cells[t])) return false;
    int a = t, b = t;
    while (a >= 0 && inside(p.cells[a])) --a;
    while (b < p.size && inside(p.cells[b])) ++b;
    if (a < 0 || b >= p.size) return false;  // starts or ends inside the corridor
    entry[i] = p.cells[a];
    exit[i] = p.cells[b];
    if (entry[i] == exit[i]) return false;
  }
  if (entry[0] != exit[1] || entry[1] != exit[0]) return false;  // not opposite directions
  const int e1 = entry[0], e2 = exit[0];

  const int t1 = earliest_arrival(c.a1, node, e2, false);
  const int t1b = earliest_arrival(c.a1, node, e2, true);
  const int t2 = earliest_arrival(c.a2, node, e1, false);
  const int t2b = earliest_arrival(c.a2, node, e1, true);
  if (stats_.status != Status::Running || t1 >= kInfTime || t2 >= kInfTime) return false;
  const int end1 = static_cast<int>(std::min<int64_t>(t1b - 1, static_cast<int64_t>(t2) + k));
  const int end2 = static_cast<int>(std::min<int64_t>(t2b - 1, static_cast<int64_t>(t1) + k));
  if (end1 < 0 || end2 < 0) return false;
  out = c;
  out.type = ConflictType::Corridor;
  out.cell1 = e1;
  out.cell2 = e2;
  split.branch[0] = {Constraint::range(c.a1, e2, 0, end1)};
  split.branch[1] = {Constraint::range(c.a2, e1, 0, end2)};
  // Both branches must cut the current paths, or a child would repeat its parent.
  return violates(split.branch[0][0], c.a1) && violates(split.branch[1][0], c.a2);
}

// ---------------------------------------------------------------------------------------
// Rectangle reasoning (Li et al., "Symmetry-Breaking Constraints for Grid-Based MAPF",
// AAAI 2019, and its generalisation with entry points inside the paths, RM).
//
// Mirror the grid so both agents' paths move towards +x and +y around the conflict (v, t)
// and call Q(w) = t + (w.x - v.x) + (w.y - v.y) the clock: each step of such a "Manhattan
// stretch" of a path advances x + y by one, so both paths are at Q(w) when at w on their
// stretches ("on time"). Take a rectangle R whose rows are spanned by the stretch of H (the
// horizontal agent) and whose columns by the stretch of V, and the barriers: H's on-time
// cells of R's last column, V's of R's last row. The split
//   branch 1: H may not be at (R.x_max, y) at Q, y in R's rows
//   branch 2: V may not be at (x, R.y_max) at Q, x in R's columns
// loses no solution if, for every path of H (any cost), being on time at a barrier cell
// means crossing R on time from R's left edge, and for V from its top edge: two such grid
// paths (one left to right, one top to bottom) share a cell, at the same timestep Q there,
// which is a collision. Walk H's path back from the barrier: at time Q(w) - 1 it was at w
// or at a neighbour u. With E_H the earliest time H can be at a cell:
//   - not at w, and if u is in R, u is w's left or upper neighbour, on time, if
//     E_H >= Q on R;
//   - not above R's top row right of its first column if E_H(u) > Q(u) there;
//   - not right of or below R (there Q(u) = Q(w) + 1) if E_H(u) >= Q(u) - 1;
// so it leaves R only through the left edge, or starts on it (a start inside R at time 0).
// V alike with the column left of R. E is the BFS distance from the agent's start (a lower
// bound for every path), checked against the clock cell by cell, so no rectangle is used
// that the argument does not cover; the paths' stretches only propose candidates.
// The start-goal variant (SG) is the special case where both stretches are the whole
// paths; there E >= Manhattan distance already proves the conditions.
namespace {
constexpr int kMaxStretch = 128;  // steps on each side of the conflict (bounds the search for R)
constexpr size_t kMaxChecks = 8;  // candidate rectangles checked, largest first
}  // namespace

bool Search::find_rectangle(const Conflict& c, Rect& r, Branches& split, Conflict& out) {
  using P = XY;
  const Grid& G = inst_.grid;
  const bool rm = opt_.rectangle_kind == RectangleKind::RM;
  const int agent[2] = {c.a1, c.a2};
  const PathRef path[2] = {cur_path_[c.a1], cur_path_[c.a2]};
  auto pos = [&](int i, int t) { return path[i].cells[std::min(t, path[i].size - 1)]; };

  // The Manhattan stretches [from[i], to[i]] around t, grown one step at a time on both
  // agents so that neither fixes the direction of an axis alone.
  int dir[2] = {0, 0};  // sign of the x and y moves, 0 while unseen
  auto fits = [&](int a, int b) {
    const int mx = G.col(b) - G.col(a), my = G.row(b) - G.row(a);
    if (!mx && !my) return false;  // a wait ends a stretch
    int& d = mx ? dir[0] : dir[1];
    const int sgn = mx ? mx : my;
    if (d && d != sgn) return false;
    d = sgn;
    return true;
  };
  const int cap = rm ? kMaxStretch : 1 << 30;
  int from[2] = {c.t, c.t}, to[2] = {c.t, c.t};
  for (bool grew = true; grew;) {
    grew = false;
    for (int i = 0; i < 2; ++i) {
      if (from[i] > 0 && c.t - from[i] < cap && fits(pos(i, from[i] - 1), pos(i, from[i]))) --from[i], grew = true;
      if (to[i] < path[i].size - 1 && to[i] - c.t < cap && fits(pos(i, to[i]), pos(i, to[i] + 1))) ++to[i], grew = true;
    }
  }
  if (!rm)
    for (int i = 0; i < 2; ++i)
      if (from[i] != 0 || to[i] != path[i].size - 1) return false;  // SG: whole paths only
  const int dx = dir[0] ? dir[0] : 1, dy = dir[1] ? dir[1] : 1;
  auto mirror = [&](int cell) { return P{G.col(cell) * dx, G.row(cell) * dy}; };
  auto cell_of = [&](P m) { return G.in_bounds(m.y * dy, m.x * dx) ? G.cell(m.y * dy, m.x * dx) : -1; };
  const P v = mirror(c.cell1);
  auto clock = [&](P m) { return c.t + (m.x - v.x) + (m.y - v.y); };
  auto at = [&](int i, int t) { return mirror(pos(i, t)); };
  const P start[2] = {mirror(inst_.starts[c.a1]), mirror(inst_.starts[c.a2])};

  // Candidates: R's top-left corner from an entry pair (H's entry sets the first row, V's
  // the first column), its bottom-right from an exit pair. Along a stretch x and y only
  // grow, so each entry of H has one best entry of V (found with a moving pointer), and
  // each entry (exit) contains the next: rectangles only shrink down either list, so the
  // kMaxChecks largest use the first kMaxChecks of each.
  std::vector<RectCand>& cands = rect_cands_;
  cands.clear();
  rect_entries_.clear();
  rect_exits_.clear();
  for (int h = 0; h < 2; ++h) {
    const int V = 1 - h;
    const size_t e0 = rect_entries_.size(), x0 = rect_exits_.size();
    const int last_entry = rm ? c.t : from[h];
    for (int tau = from[h], sigma = from[V]; tau <= last_entry && rect_entries_.size() - e0 < kMaxChecks; ++tau) {
      const P sh = at(h, tau);
      while (rm && sigma < c.t && at(V, sigma).x < sh.x) ++sigma;
      const P sv = at(V, sigma);
      if (sv.x >= sh.x && sv.y <= sh.y) rect_entries_.push_back({{sv.x, sh.y}, tau, sigma});
    }
    const int first_exit = rm ? c.t : to[h];
    for (int tau = to[h], sigma = to[V]; tau >= first_exit && rect_exits_.size() - x0 < kMaxChecks; --tau) {
      const P gh = at(h, tau);
      while (rm && sigma > c.t && at(V, sigma).x > gh.x) --sigma;
      const P gv = at(V, sigma);
      if (gv.x <= gh.x && gv.y >= gh.y) rect_exits_.push_back({{gv.x, gh.y}, tau, sigma});
    }
    for (size_t e = e0; e < rect_entries_.size(); ++e)
      for (size_t x = x0; x < rect_exits_.size(); ++x) {
        const P lo = rect_entries_[e].p, hi = rect_exits_[x].p;
        if (lo.x != hi.x || lo.y != hi.y)
          cands.push_back({h, static_cast<int>(e), static_cast<int>(x), lo, hi,
                           static_cast<int64_t>(hi.x - lo.x + 1) * (hi.y - lo.y + 1)});
      }
  }
  if (cands.empty()) return false;
  const size_t n = std::min(kMaxChecks, cands.size());
  std::partial_sort(cands.begin(), cands.begin() + static_cast<std::ptrdiff_t>(n), cands.end(),
                    [](const RectCand& a, const RectCand& b) {
                      if (a.area != b.area) return a.area > b.area;
                      if (a.h != b.h) return a.h < b.h;  // a total order, so runs are deterministic
                      return a.entry != b.entry ? a.entry < b.entry : a.exit < b.exit;
                    });

  // Can agent i be at m before Q(m) + extra? Manhattan distance from the start first, the
  // BFS table only when that is not enough.
  auto early = [&](int i, P m, int extra, const uint16_t*& dist) {
    const int need = clock(m) + extra;
    if (std::abs(m.x - start[i].x) + std::abs(m.y - start[i].y) >= need) return false;
    const int cell = cell_of(m);
    if (cell < 0 || !G.free[cell]) return false;
    if (!dist) dist = start_dist_.get(agent[i], inst_.starts[agent[i]], *bfs_);
    return dist[cell] != DistanceTables::kUnreachable && dist[cell] < need;
  };
  auto valid = [&](const RectCand& k) {
    const uint16_t* dist[2] = {nullptr, nullptr};
    for (int y = k.lo.y; y <= k.hi.y; ++y)
      for (int x = k.lo.x; x <= k.hi.x; ++x)
        if (early(0, {x, y}, 0, dist[0]) || early(1, {x, y}, 0, dist[1])) return false;
    const int h = k.h, V = 1 - h;
    for (int x = k.lo.x + 1; x <= k.hi.x; ++x)  // H must not enter through the top edge
      if (early(h, {x, k.lo.y - 1}, 1, dist[h])) return false;
    for (int y = k.lo.y + 1; y <= k.hi.y; ++y)  // nor V through the left edge
      if (early(V, {k.lo.x - 1, y}, 1, dist[V])) return false;
    for (int i = 0; i < 2; ++i) {  // nor either agent step in on time from the right or from below
      for (int y = k.lo.y; y <= k.hi.y; ++y)
        if (early(i, {k.hi.x + 1, y}, -1, dist[i])) return false;
      for (int x = k.lo.x; x <= k.hi.x; ++x)
        if (early(i, {x, k.hi.y + 1}, -1, dist[i])) return false;
    }
    for (int i = 0; i < 2; ++i) {  // a start inside R, on time, must be on the entry edge
      const P s = start[i];
      const bool inside = s.x >= k.lo.x && s.x <= k.hi.x && s.y >= k.lo.y && s.y <= k.hi.y;
      if (inside && clock(s) == 0 && (i == h ? s.x != k.lo.x : s.y != k.lo.y)) return false;
    }
    return true;
  };
  auto cuts = [&](const std::vector<Constraint>& branch, int a) {
    for (const Constraint& x : branch)
      if (violates(x, a)) return true;
    return false;
  };
  for (size_t i = 0; i < n; ++i) {
    const RectCand& k = cands[i];
    if (!valid(k)) continue;
    const int H = agent[k.h], V = agent[1 - k.h];
    split.branch[0].clear();
    split.branch[1].clear();
    for (int y = k.lo.y; y <= k.hi.y; ++y) {
      const P b{k.hi.x, y};
      const int cell = cell_of(b);
      if (cell >= 0 && G.free[cell] && clock(b) >= 0) split.branch[0].push_back(Constraint::vertex(H, cell, clock(b)));
    }
    for (int x = k.lo.x; x <= k.hi.x; ++x) {
      const P b{x, k.hi.y};
      const int cell = cell_of(b);
      if (cell >= 0 && G.free[cell] && clock(b) >= 0) split.branch[1].push_back(Constraint::vertex(V, cell, clock(b)));
    }
    // Both branches must cut the current paths, or a child would repeat its parent.
    if (!cuts(split.branch[0], H) || !cuts(split.branch[1], V)) continue;
    const RectCorner &en = rect_entries_[k.entry], &ex = rect_exits_[k.exit];
    r.t_in[k.h] = en.t_h, r.t_in[1 - k.h] = en.t_v;
    r.t_out[k.h] = ex.t_h, r.t_out[1 - k.h] = ex.t_v;
    out = c;
    out.type = ConflictType::Rectangle;
    out.a1 = H;
    out.a2 = V;
    out.cell1 = cell_of(k.lo);
    out.cell2 = cell_of(k.hi);
    return true;
  }
  return false;
}

// Like the reference's RM: a barrier raises an agent's cost when all its shortest paths
// (cost == LB) pass its entry and exit corners at the stretch's times (MDD singletons),
// since between them every such path is an on-time staircase through R's far edge.
Cardinality Search::rectangle_cardinality(int node, const Conflict& c, const Rect& r) {
  int raised = 0;
  const int agent[2] = {c.a1, c.a2};
  for (int i = 0; i < 2; ++i) {
    const PathRef p = cur_path_[agent[i]];
    if (p.cost() != cur_lb_[agent[i]]) continue;
    const std::vector<int32_t>* s = mdd_singletons(agent[i], node);
    if (!s) continue;
    raised += (*s)[r.t_in[i]] == p.cells[r.t_in[i]] && (*s)[r.t_out[i]] == p.cells[r.t_out[i]];
  }
  return raised == 2 ? Cardinality::Cardinal : raised == 1 ? Cardinality::Semi : Cardinality::Non;
}

}  // namespace weecbs
