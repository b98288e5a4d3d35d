// Map, scen and paths parsers: good files load, every bad file names file, line and column.
#include <catch2/catch.hpp>
#include <sstream>

#include "helpers.hpp"
#include "weecbs/error.hpp"
#include "weecbs/instance.hpp"
#include "weecbs/paths_io.hpp"

using namespace weecbs;
using Catch::Matchers::Contains;

static Grid map_of(const std::string& text) {
  std::istringstream in(text);
  return parse_map(in, "m.map");
}

static std::string map_error(const std::string& text) {
  try {
    map_of(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST_CASE("map: a good map loads with free and blocked cells", "[parse]") {
  Grid g = map_of("type octile\nheight 2\nwidth 3\nmap\n.GS\n@OT\n");
  REQUIRE(g.width == 3);
  REQUIRE(g.height == 2);
  REQUIRE(g.free_count() == 3);
  REQUIRE(g.is_free(g.cell(0, 1)));
  REQUIRE(!g.is_free(g.cell(1, 0)));
  // adjacency: (0,0)-(0,1) are neighbours, blocked cells have none
  REQUIRE(g.adj_begin[g.cell(0, 0) + 1] - g.adj_begin[g.cell(0, 0)] == 1);
  REQUIRE(g.adj_begin[g.cell(1, 0) + 1] - g.adj_begin[g.cell(1, 0)] == 0);
}

TEST_CASE("map: Windows line endings are accepted", "[parse]") {
  Grid g = map_of("type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n..\r\n");
  REQUIRE(g.free_count() == 2);
}

TEST_CASE("map: the benchmark maps load", "[parse][bench]") {
  for (const char* m : {"random-32-32-20", "den312d", "empty-32-32", "ht_chantry"}) {
    Grid g = load_map(testing::bench_map(m));
    REQUIRE(g.free_count() > 0);
  }
  REQUIRE(load_map(testing::bench_map("den312d")).free_count() == 2445);
  REQUIRE(load_map(testing::bench_map("random-32-32-20")).free_count() == 819);
}

TEST_CASE("map: errors name file, line and column", "[parse][bad]") {
  CHECK_THAT(map_error("type octile\nheight 2\nwidth 3\nmap\n.x.\n...\n"),
             Contains("m.map:5:2") && Contains("unknown map character 'x'"));
  CHECK_THAT(map_error("type octile\nheight 2\nwidth 3\nmap\n..\n...\n"),
             Contains("m.map:5:3") && Contains("has 2 cells"));
  CHECK_THAT(map_error("type octile\nheight 3\nwidth 3\nmap\n...\n...\n"),
             Contains("m.map:7") && Contains("header says height 3"));
  CHECK_THAT(map_error("type octile\nheight x\nwidth 3\nmap\n"),
             Contains("m.map:2:1") && Contains("'height' needs one integer"));
  CHECK_THAT(map_error("type octile\nwidth 3\nmap\n...\n"), Contains("no 'height'"));
  CHECK_THAT(map_error("hello\n"), Contains("m.map:1:1") && Contains("unexpected header line"));
  CHECK_THAT(map_error(""), Contains("unexpected end of file"));
  const char bin[] = "type octile\nheight 1\nwidth 2\nmap\n.\0";
  CHECK_THAT(map_error(std::string(bin, sizeof bin - 1)), Contains("binary or control character"));
  CHECK_THAT(map_error("type octile\nheight 1\nwidth 1\nmap\n.\nextra\n"), Contains("extra content"));
  CHECK_THAT(map_error("type octile\nheight -4\nwidth 3\nmap\n"), Contains("between 1 and 8192"));
  CHECK_THAT(map_error("type octile\nheight 1\nwidth 4\nmap\n.....\n"), Contains("longer than width"));
}

static const char* kMap3x3 = "type octile\nheight 3\nwidth 3\nmap\n...\n.@.\n...\n";

static std::string scen_error(const std::string& scen, int k) {
  std::string m = testing::write_temp("p.map", kMap3x3);
  std::string s = testing::write_temp("p.scen", scen);
  try {
    load_instance(m, s, k);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

static std::string row(int sx, int sy, int gx, int gy, int w = 3, int h = 3) {
  return "0\tp.map\t" + std::to_string(w) + "\t" + std::to_string(h) + "\t" + std::to_string(sx) + "\t" +
         std::to_string(sy) + "\t" + std::to_string(gx) + "\t" + std::to_string(gy) + "\t1\n";
}

TEST_CASE("scen: a good scen gives the first k agents", "[parse]") {
  std::string m = testing::write_temp("good.map", kMap3x3);
  std::string s = testing::write_temp("good.scen", "version 1\n" + row(0, 0, 2, 2) + row(2, 0, 0, 2) + row(1, 0, 1, 2));
  Instance inst = load_instance(m, s, 2);
  REQUIRE(inst.agents() == 2);
  REQUIRE(inst.starts[0] == inst.grid.cell(0, 0));  // x = column, y = row
  REQUIRE(inst.goals[1] == inst.grid.cell(2, 0));
  REQUIRE(inst.scen_lines[1] == 3);
  std::string s10 = testing::write_temp("good10.scen", "version 1.0\n" + row(0, 0, 2, 2));
  CHECK(load_instance(m, s10, 1).agents() == 1);  // the other MovingAI spelling
}

TEST_CASE("scen: errors name the problem", "[parse][bad]") {
  CHECK_THAT(scen_error("version 1\n" + row(0, 0, 2, 2), 3), Contains("asked for 3 agents") && Contains("only 1 rows"));
  CHECK_THAT(scen_error("version 1\n" + row(0, 0, 2, 2), 0), Contains("at least 1"));
  CHECK_THAT(scen_error("versio 1\n", 1), Contains("p.scen:1:1") && Contains("must start with 'version 1'"));
  CHECK_THAT(scen_error("version 7\n" + row(0, 0, 2, 2), 1),
             Contains("p.scen:1:9") && Contains("unsupported scen version '7'"));
  CHECK_THAT(scen_error("version\n" + row(0, 0, 2, 2), 1),
             Contains("p.scen:1:8") && Contains("unsupported scen version ''"));
  CHECK_THAT(scen_error("version 1.5\n" + row(0, 0, 2, 2), 1), Contains("unsupported scen version '1.5'"));
  CHECK_THAT(scen_error("", 1), Contains("empty scen file"));
  CHECK_THAT(scen_error("version 1\n0\tp.map\t3\t3\t0\t0\n", 1),
             Contains("p.scen:2:1") && Contains("expected 9 tab-separated fields, got 6"));
  CHECK_THAT(scen_error("version 1\n" + row(0, 0, 2, 2, 4, 3), 1), Contains("p.scen:2") && Contains("4x3"));
  CHECK_THAT(scen_error("version 1\n" + row(1, 1, 2, 2), 1),
             Contains("p.scen:2") && Contains("start (row 1, col 1) is a blocked cell"));
  CHECK_THAT(scen_error("version 1\n" + row(0, 0, 1, 1), 1), Contains("goal (row 1, col 1) is a blocked cell"));
  CHECK_THAT(scen_error("version 1\n" + row(0, 0, 5, 2), 1), Contains("outside the map"));
  CHECK_THAT(scen_error("version 1\n" + row(0, 0, 2, 2) + row(0, 0, 2, 0), 2),
             Contains("p.scen:3") && Contains("same start"));
  CHECK_THAT(scen_error("version 1\n" + row(0, 0, 2, 2) + row(2, 0, 2, 2), 2),
             Contains("p.scen:3") && Contains("same goal"));
  CHECK_THAT(scen_error("version 1\n0\tp.map\t3\t3\tx\t0\t1\t1\t1\n", 1),
             Contains("p.scen:2:") && Contains("start x must be an integer"));
}

TEST_CASE("scen: an unreachable goal is an error naming the agent and line", "[parse][bad]") {
  std::string m = testing::write_temp("wall.map", "type octile\nheight 3\nwidth 3\nmap\n.@.\n.@.\n.@.\n");
  std::string s = testing::write_temp("wall.scen", "version 1\n" + row(0, 0, 2, 0));
  try {
    load_instance(m, s, 1);
    FAIL("expected an error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("wall.scen:2") && Contains("agent 0") && Contains("unreachable"));
  }
}

TEST_CASE("scen: missing files are reported", "[parse][bad]") {
  CHECK_THROWS_WITH(load_map("/nonexistent/x.map"), Contains("/nonexistent/x.map") && Contains("cannot open"));
}

TEST_CASE("paths: write and read back", "[parse]") {
  Grid g = grid_from_rows({"...", "...", "..."});
  std::vector<int32_t> a = {0, 1, 2}, b = {8, 5};
  std::vector<PathRef> paths = {PathRef{a.data(), 3}, PathRef{b.data(), 2}};
  std::ostringstream out;
  write_paths(out, g, paths);
  REQUIRE(out.str() == "Agent 0: (0,0)->(0,1)->(0,2)\nAgent 1: (2,2)->(1,2)\n");
  std::istringstream in(out.str());
  auto back = read_paths(in, "p.txt", g, 2);
  REQUIRE(back[0] == std::vector<int>{0, 1, 2});
  REQUIRE(back[1] == std::vector<int>{8, 5});
  std::istringstream ref("Agent 0:(0,0)->(0,1)->\nAgent 1:(2,2)->\n");  // the reference's trailing arrows
  REQUIRE(read_paths(ref, "p.txt", g, 2)[0].size() == 2);
}

TEST_CASE("paths: bad files are reported", "[parse][bad]") {
  Grid g = grid_from_rows({"...", "..."});
  auto err = [&](const std::string& text, int k) {
    std::istringstream in(text);
    try {
      read_paths(in, "p.txt", g, k);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(err("Agent 0: (0,0)\n", 2), Contains("no path for agent 1"));
  CHECK_THAT(err("Agent 0: (0,0)\nAgent 0: (0,1)\n", 1), Contains("p.txt:2") && Contains("appears twice"));
  CHECK_THAT(err("Agent 0: (9,0)\n", 1), Contains("outside the map"));
  CHECK_THAT(err("Agent 0: (0;0)\n", 1), Contains("p.txt:1:") && Contains("expected ','"));
  CHECK_THAT(err("Robot 0: (0,0)\n", 1), Contains("expected 'Agent <i>:'"));
  CHECK_THAT(err("Agent 3: (0,0)\n", 1), Contains("agent 3 is not in 0..0"));
}
