#include "views/canvas.hpp"

#include <algorithm>
#include <cmath>

namespace weecbs::viewer {

CanvasFrame canvas(const char* id, PanZoom& pz) {
  CanvasFrame f;
  f.min = ImGui::GetCursorScreenPos();
  ImVec2 size = ImGui::GetContentRegionAvail();
  size.x = std::max(size.x, 32.0f);
  size.y = std::max(size.y, 32.0f);
  f.max = ImVec2(f.min.x + size.x, f.min.y + size.y);
  ImGui::InvisibleButton(
      id, size,
      ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  const ImGuiIO& io = ImGui::GetIO();
  f.hovered = ImGui::IsItemHovered();
  f.mouse = io.MousePos;
  if (ImGui::IsItemActive())
    for (int b = 0; b < 3; ++b)
      if (ImGui::IsMouseDragging(b, 2.0f)) {
        pz.offset.x += io.MouseDelta.x;
        pz.offset.y += io.MouseDelta.y;
        break;
      }
  const bool still = io.MouseDragMaxDistanceSqr[0] < 16.0f;
  f.clicked = f.hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Left) && still;
  f.double_clicked = f.hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
  f.right_clicked =
      f.hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Right) && io.MouseDragMaxDistanceSqr[1] < 16.0f;
  if (f.hovered && io.MouseWheel != 0.0f) {
    const float k = std::pow(1.2f, io.MouseWheel);
    const float wx = pz.world_x(f.min, f.mouse.x), wy = pz.world_y(f.min, f.mouse.y);
    if (!io.KeyShift) pz.sx = std::clamp(pz.sx * k, pz.min_scale, pz.max_scale);
    if (!io.KeyCtrl) pz.sy = std::clamp(pz.sy * k, pz.min_scale, pz.max_scale);
    // keep the world point under the mouse in place
    pz.offset.x = f.mouse.x - f.min.x - wx * pz.sx;
    pz.offset.y = f.mouse.y - f.min.y - wy * pz.sy;
  }
  return f;
}

void fit(PanZoom& pz, ImVec2 size, float x0, float y0, float x1, float y1, bool same_scale, float margin,
         float max_scale_x, float max_scale_y) {
  const float w = std::max(1e-3f, x1 - x0), h = std::max(1e-3f, y1 - y0);
  const float aw = std::max(8.0f, size.x - 2 * margin), ah = std::max(8.0f, size.y - 2 * margin);
  pz.sx = std::clamp(aw / w, pz.min_scale, max_scale_x);
  pz.sy = std::clamp(ah / h, pz.min_scale, max_scale_y);
  if (same_scale) pz.sx = pz.sy = std::min(pz.sx, pz.sy);
  pz.offset.x = size.x / 2 - (x0 + x1) / 2 * pz.sx;
  pz.offset.y = size.y / 2 - (y0 + y1) / 2 * pz.sy;
}

void keep_visible(PanZoom& pz, ImVec2 size, float wx, float wy, float margin) {
  const float px = pz.offset.x + wx * pz.sx, py = pz.offset.y + wy * pz.sy;
  margin = std::min(margin, std::min(size.x, size.y) / 3);
  if (px < margin || px > size.x - margin) pz.offset.x = size.x / 2 - wx * pz.sx;
  if (py < margin || py > size.y - margin) pz.offset.y = size.y / 2 - wy * pz.sy;
}

}  // namespace weecbs::viewer
