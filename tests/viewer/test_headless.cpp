// The headless helper: frames run without a window, scripted mouse input reaches widgets.
#include "platform/headless.hpp"

#include <catch2/catch.hpp>

using weecbs::platform::Headless;

TEST_CASE("headless: a frame runs and produces draw data", "[headless]") {
  Headless h;
  auto draw = [] {
    ImGui::Begin("w");
    ImGui::TextUnformatted("hello");
    ImGui::End();
  };
  h.frame(draw);  // a new auto-sized window stays hidden for its first frame
  ImDrawData* dd = h.frame(draw);
  REQUIRE(dd != nullptr);
  CHECK(dd->Valid);
  CHECK(dd->TotalVtxCount > 0);
  CHECK(ImGui::GetIO().DisplaySize.x == 1280.0f);
  CHECK(h.frames() == 2);
}

TEST_CASE("headless: 32-bit draw indices, as on the web", "[headless]") { STATIC_REQUIRE(sizeof(ImDrawIdx) == 4); }

TEST_CASE("headless: a click via MousePos/MouseDown presses a button", "[headless]") {
  Headless h;
  int presses = 0;
  ImVec2 centre{0, 0};
  auto draw = [&] {
    ImGui::SetNextWindowPos(ImVec2(100, 100));
    ImGui::Begin("buttons", nullptr, ImGuiWindowFlags_NoMove);
    if (ImGui::Button("press")) ++presses;
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    centre = ImVec2((a.x + b.x) / 2, (a.y + b.y) / 2);
    ImGui::End();
  };
  h.frame(draw);  // lay out once to learn where the button is
  REQUIRE(centre.x > 100.0f);

  h.click(ImVec2(5, 5), draw);  // outside: nothing
  CHECK(presses == 0);
  h.click(centre, draw);
  CHECK(presses == 1);
  h.click(centre, draw);
  CHECK(presses == 2);
}

TEST_CASE("headless: the previous context is restored", "[headless]") {
  ImGuiContext* before = ImGui::GetCurrentContext();
  {
    Headless outer;
    {
      Headless inner;
      CHECK(ImGui::GetCurrentContext() == inner.context());
    }
    CHECK(ImGui::GetCurrentContext() == outer.context());
  }
  CHECK(ImGui::GetCurrentContext() == before);
}
