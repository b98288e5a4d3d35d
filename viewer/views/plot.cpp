#include "views/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace weecbs::viewer::plot {
namespace {

constexpr ImU32 kBack = IM_COL32(24, 26, 32, 255);
constexpr ImU32 kFrame = IM_COL32(90, 95, 110, 255);
constexpr ImU32 kGrid = IM_COL32(255, 255, 255, 22);
constexpr ImU32 kText = IM_COL32(200, 204, 214, 255);
constexpr ImU32 kDim = IM_COL32(140, 145, 160, 255);

struct ViewState {
  bool zoomed = false;
  double x0 = 0, x1 = 1;
  uint32_t hidden = 0;  // bit per series index
};
std::unordered_map<ImGuiID, ViewState>& views() {
  static std::unordered_map<ImGuiID, ViewState> v;
  return v;
}

// Per-pixel min/max of a dense series over the view, cached while its inputs stay the same.
struct Envelope {
  const void* data = nullptr;
  size_t n = 0;
  double x0 = 0, dx = 0, v0 = 0, v1 = 0;
  int width = 0;
  std::vector<float> lo, hi, last;
  std::vector<uint8_t> has;
};
std::unordered_map<uint64_t, Envelope>& envelopes() {
  static std::unordered_map<uint64_t, Envelope> e;
  if (e.size() > 512) e.clear();  // many plots came and went: start over
  return e;
}

void index_range(const Column& c, double x0, double x1, size_t& i0, size_t& i1) {
  if (c.n == 0 || c.dx <= 0) {
    i0 = 0, i1 = c.n;
    return;
  }
  const double a = std::floor((x0 - c.x0) / c.dx) - 1, b = std::ceil((x1 - c.x0) / c.dx) + 2;
  i0 = static_cast<size_t>(std::clamp(a, 0.0, static_cast<double>(c.n)));
  i1 = static_cast<size_t>(std::clamp(b, 0.0, static_cast<double>(c.n)));
}

const Envelope& envelope(uint64_t key, const Column& c, double v0, double v1, int width, size_t i0, size_t i1) {
  Envelope& e = envelopes()[key];
  if (e.data == c.data && e.n == c.n && e.x0 == c.x0 && e.dx == c.dx && e.v0 == v0 && e.v1 == v1 && e.width == width)
    return e;
  e.data = c.data, e.n = c.n, e.x0 = c.x0, e.dx = c.dx, e.v0 = v0, e.v1 = v1, e.width = width;
  e.lo.assign(width, 0);
  e.hi.assign(width, 0);
  e.last.assign(width, 0);
  e.has.assign(width, 0);
  const double k = static_cast<double>(width) / std::max(1e-300, v1 - v0);
  for (size_t i = i0; i < i1; ++i) {
    const int px = std::clamp(static_cast<int>((c.x(i) - v0) * k), 0, width - 1);
    const float y = static_cast<float>(c.at(i));
    if (!e.has[px])
      e.has[px] = 1, e.lo[px] = e.hi[px] = y;
    else
      e.lo[px] = std::min(e.lo[px], y), e.hi[px] = std::max(e.hi[px], y);
    e.last[px] = y;
  }
  return e;
}

// Raw quads in one reservation: thousands of envelope columns cost little.
struct Quads {
  struct Q {
    ImVec2 a, b;
    ImU32 col;
  };
  std::vector<Q> q;
  void rect(ImVec2 a, ImVec2 b, ImU32 col) { q.push_back({a, b, col}); }
  void flush(ImDrawList* dl) {
    if (q.empty()) return;
    const ImVec2 uv = ImGui::GetFontTexUvWhitePixel();
    dl->PrimReserve(static_cast<int>(q.size()) * 6, static_cast<int>(q.size()) * 4);
    for (const Q& x : q) dl->PrimRectUV(x.a, x.b, uv, uv, x.col);
    q.clear();
  }
};

void text(ImDrawList* dl, float fs, ImVec2 p, ImU32 col, const std::string& s) {
  dl->AddText(ImGui::GetFont(), fs, p, col, s.c_str());
}
ImVec2 text_size(float fs, const std::string& s) { return ImGui::GetFont()->CalcTextSizeA(fs, 1e9f, 0, s.c_str()); }

}  // namespace

std::string short_number(double v) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : (v < 0 ? "-inf" : "nan");
  char buf[32];
  const double a = std::fabs(v);
  if (a >= 1e9)
    std::snprintf(buf, sizeof buf, "%.3gG", v / 1e9);
  else if (a >= 1e6)
    std::snprintf(buf, sizeof buf, "%.3gM", v / 1e6);
  else if (a >= 1e4)
    std::snprintf(buf, sizeof buf, "%.3gk", v / 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::vector<double> nice_ticks(double lo, double hi, int max_ticks, bool integers) {
  std::vector<double> t;
  if (!(hi > lo) || max_ticks < 1 || !std::isfinite(lo) || !std::isfinite(hi)) return t;
  const double raw = (hi - lo) / max_ticks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  double step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
  if (integers) step = std::max(1.0, std::round(step));
  for (double x = std::ceil(lo / step) * step; x <= hi + step * 1e-9 && t.size() < 64; x += step)
    t.push_back(std::fabs(x) < step * 1e-9 ? 0 : x);
  return t;
}

Plot::Plot(const char* id, Spec spec) : id_(ImGui::GetID(id)), spec_(std::move(spec)) {}

Plot& Plot::add(Series s) {
  series_.push_back(std::move(s));
  return *this;
}
Plot& Plot::line(const char* label, Column y, ImU32 color, float width) {
  return add({label, y, color, Kind::Line, width, {}});
}
Plot& Plot::bars(const char* label, Column y, ImU32 color, std::vector<ImU32> per_bar) {
  return add({label, y, color, Kind::Bars, 1, std::move(per_bar)});
}
Plot& Plot::points(const char* label, Column y, ImU32 color) { return add({label, y, color, Kind::Points, 1, {}}); }
Plot& Plot::vline(double x, ImU32 color, const char* label) {
  vlines_.push_back({x, color, label ? label : ""});
  return *this;
}
Plot& Plot::hline(double y, ImU32 color, const char* label) {
  hlines_.push_back({y, color, label ? label : ""});
  return *this;
}

void Plot::x_extent(double& x0, double& x1) const {
  if (!spec_.categories.empty()) {
    x0 = -0.5, x1 = static_cast<double>(spec_.categories.size()) - 0.5;
    return;
  }
  x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  for (const Series& s : series_)
    if (s.y.n > 0) {
      x0 = std::min(x0, s.y.x(0));
      x1 = std::max(x1, s.y.x(s.y.n - 1));
      if (s.kind == Kind::Bars) x0 -= s.y.dx * 0.5, x1 += s.y.dx * 0.5;
    }
  if (!(x1 >= x0)) x0 = 0, x1 = 1;
  if (x1 - x0 < 1e-9) x0 -= 0.5, x1 += 0.5;
}

void Plot::draw(ImDrawList* dl, ImVec2 min, ImVec2 max, double x0, double x1, uint32_t hidden,
                std::vector<ImVec4>* legend_boxes) const {
  const float fs = ImGui::GetFontSize() * spec_.font_scale;
  const bool log_y = spec_.y_scale == Scale::Log;
  const bool categorical = !spec_.categories.empty();
  float top = min.y;
  float legend_x = min.x;                                // where the legend starts on the title row
  if (!spec_.title.empty() || !spec_.y_label.empty()) {  // no rotated text in ImGui: the y label follows the title
    const float ts = ImGui::GetFontSize() * 0.9f;
    text(dl, ts, ImVec2(min.x + 4, top), kText, spec_.title);
    legend_x = min.x + 4 + text_size(ts, spec_.title).x + 10;
    if (!spec_.y_label.empty()) {
      text(dl, fs, ImVec2(legend_x, top + (ts - fs)), kDim, spec_.y_label);
      legend_x += text_size(fs, spec_.y_label).x + 10;
    }
    top += ts + 3;
  }
  const float left = min.x + text_size(fs, "-888.8k").x + 8;
  const float bottom = max.y - fs - 6 - (spec_.x_label.empty() ? 0 : fs + 2);
  const ImVec2 a(left, top + 4), b(std::max(left + 20, max.x - 8), std::max(top + 24, bottom));
  const int width = std::max(1, static_cast<int>(b.x - a.x));
  auto ty = [&](double v) { return log_y ? std::log10(std::max(v, 1e-300)) : v; };

  // y range over what is visible
  double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
  auto take = [&](double v) {
    if (!std::isfinite(v) || (log_y && v <= 0)) return;
    y0 = std::min(y0, v), y1 = std::max(y1, v);
  };
  for (size_t si = 0; si < series_.size(); ++si) {
    if (hidden >> (si & 31) & 1) continue;
    const Series& s = series_[si];
    size_t i0, i1;
    index_range(s.y, x0, x1, i0, i1);
    if (categorical) i0 = 0, i1 = s.y.n;
    if (i1 - i0 > static_cast<size_t>(2 * width) && !categorical) {
      const Envelope& e = envelope(static_cast<uint64_t>(id_) << 8 | si, s.y, x0, x1, width, i0, i1);
      for (int px = 0; px < width; ++px)
        if (e.has[px]) take(e.lo[px]), take(e.hi[px]);
    } else {
      for (size_t i = i0; i < i1; ++i) take(s.y.at(i));
    }
  }
  for (const Line& h : hlines_) take(h.v);
  if (!(y1 >= y0)) y0 = 0, y1 = 1;
  if (!log_y && spec_.y_include_zero) y0 = std::min(y0, 0.0), y1 = std::max(y1, 0.0);
  double ly0 = ty(y0), ly1 = ty(y1);
  if (ly1 - ly0 < 1e-9)
    ly0 -= log_y ? 0.5 : std::max(1.0, std::fabs(ly0) * 0.1), ly1 += log_y ? 0.5 : std::max(1.0, std::fabs(ly1) * 0.1);
  const double pad = (ly1 - ly0) * 0.06;
  if (log_y) {
    bool bars = false;
    for (const Series& s : series_) bars = bars || s.kind == Kind::Bars;
    if (bars)
      ly0 = std::min(std::floor(ly0), ly0 - std::max(0.3, (ly1 - ly0) * 0.25));  // the smallest bar still shows
    else
      ly0 -= pad;
  } else if (!(spec_.y_include_zero && y0 == 0)) {
    ly0 -= pad;
  }
  ly1 += pad;
  auto sx = [&](double x) { return static_cast<float>(a.x + (x - x0) / (x1 - x0) * (b.x - a.x)); };
  auto sy = [&](double v) { return static_cast<float>(b.y - (ty(v) - ly0) / (ly1 - ly0) * (b.y - a.y)); };
  auto sy_t = [&](double tv) { return static_cast<float>(b.y - (tv - ly0) / (ly1 - ly0) * (b.y - a.y)); };

  dl->AddRectFilled(a, b, kBack);
  // y ticks
  std::vector<double> yt;
  if (log_y) {
    for (double e = std::ceil(ly0); e <= ly1; e += 1) yt.push_back(e);
    if (yt.size() < 3)
      for (double e = std::floor(ly0); e <= ly1; e += 1)
        for (double m : {2.0, 5.0})
          if (const double v = e + std::log10(m); v >= ly0 && v <= ly1) yt.push_back(v);
  } else {
    yt = nice_ticks(ly0, ly1, std::max(2, static_cast<int>((b.y - a.y) / (fs * 2.2f))), false);
  }
  for (double tv : yt) {
    const float y = sy_t(tv);
    dl->AddLine(ImVec2(a.x, y), ImVec2(b.x, y), kGrid);
    const std::string s = short_number(log_y ? std::pow(10.0, tv) : tv);
    const ImVec2 ts = text_size(fs, s);
    text(dl, fs, ImVec2(a.x - ts.x - 4, y - ts.y / 2), kDim, s);
  }
  // x ticks
  if (categorical) {
    const float slot = (b.x - a.x) / static_cast<float>(spec_.categories.size());
    for (size_t i = 0; i < spec_.categories.size(); ++i) {
      const ImVec2 ts = text_size(fs, spec_.categories[i]);
      const float cx = sx(static_cast<double>(i));
      if (ts.x < slot * 1.1f || i % 2 == 0) text(dl, fs, ImVec2(cx - ts.x / 2, b.y + 3), kDim, spec_.categories[i]);
    }
  } else {
    const int nt = std::max(2, static_cast<int>((b.x - a.x) / (fs * 5.5f)));
    for (double xv : nice_ticks(x0, x1, nt, spec_.integer_x)) {
      const float x = sx(xv);
      dl->AddLine(ImVec2(x, a.y), ImVec2(x, b.y), kGrid);
      const std::string s = short_number(xv);
      const ImVec2 ts = text_size(fs, s);
      text(dl, fs, ImVec2(std::clamp(x - ts.x / 2, a.x - 4, b.x - ts.x + 4), b.y + 3), kDim, s);
    }
  }
  if (!spec_.x_label.empty()) {
    const ImVec2 ts = text_size(fs, spec_.x_label);
    text(dl, fs, ImVec2((a.x + b.x - ts.x) / 2, b.y + fs + 5), kDim, spec_.x_label);
  }

  // series
  dl->PushClipRect(a, b, true);
  static Quads quads;
  static std::vector<ImVec2> pts;
  size_t bar_series = 0, bar_index = 0;
  for (const Series& s : series_) bar_series += s.kind == Kind::Bars;
  const float base_y = log_y ? b.y : sy(0);
  for (size_t si = 0; si < series_.size(); ++si) {
    const Series& s = series_[si];
    const bool bar = s.kind == Kind::Bars;
    const size_t slot_index = bar ? bar_index++ : 0;
    if (hidden >> (si & 31) & 1) continue;
    size_t i0, i1;
    index_range(s.y, x0, x1, i0, i1);
    if (categorical) i0 = 0, i1 = s.y.n;
    if (i1 <= i0) continue;
    if (!categorical && i1 - i0 > static_cast<size_t>(2 * width)) {
      const Envelope& e = envelope(static_cast<uint64_t>(id_) << 8 | si, s.y, x0, x1, width, i0, i1);
      float prev = std::numeric_limits<float>::quiet_NaN();
      for (int px = 0; px < width; ++px) {
        if (!e.has[px]) continue;
        const float ya = sy(e.lo[px]), yb = sy(e.hi[px]);
        float y_top = std::min(ya, yb), y_bot = std::max(ya, yb);
        if (bar)
          y_top = std::min(yb, base_y), y_bot = std::max(yb, base_y);
        else if (!std::isnan(prev))
          y_top = std::min(y_top, prev), y_bot = std::max(y_bot, prev);  // joins the previous column
        const float x = a.x + static_cast<float>(px);
        const float w = s.kind == Kind::Line ? std::max(1.0f, s.width) : 1.0f;
        quads.rect(ImVec2(x, y_top - w * 0.5f), ImVec2(x + 1, y_bot + w * 0.5f), s.color);
        prev = sy(e.last[px]);
      }
      quads.flush(dl);
      continue;
    }
    if (bar) {
      float bw, off;
      if (categorical) {
        const float slot = (b.x - a.x) / static_cast<float>(spec_.categories.size());
        bw = slot * 0.8f / static_cast<float>(std::max<size_t>(1, bar_series));
        off = -slot * 0.4f + bw * static_cast<float>(slot_index);
      } else {
        bw = std::max(1.0f, static_cast<float>(s.y.dx / (x1 - x0) * (b.x - a.x)) * 0.8f);
        off = -bw / 2;
      }
      for (size_t i = i0; i < i1; ++i) {
        const double v = s.y.at(i);
        if (!std::isfinite(v) || (log_y && v <= 0)) continue;
        const float x = sx(categorical ? static_cast<double>(i) : s.y.x(i)) + off;
        const ImU32 c = i < s.bar_colors.size() ? s.bar_colors[i] : s.color;
        quads.rect(ImVec2(x, std::min(base_y, sy(v))), ImVec2(x + bw - (bw > 3 ? 1 : 0), std::max(base_y, sy(v))), c);
      }
      quads.flush(dl);
      continue;
    }
    if (s.kind == Kind::Points) {
      const float pr = (i1 - i0) * 6 < static_cast<size_t>(width) ? 3.0f : 1.5f;  // sparse points stay visible
      for (size_t i = i0; i < i1; ++i) {
        const double v = s.y.at(i);
        if (!std::isfinite(v) || (log_y && v <= 0)) continue;
        const ImVec2 p(sx(s.y.x(i)), sy(v));
        quads.rect(ImVec2(p.x - pr, p.y - pr), ImVec2(p.x + pr, p.y + pr), s.color);
      }
      quads.flush(dl);
      continue;
    }
    pts.clear();
    for (size_t i = i0; i < i1; ++i) {
      const double v = s.y.at(i);
      if (!std::isfinite(v) || (log_y && v <= 0)) continue;
      pts.push_back(ImVec2(sx(s.y.x(i)), sy(v)));
    }
    if (pts.size() == 1)
      dl->AddCircleFilled(pts[0], 2.5f, s.color);
    else
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), s.color, 0, s.width);
  }
  for (const Line& h : hlines_) {
    if (log_y && h.v <= 0) continue;
    const float y = sy(h.v);
    for (float x = a.x; x < b.x; x += 8) dl->AddLine(ImVec2(x, y), ImVec2(std::min(b.x, x + 5), y), h.color, 1.2f);
    if (!h.label.empty()) text(dl, fs, ImVec2(b.x - text_size(fs, h.label).x - 4, y - fs - 1), h.color, h.label);
  }
  for (const Line& v : vlines_) {
    const float x = sx(v.v);
    dl->AddLine(ImVec2(x, a.y), ImVec2(x, b.y), v.color, 1.5f);
    if (!v.label.empty()) text(dl, fs, ImVec2(x + 3, a.y + 2), v.color, v.label);
  }
  dl->PopClipRect();
  dl->AddRect(a, b, kFrame);

  // legend: one row after the title (inside the plot's top left when there is no title)
  if (spec_.legend && !series_.empty() && !(series_.size() == 1 && series_[0].label.empty())) {
    const bool in_title = !spec_.title.empty() || !spec_.y_label.empty();
    float x = in_title ? legend_x : a.x + 6;
    const float y = in_title ? min.y + (ImGui::GetFontSize() * 0.9f - fs) : a.y + 3;
    if (!in_title) {
      float w = 0;
      for (const Series& s : series_) w += fs * 1.1f + text_size(fs, s.label).x + 8;
      dl->AddRectFilled(ImVec2(x - 3, y - 1), ImVec2(x + w, y + fs + 1), IM_COL32(16, 18, 22, 200), 3);
    }
    for (size_t si = 0; si < series_.size(); ++si) {
      const bool off = hidden >> (si & 31) & 1;
      const float tw = text_size(fs, series_[si].label).x;
      dl->AddRectFilled(ImVec2(x, y + fs * 0.2f), ImVec2(x + fs * 0.7f, y + fs * 0.9f), off ? kDim : series_[si].color,
                        2);
      text(dl, fs, ImVec2(x + fs * 0.9f, y), off ? kDim : kText, series_[si].label);
      if (legend_boxes) legend_boxes->push_back(ImVec4(x, y, x + fs * 0.9f + tw, y + fs + 2));
      x += fs * 1.1f + tw + 8;
    }
  }
  // remember the plot area for hover mapping (last draw)
  if (legend_boxes) legend_boxes->push_back(ImVec4(a.x, a.y, b.x, b.y));
}

void Plot::render(ImDrawList* dl, ImVec2 min, ImVec2 max, bool use_view) const {
  double x0, x1;
  x_extent(x0, x1);
  uint32_t hidden = 0;
  if (use_view) {
    auto it = views().find(id_);
    if (it != views().end()) {
      hidden = it->second.hidden;
      if (it->second.zoomed) x0 = it->second.x0, x1 = it->second.x1;
    }
  }
  draw(dl, min, max, x0, x1, hidden, nullptr);
}

Result Plot::show(ImVec2 size) {
  Result r;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0) size.x = std::max(60.0f, avail.x + size.x);
  if (size.y <= 0) size.y = std::max(60.0f, avail.y + size.y);
  const ImVec2 min = ImGui::GetCursorScreenPos(), max(min.x + size.x, min.y + size.y);
  ImGui::PushID(static_cast<int>(id_));
  ImGui::InvisibleButton("##plot", size, ImGuiButtonFlags_MouseButtonLeft);
  ImGui::PopID();
  const bool hovered = ImGui::IsItemHovered();
  const bool active = ImGui::IsItemActive();
  ViewState& vs = views()[id_];
  double fx0, fx1;
  x_extent(fx0, fx1);
  if (!vs.zoomed) vs.x0 = fx0, vs.x1 = fx1;
  std::vector<ImVec4> boxes;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  draw(dl, min, max, vs.x0, vs.x1, vs.hidden, &boxes);
  const ImVec4 area = boxes.empty() ? ImVec4(min.x, min.y, max.x, max.y) : boxes.back();
  if (!boxes.empty()) boxes.pop_back();
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 m = io.MousePos;
  const bool categorical = !spec_.categories.empty();
  auto data_x = [&](float px) {
    return vs.x0 + (static_cast<double>(px) - area.x) / std::max(1.0f, area.z - area.x) * (vs.x1 - vs.x0);
  };
  if (!hovered) return r;
  r.hovered = true;
  r.x = data_x(m.x);
  // legend clicks toggle a series
  bool on_legend = false;
  for (size_t i = 0; i < boxes.size(); ++i)
    if (m.x >= boxes[i].x && m.x <= boxes[i].z && m.y >= boxes[i].y && m.y <= boxes[i].w) {
      on_legend = true;
      if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 16)
        vs.hidden ^= 1u << (i & 31);
    }
  if (spec_.interactive_x && !categorical) {
    const double span = vs.x1 - vs.x0;
    if (io.MouseWheel != 0) {
      const double k = std::pow(0.8, io.MouseWheel), cx = r.x;
      double n0 = cx - (cx - vs.x0) * k, n1 = cx + (vs.x1 - cx) * k;
      if (n1 - n0 >= (fx1 - fx0) * 0.999)
        n0 = fx0, n1 = fx1;
      else if (n1 - n0 < 2)
        n0 = cx - 1, n1 = cx + 1;
      vs.x0 = n0, vs.x1 = n1, vs.zoomed = !(n0 == fx0 && n1 == fx1);
    }
    if (active && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 3)) {
      const double dx = static_cast<double>(io.MouseDelta.x) / std::max(1.0f, area.z - area.x) * span;
      vs.x0 -= dx, vs.x1 -= dx, vs.zoomed = true;
    }
    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) vs.zoomed = false;
  }
  // nearest point of the first visible series, and the read-out
  const Series* first = nullptr;
  for (size_t i = 0; i < series_.size() && !first; ++i)
    if (!(vs.hidden >> (i & 31) & 1) && series_[i].y.n > 0) first = &series_[i];
  if (first) {
    const double fi = categorical ? std::round(r.x) : std::round((r.x - first->y.x0) / first->y.dx);
    r.index = static_cast<int64_t>(std::clamp(fi, 0.0, static_cast<double>(first->y.n - 1)));
  }
  if (m.x >= area.x && m.x <= area.z && m.y >= area.y && m.y <= area.w && !on_legend) {
    dl->AddLine(ImVec2(m.x, area.y), ImVec2(m.x, area.w), IM_COL32(255, 255, 255, 70));
    ImGui::BeginTooltip();
    if (categorical && r.index >= 0 && r.index < static_cast<int64_t>(spec_.categories.size()))
      ImGui::TextUnformatted(spec_.categories[static_cast<size_t>(r.index)].c_str());
    else
      ImGui::Text("%s %s", spec_.x_label.empty() ? "x" : spec_.x_label.c_str(), short_number(r.x).c_str());
    for (size_t i = 0; i < series_.size(); ++i) {
      const Series& s = series_[i];
      if ((vs.hidden >> (i & 31) & 1) || s.y.n == 0) continue;
      const double fi = categorical ? std::round(r.x) : std::round((r.x - s.y.x0) / s.y.dx);
      if (fi < 0 || fi >= static_cast<double>(s.y.n)) continue;
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(s.color), "%s: %s", s.label.c_str(),
                         short_number(s.y.at(static_cast<size_t>(fi))).c_str());
    }
    if (!categorical && spec_.interactive_x)
      ImGui::TextDisabled("click: go there; wheel: zoom; drag: pan; double-click: reset");
    ImGui::EndTooltip();
    r.clicked = ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 16;
  }
  return r;
}

}  // namespace weecbs::viewer::plot
