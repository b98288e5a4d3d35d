// Clipboard for ImGui. Native: SDL's (the X11/Wayland clipboard, set up by the SDL backend).
// Web: SDL only keeps text inside the page, so copies also go to navigator.clipboard.
#pragma once

#include <string>

namespace weecbs::platform {

void install_clipboard();  // call after ImGui_ImplSDL2_Init*

void set_clipboard_text(const std::string& text);

}  // namespace weecbs::platform
