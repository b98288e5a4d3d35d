// The admissible high-level heuristics h of a CT node (f = g + h, g = sum of the agents'
// lower bounds): CG (cardinal conflict graph), DG (pairs that cannot both stay at their
// bounds) and WDG (how much more such a pair needs), each covered by a (weighted) minimum
// vertex cover. A pair's joint lower bound comes from a small two-agent CBS with A* low
// level and a node limit, memoised by the two agents' constraint sets.
#include <algorithm>
#include <cmath>

#include "conflict_detect.hpp"
#include "search.hpp"
#include "vertex_cover.hpp"

namespace weecbs {
namespace {
constexpr int kSubCbsExpansions = 4;  // the reference's node limit for the two-agent CBS
}

bool Search::compute_h(CTNode& n) {
  move_to(n.id);
  n.h_computed = true;
  if (opt_.heuristic == HeuristicKind::Zero || n.conflicts.empty()) return true;
  std::vector<WeightedEdge> edges;
  if (opt_.heuristic == HeuristicKind::CG) {
    classify(n);
    for (const Conflict& c : n.conflicts)
      if (c.card == Cardinality::Cardinal) edges.push_back({c.a1, c.a2, 1});
  } else {
    std::vector<uint64_t> pairs;
    for (const Conflict& c : n.conflicts)
      pairs.push_back((static_cast<uint64_t>(std::min(c.a1, c.a2)) << 32) |
                      static_cast<uint32_t>(std::max(c.a1, c.a2)));
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    for (uint64_t p : pairs) {
      const int a = static_cast<int>(p >> 32), b = static_cast<int>(p & 0xffffffffu);
      const int joint = pair_lower_bound(a, b, n.id);
      if (stats_.status != Status::Running) return true;  // a limit hit inside: the caller stops
      if (joint < 0) return false;                        // this pair has no solution under the node's constraints
      const int delta = joint - cur_lb_[a] - cur_lb_[b];
      if (delta > 0) edges.push_back({a, b, opt_.heuristic == HeuristicKind::DG ? 1 : delta});
    }
  }
  const int h = min_weighted_vertex_cover(inst_.agents(), edges);
  n.h = std::max(n.h, h);  // keep pathmax if it was larger
  return true;
}

int Search::pair_lower_bound(int a, int b, int node) {
  const int ka = build_constraints(a, node, nullptr), kb = build_constraints(b, node, nullptr);
  const PairKey key{a, b, ka, kb};
  auto it = pair_cache_.find(key);
  if (it != pair_cache_.end()) return it->second;

  struct Sub {
    std::vector<Constraint> cons;  // added in the sub-CT (both agents)
    std::vector<int32_t> path[2];
    int lb[2] = {0, 0};
    int f() const { return static_cast<int>(path[0].size() + path[1].size()) - 2; }
  };
  const int agent[2] = {a, b};
  Policy astar;  // optimal low level: w = 1
  astar.kind = LowLevelKind::Focal;
  astar.w_so = 1;
  auto plan_one = [&](Sub& s, int i) -> bool {
    build_constraints(agent[i], node, &s.cons);
    pair_table_.remove(agent[i]);
    const std::vector<int32_t>& other = s.path[1 - i];
    if (!other.empty()) pair_table_.insert(agent[1 - i], PathRef{other.data(), static_cast<int32_t>(other.size())});
    LLQuery q;
    q.agent = agent[i];
    q.start = inst_.starts[agent[i]];
    q.goal = inst_.goals[agent[i]];
    q.h = dist_.of(agent[i]);
    q.constraints = &ct_;
    q.others = &pair_table_;
    q.seed = opt_.seed;
    const LLResult& r = ll_.run(q, astar, &deadline_, nullptr);
    pair_table_.remove(agent[1 - i]);
    ++stats_.heuristic_ll_calls;
    stats_.heuristic_ll_expanded += static_cast<int64_t>(r.expanded);
    if (r.aborted) finish_aborted(r);
    if (!r.found) return false;
    s.path[i].assign(r.path.begin(), r.path.end());
    s.lb[i] = r.lb;
    return true;
  };
  auto first_conflict = [&](const Sub& s, Conflict& out) -> bool {
    std::vector<Conflict> cs;
    pair_table_.insert(b, PathRef{s.path[1].data(), static_cast<int32_t>(s.path[1].size())});
    detect_conflicts(pair_table_, a, PathRef{s.path[0].data(), static_cast<int32_t>(s.path[0].size())},
                     opt_.target_reasoning, cs);
    pair_table_.remove(b);
    if (cs.empty()) return false;
    out = *std::min_element(cs.begin(), cs.end(), conflict_before);
    return true;
  };

  int result = -1;
  std::vector<Sub> open;
  Sub root;
  bool ok = true;
  for (int i = 0; i < 2 && ok; ++i) {  // a current path at its lower bound is already optimal
    const PathRef p = cur_path_[agent[i]];
    if (p.cost() == cur_lb_[agent[i]])
      root.path[i].assign(p.cells, p.cells + p.size), root.lb[i] = cur_lb_[agent[i]];
    else
      ok = plan_one(root, i);
  }
  if (ok) open.push_back(std::move(root));
  for (int expansions = 0; !open.empty() && stats_.status == Status::Running; ++expansions) {
    auto best = std::min_element(open.begin(), open.end(), [](const Sub& x, const Sub& y) { return x.f() < y.f(); });
    if (expansions == kSubCbsExpansions) {
      result = best->f();  // node limit: the best f still open bounds the pair from below
      break;
    }
    Sub cur = std::move(*best);
    open.erase(best);
    Conflict c;
    if (!first_conflict(cur, c)) {
      result = cur.f();
      break;
    }
    const Branches split = split_conflict(c);
    for (const auto& branch : split.branch) {
      Sub child = cur;
      child.cons.insert(child.cons.end(), branch.begin(), branch.end());
      bool feasible = true;
      for (int i = 0; i < 2 && feasible; ++i) {
        bool hit = false;  // replan the agents whose path breaks a new constraint
        const std::vector<int32_t>& p = child.path[i];
        for (const Constraint& k : branch) {
          if (k.type == ConstraintType::LengthMax && k.agent != agent[i]) {
            for (size_t t = static_cast<size_t>(k.t0); t < p.size() && !hit; ++t) hit = p[t] == k.cell;
          } else if (k.agent == agent[i]) {
            hit = true;
          }
        }
        if (hit) feasible = plan_one(child, i);
      }
      if (feasible) open.push_back(std::move(child));
    }
  }
  if (stats_.status == Status::Running) pair_cache_[key] = result;
  return result;
}

}  // namespace weecbs
