#include "weecbs/validate.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace weecbs {

static std::string rc(const Grid& g, int c) {
  std::string s = "(";
  return s.append(std::to_string(g.row(c))).append(",").append(std::to_string(g.col(c))).append(")");
}

ValidationReport validate_solution(const Grid& g, const std::vector<int>& starts, const std::vector<int>& goals,
                                   const std::vector<std::vector<int>>& paths, std::optional<int64_t> claimed_cost,
                                   std::optional<int64_t> lb, std::optional<double> w_so) {
  ValidationReport rep;
  const size_t k = starts.size();
  if (paths.size() != k) {
    rep.fail("expected " + std::to_string(k) + " paths, got " + std::to_string(paths.size()));
    return rep;
  }
  size_t horizon = 0;
  for (size_t i = 0; i < k; ++i) {
    const auto& p = paths[i];
    const std::string who = "agent " + std::to_string(i);
    if (p.empty()) {
      rep.fail(who + ": empty path");
      continue;
    }
    horizon = std::max(horizon, p.size());
    if (p.front() != starts[i])
      rep.fail(who + ": starts at " + rc(g, p.front()) + ", not at its start " + rc(g, starts[i]));
    if (p.back() != goals[i]) rep.fail(who + ": ends at " + rc(g, p.back()) + ", not at its goal " + rc(g, goals[i]));
    for (size_t t = 0; t < p.size(); ++t) {
      if (p[t] < 0 || p[t] >= g.cells() || !g.free[p[t]]) {
        rep.fail(who + ": time " + std::to_string(t) + " is on a blocked or outside cell");
        break;
      }
      if (t > 0) {
        int dr = std::abs(g.row(p[t]) - g.row(p[t - 1])), dc = std::abs(g.col(p[t]) - g.col(p[t - 1]));
        if (dr + dc > 1)
          rep.fail(who + ": jumps from " + rc(g, p[t - 1]) + " to " + rc(g, p[t]) + " at time " + std::to_string(t));
      }
    }
    // cost: the time it last arrives at its goal (trailing waits at the goal are free)
    size_t last = p.size() - 1;
    while (last > 0 && p[last - 1] == p.back()) --last;
    rep.cost += static_cast<int64_t>(last);
  }
  if (!rep.ok) return rep;
  auto at = [&](size_t i, size_t t) { return t < paths[i].size() ? paths[i][t] : paths[i].back(); };
  // Past the horizon nobody moves, so checking one step beyond it covers the parked agents.
  for (size_t t = 0; t <= horizon; ++t) {
    std::map<int, size_t> who;
    for (size_t i = 0; i < k; ++i) {
      auto [it, fresh] = who.emplace(at(i, t), i);
      if (!fresh)
        rep.fail("vertex conflict: agents " + std::to_string(it->second) + " and " + std::to_string(i) + " at " +
                 rc(g, at(i, t)) + " at time " + std::to_string(t));
    }
    if (t == 0) continue;
    std::map<std::pair<int, int>, size_t> moves;
    for (size_t i = 0; i < k; ++i) {
      int u = at(i, t - 1), v = at(i, t);
      if (u == v) continue;
      auto it = moves.find({v, u});
      if (it != moves.end())
        rep.fail("swap conflict: agents " + std::to_string(it->second) + " and " + std::to_string(i) + " swap " +
                 rc(g, u) + " and " + rc(g, v) + " at time " + std::to_string(t));
      moves[{u, v}] = i;
    }
  }
  if (claimed_cost && *claimed_cost != rep.cost)
    rep.fail("claimed cost " + std::to_string(*claimed_cost) + " but the paths cost " + std::to_string(rep.cost));
  if (lb) {
    if (*lb > rep.cost)
      rep.fail("lower bound " + std::to_string(*lb) + " exceeds the cost " + std::to_string(rep.cost));
    if (w_so && static_cast<double>(rep.cost) > *w_so * static_cast<double>(*lb) + 1e-6)
      rep.fail("cost " + std::to_string(rep.cost) +
               " exceeds w_so * LB = " + std::to_string(*w_so * static_cast<double>(*lb)));
  }
  return rep;
}

}  // namespace weecbs
