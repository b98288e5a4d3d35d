// Shareable links and the page's commands (viewer/app_link.hpp), natively: the same code the
// page runs on its URL hash. Scripted app (--frames): solves run to the end at once.
#define CATCH_CONFIG_MAIN
#include "app.hpp"
#include "app_link.hpp"
#include "platform/headless.hpp"

#include <imgui_internal.h>

#include <catch2/catch.hpp>

#include <map>

using namespace weecbs;
using namespace weecbs::viewer;

namespace {

Options scripted() {
  Options o;
  o.frames = 1;
  return o;
}

struct Saved {
  std::map<std::string, std::string> files;
  platform::Host host() {
    platform::Host h;
    h.save_file = [this](const std::string& n, std::string_view b) {
      files[n] = std::string(b);
      return true;
    };
    h.request_screenshot = [this](const std::string& n) { files[n] = "png"; };
    return h;
  }
};

}  // namespace

TEST_CASE("links parse and format like URLSearchParams") {
  ShareLink l;
  std::string err;
  REQUIRE(parse_share_link("#instance=r-loop&k=2&flags=--high-level+ecbs+-w%201.5&node=7&t=2.5&future=x", l, err));
  CHECK(l.instance == "r-loop");
  CHECK(l.k == 2);
  CHECK(l.flags == "--high-level ecbs -w 1.5");
  CHECK(l.node == 7);
  CHECK(l.t == 2.5);
  CHECK(format_share_link(l) == "instance=r-loop&k=2&flags=--high-level+ecbs+-w+1.5&node=7&t=2.5");
  ShareLink back;
  REQUIRE(parse_share_link(format_share_link(l), back, err));
  CHECK(back.flags == l.flags);
  CHECK(back.node == 7);

  REQUIRE(parse_share_link("instance=a%2Fb%", l, err));  // a lone % stays as it is
  CHECK(l.instance == "a/b%");
  CHECK(l.k == -1);
  CHECK(l.node == -1);
  CHECK_FALSE(parse_share_link("k=3&node=1", l, err));
  CHECK(err.find("no instance=") != std::string::npos);
  CHECK_FALSE(parse_share_link("instance=x&k=0", l, err));
  CHECK_FALSE(parse_share_link("instance=x&node=-1", l, err));
  CHECK_FALSE(parse_share_link("instance=x&node=1e3", l, err));
  CHECK_FALSE(parse_share_link("instance=x&t=-1", l, err));
  CHECK_FALSE(parse_share_link("instance=x&t=nan", l, err));
}

TEST_CASE("a link solves its bundled instance and selects its node, the app's link round-trips") {
  App app(scripted());
  REQUIRE(open_share_link(app, "instance=eecbs-queues&node=7"));
  const Run* r = app.active_run();
  REQUIRE(r);
  CHECK(r->cursor.node == 7);
  CHECK(r->data->agents() == 5);  // the first suggested run's k
  const std::optional<std::string> link = share_link_of(app);
  REQUIRE(link);
  CHECK(link->rfind("instance=eecbs-queues&k=5&flags=--high-level+eecbs+", 0) == 0);
  CHECK(link->find("&node=7") != std::string::npos);

  // the same run: no new solve, only the node
  std::string other = *link;
  other.replace(other.find("node=7"), 6, "node=2");
  REQUIRE(open_share_link(app, other));
  CHECK(app.state().runs.size() == 1);
  CHECK(app.active_run()->cursor.node == 2);

  // other parameters: a second run, its nodes as the link says
  REQUIRE(open_share_link(app, "instance=eecbs-queues&k=3&flags=--high-level+cbs&node=1&t=1"));
  CHECK(app.state().runs.size() == 2);
  CHECK(app.active_run()->data->agents() == 3);
  CHECK(app.active_run()->cursor.node == 1);
  CHECK(app.active_run()->cursor.t == 1.0);
  CHECK(share_link_of(app)->find("&t=1") != std::string::npos);

  // bad links: the app's error, nothing else changes
  CHECK_FALSE(open_share_link(app, "instance=nope"));
  CHECK(app.state().error.find("no bundled instance 'nope'") != std::string::npos);
  CHECK(!share_link_of(app)->empty());  // the active run is still shown
  CHECK_FALSE(open_share_link(app, "instance=eecbs-queues&flags=--high-level+nope"));
  CHECK(app.state().error.find("link: flags:") == 0);
  CHECK(app.state().runs.size() == 2);
}

TEST_CASE("a trace or an uploaded instance has no link, nothing open after a failed link keeps the URL") {
  App app(scripted());
  CHECK(share_link_of(app) == std::optional<std::string>(""));
  CHECK_FALSE(open_share_link(app, "instance=nope"));
  CHECK(share_link_of(app) == std::nullopt);  // leave the user's URL as it is
  App b(scripted());
  REQUIRE(b.open(std::string(WEECBS_TEST_MAPS_DIR) + "/../maps/r-loop.scen"));  // the path is not maps/ itself
  REQUIRE(b.active_run());
  CHECK(share_link_of(b) == std::optional<std::string>(""));
}

TEST_CASE("the page's commands") {
  Saved saved;
  App app(scripted(), saved.host());
  CHECK_FALSE(app_command(app, "export trace"));  // nothing open
  CHECK_FALSE(app_command(app, "cancel"));
  CHECK_FALSE(app_command(app, "frobnicate"));
  REQUIRE(open_share_link(app, "instance=r-loop"));
  CHECK(app_command(app, "export trace"));
  CHECK(app_command(app, "export stats"));
  CHECK(app_command(app, "export paths"));
  CHECK(app_command(app, "export png"));
  CHECK(saved.files.size() == 4);
  CHECK(app_command(app, "select 3"));
  CHECK(app.active_run()->cursor.node == 3);
  CHECK_FALSE(app_command(app, "select 100000"));
  CHECK_FALSE(app_command(app, "select x"));
  CHECK(app_command(app, "time 2"));
  CHECK(app.active_run()->cursor.t == 2.0);
  CHECK(app_command(app, "agents 1"));
  CHECK(app.state().form.agents == 1);
  CHECK(app_command(app, "flags --high-level cbs -k 2"));
  CHECK(app.state().form.options.high_level == HighLevel::CBS);
  CHECK(app.state().form.agents == 2);
  CHECK_FALSE(app_command(app, "flags --r -1"));
  CHECK(app_command(app, "solve"));
  CHECK(app.state().runs.size() == 2);
  CHECK(app_command(app, "close"));
  CHECK(app.state().runs.size() == 1);
}

TEST_CASE("a restored layout is not re-tiled at the start or when a run opens, a resize re-tiles") {
  platform::Headless ui;
  platform::Host host;
  host.layout_restored = [] { return true; };
  App app(scripted(), host);
  // a saved position for the Stats window, as the platform would have loaded it
  const char* ini = "[Window][###stats]\nPos=500,300\nSize=200,150\nCollapsed=0\n";
  ImGui::LoadIniSettingsFromMemory(ini);
  ui.frame([&] { app.frame(); });
  REQUIRE(open_share_link(app, "instance=r-loop"));
  for (int i = 0; i < 3; ++i) ui.frame([&] { app.frame(); });
  ImGuiWindow* w = ImGui::FindWindowByName("Stats###stats");
  REQUIRE(w);
  CHECK(w->Pos.x == 500);
  CHECK(w->Pos.y == 300);
  ImGui::GetIO().DisplaySize = ImVec2(1000, 700);
  for (int i = 0; i < 2; ++i) ui.frame([&] { app.frame(); });
  CHECK(w->Pos.x == 0);  // the code's tiling again
}

TEST_CASE("the README's example link opens") {
  App app(scripted());
  REQUIRE(open_share_link(app, "instance=r-loop&k=2&flags=--high-level+ecbs&node=7"));
  REQUIRE(app.active_run());
  CHECK(app.state().error.empty());
  CHECK(app.active_run()->cursor.node == 7);
}
