// A small plotting layer on ImDrawList (ImPlot is not packaged in Debian): line, bar and
// point series over numeric or categorical x, axes with nice ticks (linear or log y), a
// legend (click toggles a series), a hover read-out, x zoom (wheel) and pan (drag), and a
// click that reports the x under the mouse so the caller can move its cursor.
//
// Immediate mode: build a Plot each frame from spans into the model (no copies), then
// show() it. Dense series are drawn as a per-pixel min/max envelope, cached per plot and
// series while the data, the x range and the width stay the same (1M-point series cost a
// pass only when they change). render() draws into any draw list (the PNG export).
#pragma once

#include <imgui.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace weecbs::viewer::plot {

// A column of numbers viewed in place: y[i] at x = x0 + i * dx.
struct Column {
  enum Type : uint8_t { F32, I32, U32, F64 };
  const void* data = nullptr;
  size_t n = 0;
  Type type = F32;
  double x0 = 0, dx = 1;
  double at(size_t i) const {
    switch (type) {
      case F32: return static_cast<const float*>(data)[i];
      case I32: return static_cast<const int32_t*>(data)[i];
      case U32: return static_cast<const uint32_t*>(data)[i];
      case F64: return static_cast<const double*>(data)[i];
    }
    return 0;
  }
  double x(size_t i) const { return x0 + dx * static_cast<double>(i); }
};
inline Column col(std::span<const float> v, double x0 = 0, double dx = 1) {
  return {v.data(), v.size(), Column::F32, x0, dx};
}
inline Column col(std::span<const double> v, double x0 = 0, double dx = 1) {
  return {v.data(), v.size(), Column::F64, x0, dx};
}
inline Column col(std::span<const int32_t> v, double x0 = 0, double dx = 1) {
  return {v.data(), v.size(), Column::I32, x0, dx};
}
inline Column col(std::span<const uint32_t> v, double x0 = 0, double dx = 1) {
  return {v.data(), v.size(), Column::U32, x0, dx};
}

enum class Kind : uint8_t { Line, Bars, Points };
enum class Scale : uint8_t { Linear, Log };

struct Series {
  std::string label;
  Column y;
  ImU32 color = IM_COL32(80, 160, 255, 255);
  Kind kind = Kind::Line;
  float width = 1.5f;
  std::vector<ImU32> bar_colors;  // bars: a colour per point (empty: `color`)
};

struct Spec {
  std::string title;  // drawn above the plot area ("" = none)
  std::string x_label, y_label;
  Scale y_scale = Scale::Linear;
  bool y_include_zero = true;           // linear scale: the y range reaches 0
  bool integer_x = true;                // x ticks on whole numbers (indices)
  std::vector<std::string> categories;  // categorical x: one slot per label (bars)
  bool interactive_x = true;            // wheel zooms x, drag pans, double-click resets
  bool legend = true;
  float font_scale = 0.85f;  // tick and legend labels, relative to the UI font
};

struct Result {
  bool hovered = false;
  bool clicked = false;  // left click without a drag: `x` is where
  double x = 0;          // x under the mouse (data units; categorical: the slot index)
  int64_t index = -1;    // nearest point of the first visible series (categorical: the slot)
};

class Plot {
 public:
  explicit Plot(const char* id, Spec spec = {});
  Plot& add(Series s);
  Plot& line(const char* label, Column y, ImU32 color, float width = 1.5f);
  Plot& bars(const char* label, Column y, ImU32 color, std::vector<ImU32> per_bar = {});
  Plot& points(const char* label, Column y, ImU32 color);
  Plot& vline(double x, ImU32 color, const char* label = nullptr);
  Plot& hline(double y, ImU32 color, const char* label = nullptr);

  // An interactive widget of `size` in the current window (negative: the rest of the region).
  Result show(ImVec2 size);
  // Drawing only, into any draw list, over the full x range (or the widget's zoom if `use_view`).
  void render(ImDrawList* dl, ImVec2 min, ImVec2 max, bool use_view = false) const;

 private:
  struct Line {
    double v;
    ImU32 color;
    std::string label;
  };
  struct Frame;
  void draw(ImDrawList* dl, ImVec2 min, ImVec2 max, double x0, double x1, uint32_t hidden,
            std::vector<ImVec4>* legend_boxes) const;
  void x_extent(double& x0, double& x1) const;

  ImGuiID id_;
  Spec spec_;
  std::vector<Series> series_;
  std::vector<Line> vlines_, hlines_;
};

// "12.3k", "4.56M", "0.25": short numbers for ticks and read-outs.
std::string short_number(double v);
// Tick positions covering [lo, hi], about `max_ticks` of them on 1-2-5 steps.
std::vector<double> nice_ticks(double lo, double hi, int max_ticks, bool integers);

}  // namespace weecbs::viewer::plot
