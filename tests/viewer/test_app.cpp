// The app driven headlessly: opening (bundled, scen, trace, bad files), the in-app solve on
// the worker with cancel, clicks and keys moving the one cursor, exports, the state JSON.
#include "app.hpp"
#include "app_fixtures.hpp"
#include "fixtures.hpp"
#include "model/exports.hpp"
#include "model/file_names.hpp"
#include "model/navigate.hpp"
#include "platform/headless.hpp"
#include "views/probe.hpp"

#include "weecbs/trace.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <map>

using weecbs::platform::Headless;
using namespace weecbs;
using namespace weecbs::viewer;

using fixtures::centre;
using fixtures::scripted;
using fixtures::TestHost;

namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

}  // namespace

TEST_CASE("app: a bundled scen solves with its first preset and selects the solution", "[app]") {
  TestHost th;
  Options o = scripted();
  o.file = fixtures::scen_path("r-loop");
  App app(o, th.host());
  const Run* run = app.active_run();
  REQUIRE(run);
  CHECK(run->data->params.solver.policy.kind == LowLevelKind::WF);
  CHECK(run->data->params.solver.policy.r == 0);
  CHECK(run->cursor.node == run->data->solution_node);
  CHECK(app.state().error.empty());
  CHECK(th.settings["recent"].find("r-loop.scen") != std::string::npos);
  const std::string json = app.state_json();
  CHECK(json.find("\"result\":\"solved\"") != std::string::npos);
  CHECK(json.find("\"selected_node\":" + std::to_string(run->cursor.node)) != std::string::npos);
  CHECK(json.find("\"frame\":0") != std::string::npos);
}

TEST_CASE("app: solver flags on the command line solve like weecbs, --select-node and --time apply", "[app]") {
  TestHost th;
  Options o = scripted();
  o.solver_flags = {"--map",        fixtures::map_path("cardinal-cross"),
                    "--scen",       fixtures::scen_path("cardinal-cross"),
                    "--agents",     "2",
                    "--high-level", "cbs"};
  o.select_node = 0;
  o.time = 2.5;
  App app(o, th.host());
  const Run* run = app.active_run();
  REQUIRE(run);
  CHECK(run->data->params.solver.high_level == HighLevel::CBS);
  CHECK(run->data->agents() == 2);
  CHECK(run->cursor.node == 0);
  CHECK(run->cursor.t == 2.5);
  CHECK(run->data->result.stats.cost == 13);
}

TEST_CASE("app: bad inputs are messages, never crashes", "[app]") {
  TestHost th;
  App app(scripted(), th.host());
  CHECK_FALSE(app.open("/no/such/file.json"));
  CHECK(app.state().error.find("no such file") != std::string::npos);
  write("viewer-bad.map", "type octile\nheight 2\nwidth 2\nmap\n..\n.x\n");
  CHECK_FALSE(app.open("viewer-bad.map"));
  CHECK(app.state().error.find("viewer-bad.map:6") != std::string::npos);  // file:line(:col)
  write("viewer-bad.json", "{\"format\":\"weecbs-trace\",\"version\":\"1.0\",");
  CHECK_FALSE(app.open("viewer-bad.json"));  // the load runs (scripted: at once) and fails
  CHECK(app.state().runs.empty());
  CHECK(app.state().error.find("viewer-bad.json") != std::string::npos);
  write("viewer-lonely.scen", "version 1\n0\tmissing.map\t2\t2\t0\t0\t1\t1\t2\n");
  CHECK_FALSE(app.open("viewer-lonely.scen"));
  CHECK(app.state().error.find("map was not found") != std::string::npos);
  CHECK(app.state().runs.empty());
  std::remove("viewer-bad.map");
  std::remove("viewer-bad.json");
  std::remove("viewer-lonely.scen");
}

TEST_CASE("app: a map then its scen (as the web page uploads them)", "[app]") {
  TestHost th;
  App app(scripted(), th.host());
  REQUIRE(std::system("rm -rf viewer-upload && mkdir viewer-upload") == 0);
  std::ifstream m(fixtures::map_path("corridor-swap"), std::ios::binary),
      s(fixtures::scen_path("corridor-swap"), std::ios::binary);
  std::string mt((std::istreambuf_iterator<char>(m)), {}), st((std::istreambuf_iterator<char>(s)), {});
  write("viewer-upload/corridor-swap.map", mt);
  write("viewer-upload/corridor-swap.scen", st);
  CHECK(app.open("viewer-upload/corridor-swap.map"));
  CHECK(app.state().runs.empty());
  CHECK(app.open("viewer-upload/corridor-swap.scen"));
  REQUIRE(app.active_run());
  CHECK(app.active_run()->data->agents() == 2);
}

TEST_CASE("app: a trace file opens on the worker, exports write the trace, CSV, paths", "[app]") {
  auto solved = fixtures::solve("target-corridor", "--high-level cbs");
  std::string text, err;
  REQUIRE(trace_json_text(*solved, text, err));
  write("viewer-test.trace.json", text);
  TestHost th;
  App app(Options{}, th.host());
  REQUIRE(app.open("viewer-test.trace.json"));
  app.wait_for_job();
  Run* run = app.active_run();
  REQUIRE(run);
  CHECK(run->origin == RunOrigin::TraceFile);
  CHECK(run->nodes() == solved->nodes());
  CHECK(app.export_trace());
  CHECK(th.saved["viewer-test.trace.json"] == text);
  CHECK(app.export_stats());
  CHECK(th.saved["viewer-test.stats.csv"].find(",solved,") != std::string::npos);
  CHECK(app.export_paths());
  CHECK(th.saved["viewer-test.paths.txt"].rfind("Agent 0:", 0) == 0);
  select_node(*run, 0);
  CHECK(app.export_paths());
  CHECK(th.saved.count("viewer-test.node0.paths.txt") == 1);
  app.export_screenshot();
  CHECK(th.screenshots == 1);
  std::remove("viewer-test.trace.json");
}

TEST_CASE("app: a solve on the worker shows progress and cancels", "[app]") {
  TestHost th;
  App app(Options{}, th.host());
  // hard on purpose: thousands of CT nodes before its 10 s limit
  REQUIRE(app.open(fixtures::scen_path("gen-warehouse"), 3));
  REQUIRE(app.state().job);
  CHECK(app.state_json().find("\"solving\":true") != std::string::npos);
  Headless h;
  for (int i = 0; i < 5; ++i) h.frame([&] { app.frame(); });
  CHECK(app.state().job);  // still running: frames do not wait for it
  app.cancel_job();
  app.wait_for_job();
  REQUIRE(app.active_run());
  CHECK(app.active_run()->data->result.status == Status::Cancelled);
  CHECK(app.active_run()->data->result.stats.runtime_s < 9.0);
}

TEST_CASE("app: clicks and keys move the one cursor", "[app]") {
  TestHost th;
  Options o = scripted();
  o.file = fixtures::scen_path("r-loop");  // 20+ CT nodes
  App app(o, th.host());
  Run* run = app.active_run();
  REQUIRE(run);
  Headless h;
  auto draw = [&] { app.frame(); };
  h.frame(draw);
  h.frame(draw);
  CHECK(th.textures == 1);  // the grid texture, made once

  // keys: n from the root walks the chosen order, Up goes to the parent
  select_node(*run, 0);
  h.frame(draw);
  ImGui::GetIO().AddInputCharacter('n');
  h.frame(draw);
  CHECK(run->cursor.node == next_expansion(*run, 0));
  const int here = run->cursor.node;
  ImGui::GetIO().AddInputCharacter('p');
  h.frame(draw);
  CHECK(run->cursor.node == 0);
  select_node(*run, here);
  ImGui::GetIO().AddInputCharacter('f');  // fold
  h.frame(draw);
  CHECK(run->folded[here] == 1);
  h.frame(draw);
  CHECK(run->tree().visible_count < run->nodes());

  // a click on a node in the CT canvas selects it
  select_node(*run, 0);
  h.frame(draw);
  h.frame(draw);
  const LoadedRun& lr = app.state().runs[app.state().active];
  const auto& canvas = probes().at("ct_canvas");
  const int target = run->data->nodes[0].children.back();
  const ImVec2 p = lr.ct.pz.to_screen(canvas.min, run->tree().x[target], static_cast<float>(run->tree().depth[target]));
  h.click(p, draw);
  CHECK(run->cursor.node == target);

  // the conflicts list jumps the scrubber to the conflict's time
  select_node(*run, 0);
  run->cursor.t = 0;
  h.frame(draw);
  h.frame(draw);
  REQUIRE_FALSE(run->node_detail().conflicts.empty());
  h.click(centre("first_conflict"), draw);
  CHECK(run->cursor.t == run->node_detail().conflicts.front().t);

  // play advances time smoothly, then stops at the end of the plan
  run->cursor.t = 0;
  h.frame(draw);
  h.click(centre("play"), draw);
  CHECK(run->playback.playing);
  for (int i = 0; i < 3; ++i) h.frame(draw);
  CHECK(run->cursor.t > 0);
  CHECK(run->cursor.t < run->node_detail().makespan);
  for (int i = 0; i < 2000 && run->playback.playing; ++i) h.frame(draw);
  CHECK_FALSE(run->playback.playing);
  CHECK(run->cursor.t == run->node_detail().makespan);
  CHECK(app.state_json().find("\"play\":{") != std::string::npos);
}

TEST_CASE("app: the bundled list's first button solves in a frame", "[app]") {
  TestHost th;
  App app(scripted(), th.host());
  REQUIRE(app.state().show_open);
  Headless h;
  auto draw = [&] { app.frame(); };
  h.frame(draw);
  h.frame(draw);
  h.click(centre("bundled_first"), draw);
  REQUIRE(app.active_run());
  CHECK(app.active_run()->source_path.find(app.state().bundled.front().name) != std::string::npos);
}

TEST_CASE("app: a node split on a rectangle has the rectangle outlined on the map", "[app]") {
  TestHost th;
  Options o = scripted();
  o.file = fixtures::scen_path("rectangle-room");  // RM splits the root on a rectangle
  o.select_node = 0;
  App app(o, th.host());
  REQUIRE(app.active_run());
  REQUIRE(app.active_run()->data->nodes[0].split.type == ConflictType::Rectangle);
  Headless h;
  h.frame([&] { app.frame(); });
  h.frame([&] { app.frame(); });
  CHECK(app.state().runs[app.state().active].map.drawn_split_rectangle);
  select_node(*app.active_run(), app.active_run()->data->solution_node);  // a leaf: no split
  h.frame([&] { app.frame(); });
  CHECK_FALSE(app.state().runs[app.state().active].map.drawn_split_rectangle);
}
