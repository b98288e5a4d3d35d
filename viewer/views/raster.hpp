// PNG of one panel's drawing, made without the GPU: the drawing goes into an offscreen
// ImDrawList, whose triangles (per-vertex colour, the font atlas for text) are rasterised in
// software and encoded with stb_image_write. The same bytes natively and on the web, so the
// export goes through the app's save path (atomic file / download) like the others.
#pragma once

#include <imgui.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace weecbs::viewer {

// RGBA8 pixels (top row first) of `dl` drawn over [0, w) x [0, h) logical pixels at `scale`
// image pixels per logical pixel, on an opaque `background`.
std::vector<uint8_t> rasterize(const ImDrawList& dl, int w, int h, float scale, ImU32 background);

// draw(dl, min, max) into a w x h offscreen list, rasterised at the display's framebuffer
// scale; PNG bytes ("" on failure). Call inside a frame (it uses the current font).
std::string render_png(int w, int h, const std::function<void(ImDrawList*, ImVec2, ImVec2)>& draw,
                       ImU32 background = IM_COL32(16, 18, 22, 255));

std::string encode_png(const std::vector<uint8_t>& rgba, int w, int h);

}  // namespace weecbs::viewer
