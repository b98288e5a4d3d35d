#include "clipboard.hpp"

#include <SDL.h>
#include <imgui.h>

#ifdef __EMSCRIPTEN__
#include <emscripten.h>
#endif

namespace weecbs::platform {

#ifdef __EMSCRIPTEN__
namespace {

// Asynchronous and permission-gated: a failure only means the OS clipboard misses it.
// JavaScript below: clang-format would break it (=== and regex literals).
// clang-format off
EM_JS(void, weecbs_js_copy, (const char* text), {
  try {
    if (navigator.clipboard) navigator.clipboard.writeText(UTF8ToString(text)).catch(function() {});
  } catch (e) {}
});
// clang-format on

void web_set_clipboard(void*, const char* text) {
  SDL_SetClipboardText(text);  // in-page copy, so paste inside the app works synchronously
  weecbs_js_copy(text);
}

}  // namespace
#endif

void install_clipboard() {
#ifdef __EMSCRIPTEN__
  ImGui::GetIO().SetClipboardTextFn = web_set_clipboard;
#endif
}

void set_clipboard_text(const std::string& text) { ImGui::SetClipboardText(text.c_str()); }

}  // namespace weecbs::platform
