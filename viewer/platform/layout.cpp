#include "layout.hpp"

#include "settings.hpp"

#include <cmath>
#include <cstdio>

namespace weecbs::platform {
namespace {

bool g_restored = false;
ImVec2 g_display{0, 0};

std::string size_line(ImVec2 d) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "; weecbs display %dx%d\n", static_cast<int>(std::lround(d.x)),
                static_cast<int>(std::lround(d.y)));
  return buf;
}

}  // namespace

void restore_layout(ImVec2 display) {
  g_display = display;
  ImGui::GetIO().IniSavingRate = 1.0f;  // a reload soon after a change keeps it
  const std::string text = load_setting("imgui.ini");
  // Saved at another size: the code's tiling fits this window better than a stale layout.
  if (text.empty() || text.rfind(size_line(display), 0) != 0) return;
  ImGui::LoadIniSettingsFromMemory(text.c_str(), text.size());  // lines before a [section] are skipped
  g_restored = true;
}

bool layout_restored() { return g_restored; }

namespace {
std::string g_saved;  // the text last stored

std::string ini_text() {
  size_t n = 0;
  const char* ini = ImGui::SaveIniSettingsToMemory(&n);
  return size_line(ImGui::GetIO().DisplaySize) + std::string(ini, n);
}

void store(const std::string& text) {
  if (text == g_saved) return;
  store_setting("imgui.ini", text);
  g_saved = text;
}
}  // namespace

std::string layout_text() {
  // SaveIniSettingsToMemory also cancels ImGui's pending save (it zeroes the dirty timer), so
  // a read between a window move and its save would lose the move: store what was read.
  std::string text = ini_text();
  store(text);
  return text;
}

void save_layout_if_changed() {
  ImGuiIO& io = ImGui::GetIO();
  if (!io.WantSaveIniSettings) return;
  io.WantSaveIniSettings = false;
  store(ini_text());
}

}  // namespace weecbs::platform
