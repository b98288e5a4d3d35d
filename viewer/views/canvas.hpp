// A pan/zoom canvas: world coordinates mapped to screen by an offset and per-axis scales.
// Drag (any button) pans, the wheel zooms about the mouse; ctrl+wheel zooms x only (wide CTs),
// shift+wheel y only.
#pragma once

#include <imgui.h>

namespace weecbs::viewer {

struct PanZoom {
  ImVec2 offset{0, 0};     // screen position of world (0,0) relative to the canvas's top-left
  float sx = 16, sy = 16;  // pixels per world unit
  float min_scale = 1e-4f, max_scale = 400.0f;

  ImVec2 to_screen(ImVec2 origin, float wx, float wy) const {
    return ImVec2(origin.x + offset.x + wx * sx, origin.y + offset.y + wy * sy);
  }
  float world_x(ImVec2 origin, float px) const { return (px - origin.x - offset.x) / sx; }
  float world_y(ImVec2 origin, float py) const { return (py - origin.y - offset.y) / sy; }
};

struct CanvasFrame {
  ImVec2 min{0, 0}, max{0, 0};
  bool hovered = false;
  bool clicked = false;  // left button released without dragging
  bool double_clicked = false;
  bool right_clicked = false;
  ImVec2 mouse{0, 0};
  ImVec2 size() const { return ImVec2(max.x - min.x, max.y - min.y); }
  bool contains(ImVec2 p) const { return p.x >= min.x && p.y >= min.y && p.x < max.x && p.y < max.y; }
};

// Takes the rest of the window's content region (at least a small minimum) as the canvas.
CanvasFrame canvas(const char* id, PanZoom& pz);

// Fits the world box [x0,x1]x[y0,y1] into `size` with `margin` pixels; square cells when `same_scale`.
void fit(PanZoom& pz, ImVec2 size, float x0, float y0, float x1, float y1, bool same_scale, float margin,
         float max_scale_x, float max_scale_y);

// Moves the view (not the zoom) so world point (wx, wy) is on screen with `margin` pixels to spare.
void keep_visible(PanZoom& pz, ImVec2 size, float wx, float wy, float margin);

}  // namespace weecbs::viewer
