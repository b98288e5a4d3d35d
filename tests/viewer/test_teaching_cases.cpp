// The bundled teaching cases do what maps/README.md says they do (solved through the viewer's
// own SolveJob and model, so these also test the in-app solve end to end).
#include "fixtures.hpp"
#include "model/bundled.hpp"
#include "model/describe.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace weecbs;
using namespace weecbs::viewer;

namespace {

const TraceData& data(const std::unique_ptr<Run>& r) {
  REQUIRE(r);
  REQUIRE(r->data->finished);
  return *r->data;
}

bool visits(const TraceData& d, int node, int agent, int row, int col) {
  const auto paths = d.paths_at(node);
  const int cell = d.grid.cell(row, col);
  return std::find(paths[agent].begin(), paths[agent].end(), cell) != paths[agent].end();
}

int count_nodes(const TraceData& d, bool (*pred)(const TraceNode&)) {
  return static_cast<int>(std::count_if(d.nodes.begin(), d.nodes.end(), pred));
}

}  // namespace

TEST_CASE("teaching: every preset of every bundled teaching case solves", "[teaching]") {
  for (const BundledInstance& b : list_bundled(fixtures::maps_dir())) {
    if (b.name.rfind("gen-", 0) == 0) continue;
    for (const Preset& p : b.presets) {
      INFO(b.name << ": " << p.label);
      auto run = fixtures::solve(b.name, p.flags, b.name == "eecbs-queues" ? 5 : 2);
      CHECK(data(run).result.status == Status::Solved);
    }
  }
}

TEST_CASE("teaching: corridor-swap: one agent waits in the pocket, corridor reasoning adds range constraints",
          "[teaching]") {
  auto run = fixtures::solve("corridor-swap", "--high-level cbs");
  const TraceData& d = data(run);
  CHECK(d.result.stats.cost == 15);
  REQUIRE(d.nodes[0].has_split);
  CHECK(d.nodes[0].split.card == Cardinality::Cardinal);
  const int sol = d.solution_node;
  CHECK((visits(d, sol, 0, 0, 3) || visits(d, sol, 1, 0, 3)));
  const bool range = std::any_of(d.constraints.begin(), d.constraints.end(),
                                 [](const Constraint& c) { return c.type == ConstraintType::Vertex && c.t1 > c.t0; });
  CHECK(range);
  auto plain = fixtures::solve("corridor-swap", "--high-level cbs --no-corridor");
  CHECK(data(plain).result.stats.cost == 15);
  CHECK(data(plain).result.stats.hl_generated > d.result.stats.hl_generated);
}

TEST_CASE("teaching: cardinal-cross: a cardinal vertex conflict at the centre, ECBS avoids it", "[teaching]") {
  auto run = fixtures::solve("cardinal-cross", "--high-level cbs");
  const TraceData& d = data(run);
  const TraceNode& root = d.nodes[0];
  REQUIRE(root.has_split);
  CHECK(root.split.type == ConflictType::Vertex);
  CHECK(root.split.card == Cardinality::Cardinal);
  CHECK(root.split.cell1 == d.grid.cell(3, 3));
  CHECK(root.split.t == 3);
  REQUIRE(root.children.size() == 2);
  for (int c : root.children) CHECK(d.nodes[c].cost == root.cost + 1);
  CHECK(d.result.stats.cost == 13);
  auto ecbs = fixtures::solve("cardinal-cross", "--high-level ecbs -w 1.2");
  CHECK(data(ecbs).nodes.size() == 1);
  CHECK(data(ecbs).result.stats.cost == 13);
}

TEST_CASE("teaching: bypass-ring: the replanned agent's same-cost detour is adopted as a bypass", "[teaching]") {
  auto run = fixtures::solve("bypass-ring", "--high-level ecbs -w 1.2");
  const TraceData& d = data(run);
  CHECK(d.result.stats.bypasses == 1);
  REQUIRE(d.nodes[0].has_split);
  CHECK(d.nodes[0].split.card == Cardinality::Semi);
  CHECK(count_nodes(d, [](const TraceNode& n) { return n.is_bypass; }) == 1);
  CHECK(count_nodes(d, [](const TraceNode& n) { return n.status == NodeStatus::Discarded; }) == 2);
  CHECK(d.nodes[d.solution_node].is_bypass);
  CHECK(visits(d, d.solution_node, 0, 0, 2));  // agent 0 goes over the top
  CHECK(d.result.stats.cost == 9);
  auto off = fixtures::solve("bypass-ring", "--high-level ecbs -w 1.2 --no-bypass");
  CHECK(data(off).result.stats.bypasses == 0);
  CHECK(count_nodes(data(off), [](const TraceNode& n) { return n.is_bypass; }) == 0);
}

TEST_CASE("teaching: target-corridor: a target conflict, one branch is infeasible", "[teaching]") {
  auto run = fixtures::solve("target-corridor", "--high-level cbs");
  const TraceData& d = data(run);
  REQUIRE(d.nodes[0].has_split);
  CHECK(d.nodes[0].split.type == ConflictType::Target);
  CHECK(d.result.stats.target_splits == 1);
  CHECK(count_nodes(d, [](const TraceNode& n) { return n.status == NodeStatus::Infeasible; }) == 1);
  bool length_min = false, length_max = false;
  for (const Constraint& c : d.constraints)
    length_min |= c.type == ConstraintType::LengthMin, length_max |= c.type == ConstraintType::LengthMax;
  CHECK(length_min);
  CHECK(length_max);
  CHECK(visits(d, d.solution_node, 0, 0, 3));  // agent 0 steps into the pocket
  CHECK(d.result.stats.cost == 10);
  auto off = fixtures::solve("target-corridor", "--high-level cbs --no-target");
  CHECK(data(off).result.stats.target_splits == 0);
  CHECK(data(off).result.stats.cost == 10);
}

TEST_CASE("teaching: r-loop: smaller r, bigger CT, r = inf solves at the root", "[teaching]") {
  auto r0 = fixtures::solve("r-loop", "--high-level ecbs --low-level wf -w 2 --r 0");
  auto r2 = fixtures::solve("r-loop", "--high-level ecbs --low-level wf -w 2 --r 2");
  auto rinf = fixtures::solve("r-loop", "--high-level ecbs --low-level wf -w 2 --r inf");
  const Stats& a = data(r0).result.stats;
  const Stats& b = data(r2).result.stats;
  const Stats& c = data(rinf).result.stats;
  CHECK(a.hl_generated > b.hl_generated);
  CHECK(b.hl_generated > c.hl_generated);
  CHECK(c.hl_generated == 1);
  CHECK(a.hl_generated >= 15);
  CHECK(a.cost == 16);
  CHECK(c.cost == 16);
  const TraceData& d = data(rinf);
  CHECK((visits(d, 0, 0, 0, 3) || visits(d, 0, 1, 0, 3)));  // the low level took the loop
  CHECK(data(r0).nodes[0].num_conflicts > 0);
  CHECK(d.nodes[0].num_conflicts == 0);
}

TEST_CASE("teaching: eecbs-queues: EECBS chooses from CLEANUP, OPEN and FOCAL", "[teaching]") {
  auto run = fixtures::solve("eecbs-queues", "--high-level eecbs -w 1.1", 5);
  const TraceData& d = data(run);
  CHECK(d.result.stats.from_cleanup > 0);
  CHECK(d.result.stats.from_open > 0);
  CHECK(d.result.stats.from_focal > 0);
  CHECK(d.nodes.size() < 40);
  auto ecbs = fixtures::solve("eecbs-queues", "--high-level ecbs -w 1.1", 5);
  CHECK(data(ecbs).result.stats.from_cleanup == 0);
  CHECK(data(ecbs).result.stats.from_open == 0);
}

TEST_CASE("teaching: rectangle-room: RM splits once on a cardinal rectangle, SG and no rectangles need 24 splits",
          "[teaching]") {
  auto run = fixtures::solve("rectangle-room", "--high-level cbs");
  const TraceData& d = data(run);
  CHECK(d.result.stats.cost == 31);
  REQUIRE(d.nodes[0].has_split);
  const Conflict& split = d.nodes[0].split;
  CHECK(split.type == ConflictType::Rectangle);
  CHECK(split.card == Cardinality::Cardinal);
  CHECK(split.cell1 == d.grid.cell(3, 3));
  CHECK(split.cell2 == d.grid.cell(6, 6));
  CHECK(conflict_text(d.grid, split) ==
        "rectangle a0 / a1 at (3,3)-(6,6) t=11 (cardinal)");  // the Inspector's "split on"
  CHECK(d.result.stats.hl_expanded == 1);
  for (const char* flags : {"--high-level cbs --rectangle sg", "--high-level cbs --no-rectangle"}) {
    INFO(flags);
    auto other = fixtures::solve("rectangle-room", flags);
    CHECK(data(other).result.stats.cost == 31);
    CHECK(data(other).result.stats.rectangle_splits == 0);
    CHECK(data(other).result.stats.hl_expanded == 24);
  }
}
