// Small widgets ImGui 1.86 lacks.
#pragma once

#include <imgui.h>

namespace weecbs::viewer {

// A titled separator (ImGui::SeparatorText arrived in 1.89).
inline void section(const char* title) {
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.65f, 0.75f, 0.95f, 1.0f), "%s", title);
  ImGui::Separator();
}

}  // namespace weecbs::viewer

namespace weecbs::viewer {

// Keeps the next item on the current line when `width` pixels still fit there, else wraps
// (toolbars in narrow panes).
inline void same_line_if_fits(float width) {
  ImGui::SameLine();
  if (ImGui::GetContentRegionAvail().x < width) ImGui::NewLine();
}

inline float checkbox_width(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}
inline float button_width(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + ImGui::GetStyle().FramePadding.x * 2;
}

}  // namespace weecbs::viewer
