#include "views/raster.hpp"

#include <algorithm>
#include <cmath>

// STATIC: private copies of stb's functions (the platform layer has its own).
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace weecbs::viewer {
namespace {

struct Tex {
  const unsigned char* px = nullptr;  // RGBA32
  int w = 0, h = 0;
  float alpha(float u, float v) const {
    if (!px) return 1;
    const int x = std::clamp(static_cast<int>(u * static_cast<float>(w)), 0, w - 1),
              y = std::clamp(static_cast<int>(v * static_cast<float>(h)), 0, h - 1);
    return static_cast<float>(px[(static_cast<size_t>(y) * w + x) * 4 + 3]) / 255.0f;
  }
};

float edge(ImVec2 a, ImVec2 b, float px, float py) { return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x); }

// Top-left rule, so pixels on an edge shared by two triangles are filled once.
bool top_left(ImVec2 a, ImVec2 b, bool ccw) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  return ccw ? (dy > 0 || (dy == 0 && dx < 0)) : (dy < 0 || (dy == 0 && dx > 0));
}

}  // namespace

std::vector<uint8_t> rasterize(const ImDrawList& dl, int w, int h, float scale, ImU32 background) {
  const int W = std::max(1, static_cast<int>(std::lround(static_cast<float>(w) * scale))),
            H = std::max(1, static_cast<int>(std::lround(static_cast<float>(h) * scale)));
  std::vector<float> img(static_cast<size_t>(W) * H * 3);
  const ImVec4 bg = ImGui::ColorConvertU32ToFloat4(background);
  for (size_t i = 0; i < img.size(); i += 3) img[i] = bg.x, img[i + 1] = bg.y, img[i + 2] = bg.z;
  Tex tex;
  if (ImGui::GetCurrentContext()) {
    unsigned char* px = nullptr;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&px, &tex.w, &tex.h);
    tex.px = px;
  }
  const ImDrawVert* vb = dl.VtxBuffer.Data;
  const ImDrawIdx* ib = dl.IdxBuffer.Data;
  for (const ImDrawCmd& cmd : dl.CmdBuffer) {
    if (cmd.UserCallback || cmd.ElemCount == 0) continue;
    const int cx0 = std::max(0, static_cast<int>(cmd.ClipRect.x * scale)),
              cy0 = std::max(0, static_cast<int>(cmd.ClipRect.y * scale));
    const int cx1 = std::min(W, static_cast<int>(std::ceil(cmd.ClipRect.z * scale))),
              cy1 = std::min(H, static_cast<int>(std::ceil(cmd.ClipRect.w * scale)));
    for (unsigned int e = 0; e + 2 < cmd.ElemCount; e += 3) {
      const ImDrawVert* v[3];
      ImVec2 p[3];
      for (int k = 0; k < 3; ++k) {
        v[k] = &vb[cmd.VtxOffset + ib[cmd.IdxOffset + e + k]];
        p[k] = ImVec2(v[k]->pos.x * scale, v[k]->pos.y * scale);
      }
      const float area = edge(p[0], p[1], p[2].x, p[2].y);
      if (std::fabs(area) < 1e-6f) continue;
      const bool ccw = area > 0;
      const int x0 = std::max(cx0, static_cast<int>(std::floor(std::min({p[0].x, p[1].x, p[2].x}))));
      const int x1 = std::min(cx1 - 1, static_cast<int>(std::ceil(std::max({p[0].x, p[1].x, p[2].x}))));
      const int y0 = std::max(cy0, static_cast<int>(std::floor(std::min({p[0].y, p[1].y, p[2].y}))));
      const int y1 = std::min(cy1 - 1, static_cast<int>(std::ceil(std::max({p[0].y, p[1].y, p[2].y}))));
      if (x1 < x0 || y1 < y0) continue;
      ImVec4 c[3];
      for (int k = 0; k < 3; ++k) c[k] = ImGui::ColorConvertU32ToFloat4(v[k]->col);
      const bool tl0 = top_left(p[1], p[2], ccw), tl1 = top_left(p[2], p[0], ccw), tl2 = top_left(p[0], p[1], ccw);
      const float inv = 1.0f / area;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const float fx = static_cast<float>(x) + 0.5f, fy = static_cast<float>(y) + 0.5f;
          float w0 = edge(p[1], p[2], fx, fy) * inv, w1 = edge(p[2], p[0], fx, fy) * inv,
                w2 = edge(p[0], p[1], fx, fy) * inv;
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          if ((w0 == 0 && !tl0) || (w1 == 0 && !tl1) || (w2 == 0 && !tl2)) continue;
          const float u = w0 * v[0]->uv.x + w1 * v[1]->uv.x + w2 * v[2]->uv.x,
                      t = w0 * v[0]->uv.y + w1 * v[1]->uv.y + w2 * v[2]->uv.y;
          const float a = (w0 * c[0].w + w1 * c[1].w + w2 * c[2].w) * tex.alpha(u, t);
          if (a <= 0) continue;
          float* d = &img[(static_cast<size_t>(y) * W + x) * 3];
          d[0] += (w0 * c[0].x + w1 * c[1].x + w2 * c[2].x - d[0]) * a;
          d[1] += (w0 * c[0].y + w1 * c[1].y + w2 * c[2].y - d[1]) * a;
          d[2] += (w0 * c[0].z + w1 * c[1].z + w2 * c[2].z - d[2]) * a;
        }
    }
  }
  std::vector<uint8_t> out(static_cast<size_t>(W) * H * 4);
  for (size_t i = 0, j = 0; i < img.size(); i += 3, j += 4) {
    for (int k = 0; k < 3; ++k) out[j + k] = static_cast<uint8_t>(std::clamp(img[i + k], 0.0f, 1.0f) * 255.0f + 0.5f);
    out[j + 3] = 255;
  }
  return out;
}

std::string encode_png(const std::vector<uint8_t>& rgba, int w, int h) {
  if (w <= 0 || h <= 0 || rgba.size() != static_cast<size_t>(w) * h * 4) return {};
  std::string out;
  auto append = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), static_cast<size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &out, w, h, 4, rgba.data(), w * 4)) return {};
  return out;
}

std::string render_png(int w, int h, const std::function<void(ImDrawList*, ImVec2, ImVec2)>& draw, ImU32 background) {
  if (!ImGui::GetCurrentContext() || w <= 0 || h <= 0) return {};
  ImDrawList dl(ImGui::GetDrawListSharedData());
  dl._ResetForNewFrame();
  dl.PushTextureID(ImGui::GetIO().Fonts->TexID);
  dl.PushClipRect(ImVec2(0, 0), ImVec2(static_cast<float>(w), static_cast<float>(h)));
  draw(&dl, ImVec2(0, 0), ImVec2(static_cast<float>(w), static_cast<float>(h)));
  const float scale = std::clamp(ImGui::GetIO().DisplayFramebufferScale.x, 1.0f, 3.0f);
  const std::vector<uint8_t> px = rasterize(dl, w, h, scale, background);
  return encode_png(px, static_cast<int>(std::lround(static_cast<float>(w) * scale)),
                    static_cast<int>(std::lround(static_cast<float>(h) * scale)));
}

}  // namespace weecbs::viewer
