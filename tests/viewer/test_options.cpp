#include "options.hpp"
#include "weecbs/solver_flags.hpp"

#include <catch2/catch.hpp>

using weecbs::viewer::parse_options;

TEST_CASE("options: file and flags", "[options]") {
  auto r = parse_options({"run.json", "--screenshot", "o.png", "--frames", "7", "--select-node=3", "--time", "2.5"});
  REQUIRE(r.ok());
  CHECK(r.options.file == "run.json");
  CHECK(r.options.screenshot == "o.png");
  CHECK(r.options.frames == 7);
  CHECK(r.options.select_node == 3);
  CHECK(r.options.time == 2.5);
}

TEST_CASE("options: --screenshot defaults to 5 frames", "[options]") {
  auto r = parse_options({"--screenshot", "o.png"});
  REQUIRE(r.ok());
  CHECK(r.options.frames == 5);
}

TEST_CASE("options: errors", "[options]") {
  CHECK(parse_options({"--bogus"}).error.find("unknown option '--bogus'") != std::string::npos);
  CHECK_FALSE(parse_options({"--frames"}).ok());
  CHECK_FALSE(parse_options({"--frames", "0"}).ok());
  CHECK_FALSE(parse_options({"--frames", "3x"}).ok());
  CHECK_FALSE(parse_options({"--select-node", "-1"}).ok());
  CHECK_FALSE(parse_options({"--time", "nan"}).ok());
  CHECK_FALSE(parse_options({"a", "b"}).ok());
  CHECK(parse_options({"-h"}).options.help);
}

TEST_CASE("options: every solver flag of weecbs is a viewer flag, listed in its usage", "[options]") {
  const std::string help = weecbs::viewer::usage();
  for (const weecbs::SolverFlag& f : weecbs::solver_flags()) {
    INFO(f.name);
    std::vector<std::string> args{"maps/rectangle-room.scen", f.name};
    if (f.kind != weecbs::FlagValue::None)
      args.push_back(f.kind == weecbs::FlagValue::Integer ? "5" : f.kind == weecbs::FlagValue::Number ? "1.5" : "x");
    const auto r = parse_options(args);
    // Choice values need a real choice: the error must then name the flag's value, not an unknown option.
    CHECK(r.error.find("unknown option") == std::string::npos);
    CHECK(help.find(f.name) != std::string::npos);
  }
  auto r = parse_options({"maps/rectangle-room.scen", "--rectangle", "sg"});
  REQUIRE(r.ok());
  CHECK(r.options.solver_flags == std::vector<std::string>{"--rectangle", "sg"});
  CHECK(parse_options({"--memory-limit", "64", "--clock", "cpu"}).ok());
  CHECK(parse_options({"--panel", "compare"}).ok());
  CHECK(parse_options({"--panel", "nope"}).error == "--panel needs one of replay, work, sweep, compare, breakpoints");
}

TEST_CASE("options: --size WxH", "[options]") {
  auto r = parse_options({"--size", "1600x1000"});
  REQUIRE(r.ok());
  CHECK(r.options.width == 1600);
  CHECK(r.options.height == 1000);
  CHECK_FALSE(parse_options({}).options.width.has_value());
  CHECK(parse_options({"--size", "1600"}).error.find("--size needs WIDTHxHEIGHT") == 0);
  CHECK_FALSE(parse_options({"--size", "10x10"}).ok());
  CHECK_FALSE(parse_options({"--size", "800x-1"}).ok());
}
