// The main loop: a plain loop natively, emscripten_set_main_loop on the web.
#pragma once

#include "host.hpp"

#include <optional>
#include <string>

namespace weecbs::platform {

struct WindowConfig {
  std::string title = "weecbs viewer";
  int width = 0;  // logical pixels, 0: most of the screen (natively); on the web the canvas CSS size wins
  int height = 0;
  std::optional<std::string> screenshot;  // PNG written at the end of frame `frames`
  std::optional<int> frames;              // quit after this many frames (native)
};

// The Host bound to the running loop (valid for the program's lifetime).
Host host();

// Opens the window and runs `hooks` every frame. Native: returns the exit code when the window
// closes (1 if the window or the requested screenshot failed). Web: never returns; hooks and
// everything they capture must live on the heap or in statics.
int main_loop(const WindowConfig& config, Hooks hooks);

}  // namespace weecbs::platform
