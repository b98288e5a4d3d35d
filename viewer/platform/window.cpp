#include "window.hpp"

#include "clipboard.hpp"
#include "fonts.hpp"
#include "texture.hpp"

#include <SDL.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <imgui_impl_sdl.h>
#include <algorithm>

#include <cmath>
#include <cstdio>

namespace weecbs::platform {
namespace {

const char* set_gl_attributes() {
#ifdef __EMSCRIPTEN__
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_FLAGS, 0);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_ES);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
  return "#version 300 es";
#else
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_FLAGS, 0);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
  return "#version 130";
#endif
}

}  // namespace

bool open_window(Window& w, const std::string& title, int width, int height) {
  // Without this hint SDL turns off the X11 compositor for our window; keep the desktop as is.
  SDL_SetHint(SDL_HINT_VIDEO_X11_NET_WM_BYPASS_COMPOSITOR, "0");
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0) {
    std::fprintf(stderr, "weecbs-viewer: SDL_Init failed: %s\n", SDL_GetError());
    return false;
  }
  const char* glsl = set_gl_attributes();
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 0);
  SDL_GL_SetAttribute(SDL_GL_STENCIL_SIZE, 0);
  const auto flags = static_cast<SDL_WindowFlags>(SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
  if (width <= 0 || height <= 0) {  // follow the screen: 90% of its usable area, 1280x800 if unknown
    SDL_Rect r{0, 0, 0, 0};
    const bool known = SDL_GetDisplayUsableBounds(0, &r) == 0 && r.w > 0 && r.h > 0;
    width = known ? std::max(640, r.w * 9 / 10) : 1280;
    height = known ? std::max(480, r.h * 9 / 10) : 800;
  }
  w.sdl = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height, flags);
  if (!w.sdl) {
    std::fprintf(stderr, "weecbs-viewer: SDL_CreateWindow failed: %s\n", SDL_GetError());
    SDL_Quit();
    return false;
  }
  w.gl = SDL_GL_CreateContext(w.sdl);
  if (!w.gl) {
    std::fprintf(stderr, "weecbs-viewer: no OpenGL context: %s\n", SDL_GetError());
    SDL_DestroyWindow(w.sdl);
    SDL_Quit();
    return false;
  }
  SDL_GL_MakeCurrent(w.sdl, w.gl);
  SDL_GL_SetSwapInterval(1);  // vsync where there is one; the browser paces us anyway

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
  io.IniFilename = nullptr;  // layout comes from code, not from a stray imgui.ini
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForOpenGL(w.sdl, w.gl);
  ImGui_ImplOpenGL3_Init(glsl);
  install_clipboard();
  update_fonts(w);
  set_gl_alive(true);
  return true;
}

void close_window(Window& w) {
  if (!w.sdl) return;
  set_gl_alive(false);  // textures the app still holds are dropped with the context
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
  SDL_GL_DeleteContext(w.gl);
  SDL_DestroyWindow(w.sdl);
  SDL_Quit();
  w = Window{};
}

void drawable_size(const Window& w, int& width, int& height) { SDL_GL_GetDrawableSize(w.sdl, &width, &height); }

float framebuffer_scale(const Window& w) {
  int ww = 0, wh = 0, dw = 0, dh = 0;
  SDL_GetWindowSize(w.sdl, &ww, &wh);
  drawable_size(w, dw, dh);
  if (ww <= 0 || dw <= 0) return 1.0f;
  const float s = static_cast<float>(dw) / static_cast<float>(ww);
  return s > 0.5f ? s : 1.0f;
}

void update_fonts(Window& w) {
  const float scale = framebuffer_scale(w);
  if (std::fabs(scale - w.font_scale) < 0.01f) return;
  load_fonts(scale);
  if (w.font_scale > 0.0f) {  // a texture exists already: upload the new atlas
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  w.font_scale = scale;
}

}  // namespace weecbs::platform
