// The SDL2 window with its GL context and the ImGui SDL2/OpenGL3 backends.
// Native: desktop GL 3.0 core ("#version 130"). Web: WebGL2 = GLES 3.0 ("#version 300 es").
#pragma once

#include <string>

struct SDL_Window;

namespace weecbs::platform {

struct Window {
  SDL_Window* sdl = nullptr;
  void* gl = nullptr;       // SDL_GLContext
  float font_scale = 0.0f;  // scale the font atlas was built for
};

// Creates SDL video, the window (resizable, high-DPI), the GL context, the ImGui context and
// both backends. On failure prints why and returns false.
bool open_window(Window& w, const std::string& title, int width, int height);
void close_window(Window& w);

// Drawable pixels per logical pixel (2 on a retina display or devicePixelRatio 2).
float framebuffer_scale(const Window& w);
void drawable_size(const Window& w, int& width, int& height);

// Rebuilds the font atlas when the framebuffer scale changed (window moved to another
// display, browser zoom). Call before the backends' NewFrame.
void update_fonts(Window& w);

}  // namespace weecbs::platform
