#include "fonts.hpp"

#include <imgui.h>

#include <cstdio>

#ifndef WEECBS_FONT_PATH
#ifdef __EMSCRIPTEN__
#define WEECBS_FONT_PATH "/fonts/DejaVuSans.ttf"
#else
#define WEECBS_FONT_PATH "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
#endif
#endif

namespace weecbs::platform {

const char* default_font_path() { return WEECBS_FONT_PATH; }

bool load_fonts(float scale) {
  if (!(scale > 0.0f)) scale = 1.0f;
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  bool loaded = false;
  if (std::FILE* f = std::fopen(default_font_path(), "rb")) {
    std::fclose(f);  // AddFontFromFileTTF asserts on a missing file: check first
    loaded = io.Fonts->AddFontFromFileTTF(default_font_path(), kBaseFontSize * scale) != nullptr;
  }
  if (!loaded) {
    std::fprintf(stderr, "weecbs-viewer: font %s not found, using ImGui's built-in font\n", default_font_path());
    ImFontConfig cfg;
    cfg.SizePixels = 13.0f * scale;
    io.Fonts->AddFontDefault(&cfg);
  }
  io.Fonts->Build();
  io.FontGlobalScale = 1.0f / scale;
  return loaded;
}

}  // namespace weecbs::platform
