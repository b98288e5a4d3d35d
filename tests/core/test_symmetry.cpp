// High-level heuristics (CG, DG, WDG) and corridor reasoning: admissible and sound (CBS
// stays optimal against the brute-force search), and each changes the CT where it applies.
#include <catch2/catch.hpp>
#include <random>

#include "helpers.hpp"
#include "vertex_cover.hpp"

using namespace weecbs;
using testing::make;
using testing::solve_checked;

namespace {
SolverOptions cbs(HeuristicKind h, bool corridor = true) {
  SolverOptions o;
  o.high_level = HighLevel::CBS;
  o.policy.w_so = 1;
  o.heuristic = h;
  o.corridor_reasoning = corridor;
  o.time_limit = 30;
  return o;
}
// A w x h grid whose cells are blocked with probability 1 / one_in; its free cells in `free`.
Grid random_grid(std::mt19937& rng, int w, int h, int one_in, std::vector<int>& free) {
  std::vector<std::string> rows(h, std::string(w, '.'));
  for (auto& r : rows)
    for (auto& ch : r) ch = rng() % one_in == 0 ? '@' : '.';
  Grid g = grid_from_rows(rows);
  free.clear();
  for (int c = 0; c < g.cells(); ++c)
    if (g.free[c]) free.push_back(c);
  return g;
}
bool well_formed(const Instance& inst) {  // random draws may put two agents on one cell
  try {
    check_instance(inst);
  } catch (...) {
    return false;
  }
  return true;
}
}  // namespace

TEST_CASE("vertex cover: exact on small graphs, a lower bound on large ones", "[heuristic]") {
  REQUIRE(min_weighted_vertex_cover(3, {{0, 1, 1}, {1, 2, 1}, {0, 2, 1}}) == 2);             // triangle
  REQUIRE(min_weighted_vertex_cover(3, {{0, 1, 2}, {1, 2, 3}}) == 3);                        // x_1 = 3
  REQUIRE(min_weighted_vertex_cover(4, {{0, 1, 2}, {2, 3, 5}}) == 7);                        // two components
  REQUIRE(min_weighted_vertex_cover(5, {{0, 1, 1}, {0, 2, 1}, {0, 3, 1}, {0, 4, 1}}) == 1);  // a star
  REQUIRE(min_weighted_vertex_cover(4, {{0, 1, 2}, {1, 2, 2}, {2, 3, 2}, {3, 0, 2}}) == 4);  // a 4-cycle
  REQUIRE(min_weighted_vertex_cover(2, {}) == 0);
  // A 20-vertex cycle with weight 1: the optimum is 10; the matching fallback gives <= 10.
  std::vector<WeightedEdge> cyc;
  for (int i = 0; i < 20; ++i) cyc.push_back({i, (i + 1) % 20, 1});
  REQUIRE(min_weighted_vertex_cover(20, cyc, 30) == 10);
  const int lb = min_weighted_vertex_cover(20, cyc, 4);
  REQUIRE(lb <= 10);
  REQUIRE(lb >= 5);
}

TEST_CASE("heuristics keep CBS optimal and cut CT nodes", "[heuristic]") {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 25; ++trial) {
    std::vector<int> free;
    Grid g = random_grid(rng, 5, 4, 7, free);
    if (free.size() < 7) continue;
    std::shuffle(free.begin(), free.end(), rng);
    Instance inst;
    inst.grid = g;
    inst.starts = {free[0], free[1], free[2]};
    inst.goals = {free[3], free[4], free[5]};
    if (!well_formed(inst)) continue;
    const int64_t opt = testing::brute_force_soc(inst);
    if (opt < 0) continue;
    INFO("trial " << trial);
    for (HeuristicKind h : {HeuristicKind::Zero, HeuristicKind::CG, HeuristicKind::DG, HeuristicKind::WDG}) {
      SolverOptions o = cbs(h);
      o.node_limit = 100000;
      REQUIRE(solve_checked(inst, o).cost == opt);
    }
  }
  Instance inst = load_instance(testing::bench_map("random-32-32-20"), testing::bench_scen("random-32-32-20", 2), 40);
  const int64_t zero = solve_checked(inst, cbs(HeuristicKind::Zero)).hl_expanded;
  const int64_t cg = solve_checked(inst, cbs(HeuristicKind::CG)).hl_expanded;
  const int64_t wdg = solve_checked(inst, cbs(HeuristicKind::WDG)).hl_expanded;
  CHECK(cg < zero);
  CHECK(wdg < cg);
  // bounded-suboptimal: WDG raises the lower bound the solution is measured against
  SolverOptions e;
  e.high_level = HighLevel::ECBS;
  e.policy.w_so = 1.2;
  e.time_limit = 20;
  e.heuristic = HeuristicKind::Zero;
  Instance big = load_instance(testing::bench_map("random-32-32-20"), testing::bench_scen("random-32-32-20", 1), 80);
  const int64_t lb0 = solve_checked(big, e).lb;
  e.heuristic = HeuristicKind::WDG;
  CHECK(solve_checked(big, e).lb > lb0);
}

TEST_CASE("corridor reasoning: one split instead of many, same optimum", "[corridor]") {
  // Two agents cross a corridor of 7 cells in opposite directions (open 2x3 areas at both ends).
  Instance inst = make({"..@@@@@@@..", "...........", "..@@@@@@@.."}, {{1, 0}, {1, 10}}, {{1, 10}, {1, 0}});
  const int64_t opt = testing::brute_force_soc(inst);
  REQUIRE(opt > 20);
  Stats with = solve_checked(inst, cbs(HeuristicKind::Zero, true));
  Stats without = solve_checked(inst, cbs(HeuristicKind::Zero, false));
  REQUIRE(with.cost == opt);
  REQUIRE(without.cost == opt);
  REQUIRE(with.corridor_splits >= 1);
  REQUIRE(with.hl_expanded * 10 < without.hl_expanded);
  // with a bypass around the corridor the range constraints must keep it allowed
  Instance bypass =
      make({"..@@@@@@@..", "...........", "..@@@@@@@..", "..........."}, {{1, 0}, {1, 10}}, {{1, 10}, {1, 0}});
  const int64_t opt2 = testing::brute_force_soc(bypass, 6000000);
  REQUIRE(solve_checked(bypass, cbs(HeuristicKind::Zero, true)).cost == opt2);
  for (HighLevel hl : {HighLevel::ECBS, HighLevel::EECBS}) {
    SolverOptions o;
    o.high_level = hl;
    o.policy.w_so = 1.3;
    Stats st = solve_checked(inst, o);
    REQUIRE(static_cast<double>(st.cost) <= 1.3 * static_cast<double>(opt));
  }
}

TEST_CASE("every combination of improvement flags stays valid and bounded", "[bench][flags]") {
  Instance a = load_instance(testing::bench_map("den312d"), testing::bench_scen("den312d", 4), 50);
  Instance b = load_instance(testing::bench_map("random-32-32-10"), testing::bench_scen("random-32-32-10", 3), 60);
  for (int mask = 0; mask < 32; ++mask) {
    for (HighLevel hl : {HighLevel::ECBS, HighLevel::EECBS}) {
      SolverOptions o;
      o.high_level = hl;
      o.policy.w_so = mask % 3 == 0 ? 1.1 : 1.5;
      o.prioritize = mask & 1;
      o.bypass = mask & 2;
      o.target_reasoning = mask & 4;
      o.corridor_reasoning = mask & 8;
      o.heuristic = (mask & 16) ? HeuristicKind::WDG : HeuristicKind::CG;
      o.target_conflicts = mask % 5 == 0;
      solve_checked(mask % 2 ? a : b, o);
    }
  }
}

TEST_CASE("rectangle reasoning: one split instead of many, same optimum", "[rectangle]") {
  std::vector<std::string> open(13, std::string(13, '.'));
  // a1 crosses left to right (rows 4 -> 8), a2 top to bottom (columns 4 -> 8)
  Instance inst = make(open, {{4, 0}, {0, 4}}, {{8, 12}, {12, 8}});
  const int64_t opt = testing::brute_force_soc(inst);
  SolverOptions with = cbs(HeuristicKind::Zero), without = cbs(HeuristicKind::Zero);
  without.rectangle_reasoning = false;
  Stats a = solve_checked(inst, with), b = solve_checked(inst, without);
  REQUIRE(a.cost == opt);
  REQUIRE(b.cost == opt);
  REQUIRE(a.rectangle_splits >= 1);
  REQUIRE(a.hl_expanded * 10 < b.hl_expanded);
}

TEST_CASE("rectangle reasoning RM: a rectangle inside detouring paths, where SG cannot apply", "[rectangle]") {
  // Both agents first step away from their goals around a wall (so their paths are not
  // Manhattan-optimal from the start, ruling out SG), then cross the open 14x13 room.
  std::vector<std::string> rows(15, std::string(15, '.'));
  for (int r = 4; r < 15; ++r) rows[r][1] = '@';
  for (int c = 4; c < 15; ++c) rows[1][c] = '@';
  Instance inst = make(rows, {{5, 0}, {0, 5}}, {{10, 14}, {14, 10}});
  SolverOptions rm = cbs(HeuristicKind::Zero), sg = rm, off = rm;
  sg.rectangle_kind = RectangleKind::SG;
  off.rectangle_reasoning = false;
  off.node_limit = sg.node_limit = 5000;  // without the rectangle CBS enumerates ~50k symmetric nodes
  Stats a = solve_checked(inst, rm);
  Stats b = solve_checked(inst, sg, false), c = solve_checked(inst, off, false);
  REQUIRE(a.cost == 47);  // the two detours (2 each) plus the Manhattan distances 15 + 15 + 2 * ... checked below
  REQUIRE(a.cost == testing::brute_force_soc(inst));
  REQUIRE(a.rectangle_splits >= 1);
  REQUIRE(a.hl_expanded <= 3);
  REQUIRE(b.rectangle_splits == 0);  // SG finds nothing: the paths are not Manhattan from the start
  REQUIRE(b.status == Status::NodeLimit);
  REQUIRE(c.status == Status::NodeLimit);
}

TEST_CASE("rectangle reasoning RM keeps CBS optimal on random grids with obstacles", "[rectangle]") {
  // RM's soundness rests on the earliest-arrival checks; any gap in them shows up here as a
  // cost above the brute-force optimum (without the check for cells right of and below the
  // rectangle, or the one for the row above it, some of these instances fail). Only
  // instances where RM split on a rectangle say anything about it, so only those pay for
  // the brute-force search.
  std::mt19937 rng(777);
  int tried = 0, fired_rm = 0, fired_sg = 0;
  for (int trial = 0; trial < 20000 && fired_rm < 150; ++trial) {
    const int w = 5 + trial % 3, h = 6 + (trial / 3) % 2;
    std::vector<int> free_cells;
    Grid g = random_grid(rng, w, h, 4 + trial % 5, free_cells);  // 12% to 25% blocked
    const int k = trial % 15 == 0 ? 3 : 2;  // three agents only on the 5-wide grids (the brute force is the cost)
    if (static_cast<int>(free_cells.size()) < 2 * k) continue;
    std::shuffle(free_cells.begin(), free_cells.end(), rng);
    Instance inst;
    inst.grid = g;
    if (trial % 3 == 0) {  // anywhere
      for (int a = 0; a < k; ++a) inst.starts.push_back(free_cells[a]), inst.goals.push_back(free_cells[k + a]);
    } else {  // crossing: from the left to the right border and from the top to the bottom border
      for (int a = 0; a < k; ++a) {
        const bool vertical = a % 2;
        const int i = static_cast<int>(rng() % (vertical ? w : h)), j = static_cast<int>(rng() % (vertical ? w : h));
        inst.starts.push_back(vertical ? g.cell(0, i) : g.cell(i, 0));
        inst.goals.push_back(vertical ? g.cell(h - 1, j) : g.cell(j, w - 1));
      }
    }
    if (!well_formed(inst)) continue;
    INFO("trial " << trial);
    SolverOptions o = cbs(trial % 2 ? HeuristicKind::WDG : HeuristicKind::Zero);
    o.node_limit = 5000;
    Stats rm = solve_checked(inst, o, false);
    ++tried;
    if (rm.rectangle_splits == 0) continue;
    if (rm.status != Status::Solved) {  // a lost solution, or just too hard for the node limit?
      SolverOptions off = o;
      off.rectangle_reasoning = false;
      REQUIRE(solve_checked(inst, off, false).status != Status::Solved);
      continue;
    }
    ++fired_rm;
    const int64_t opt = testing::brute_force_soc(inst);
    REQUIRE(rm.cost == opt);
    o.rectangle_kind = RectangleKind::SG;
    Stats sg = solve_checked(inst, o);
    REQUIRE(sg.cost == opt);
    fired_sg += sg.rectangle_splits > 0;
  }
  INFO(tried << " tried; rectangles on " << fired_rm << " (RM), SG on " << fired_sg << " of them");
  REQUIRE(fired_rm >= 150);
  REQUIRE(fired_sg < fired_rm);  // RM finds rectangles SG cannot
}

TEST_CASE("rectangle reasoning RM: rectangles an agent could enter early or through the wrong edge are refused",
          "[rectangle]") {
  // Found by long runs of the random test above with one check switched off: without "no
  // cell of R ahead of the clock" CBS returned cost 15 on the first, without "not on time
  // just outside R's entry edges" 9 on the second.
  Instance early =
      make({".......", "....@@.", "......@", "@.....@", "@.@....", ".....@."}, {{5, 0}, {0, 3}}, {{5, 6}, {5, 4}});
  Stats st = solve_checked(early, cbs(HeuristicKind::Zero));
  REQUIRE(st.cost == 14);
  REQUIRE(st.cost == testing::brute_force_soc(early));
  Instance edge = make({".@...", "....@", ".....", "@..@.", ".....", "....."}, {{1, 2}, {2, 3}}, {{2, 1}, {5, 0}});
  st = solve_checked(edge, cbs(HeuristicKind::Zero));
  REQUIRE(st.cost == 8);
  REQUIRE(st.cost == testing::brute_force_soc(edge));
}

TEST_CASE("rectangle and corridor reasoning keep CBS optimal on random open grids", "[rectangle][corridor]") {
  std::mt19937 rng(4242);
  int compared = 0, fired = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 5 + trial % 3, h = 4 + trial % 2;
    std::vector<std::string> rows(h, std::string(w, '.'));
    const int family = trial % 3;  // 0: open grid, 1: a corridor in the middle row, 2: random obstacles
    for (auto& r : rows)
      for (auto& ch : r) ch = family == 2 && rng() % 9 == 0 ? '@' : '.';
    if (family == 1)
      for (int r = 0; r < h; ++r)
        for (int c = 2; c + 2 < w; ++c)
          if (r != h / 2) rows[r][c] = '@';
    Grid g = grid_from_rows(rows);
    // agents cross: from the left to the right border and from the top to the bottom border
    auto pick = [&](bool vertical, bool far) {
      const int i = static_cast<int>(rng() % (vertical ? w : h));
      return vertical ? g.cell(far ? h - 1 : 0, i) : g.cell(i, far ? w - 1 : 0);
    };
    const int k = trial % 4 == 0 ? 3 : 2;
    Instance inst;
    inst.grid = g;
    for (int a = 0; a < k; ++a) {
      if (family == 1) {  // opposite ends of the corridor
        inst.starts.push_back(g.cell(static_cast<int>(rng() % h), a % 2 ? w - 1 : 0));
        inst.goals.push_back(g.cell(static_cast<int>(rng() % h), a % 2 ? 0 : w - 1));
      } else {
        inst.starts.push_back(pick(a % 2, false));
        inst.goals.push_back(pick(a % 2, true));
      }
    }
    if (!well_formed(inst)) continue;
    const int64_t opt = testing::brute_force_soc(inst);
    if (opt < 0) continue;
    INFO("trial " << trial);
    SolverOptions o = cbs(HeuristicKind::WDG);
    o.node_limit = 100000;
    Stats st = solve_checked(inst, o);
    REQUIRE(st.cost == opt);
    fired += st.rectangle_splits + st.corridor_splits > 0;
    ++compared;
  }
  INFO(compared << " compared, reasoning fired on " << fired);
  REQUIRE(compared >= 40);
  REQUIRE(fired >= 3);  // the reasoning really ran on some of them
}
