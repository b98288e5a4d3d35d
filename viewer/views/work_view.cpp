#include "views/work_view.hpp"

#include "views/palette.hpp"
#include "views/plot.hpp"
#include "views/probe.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <span>
#include <vector>

namespace weecbs::viewer {

namespace {

// One of the work plots: x is either the CT expansion (chosen order) or the low-level search
// (order run); the cursor's place is marked on it and a click selects there.
struct WorkPlot {
  const char* id;
  const char* title;
  bool by_search;  // x = search (order run), else expansion (chosen order)
  plot::Scale y_scale = plot::Scale::Linear;
  bool y_include_zero = true;
  const char* probe_name = nullptr;
};

void work_plot(Run& run, const WorkPlot& wp, ImVec2 cell, const std::function<void(plot::Plot&)>& series) {
  plot::Spec s;
  s.title = wp.title;
  s.x_label = wp.by_search ? "search (order run)" : "expansion (chosen order)";
  s.y_scale = wp.y_scale;
  s.y_include_zero = wp.y_include_zero;
  plot::Plot p(wp.id, s);
  series(p);
  const TraceData& d = *run.data;
  if (wp.by_search) {
    if (run.cursor.search >= 0) p.vline(run.cursor.search, colors::kSelected);
    const plot::Result r = p.show(cell);
    if (r.clicked && !d.searches.empty())
      select_search(
          run, static_cast<int>(std::clamp<double>(std::round(r.x), 0, static_cast<double>(d.searches.size() - 1))),
          -1);
  } else {
    const int pos = run.valid_node(run.cursor.node) ? run.sequence_pos[run.cursor.node] : -1;
    if (pos >= 0) p.vline(pos, colors::kSelected);
    const plot::Result r = p.show(cell);
    if (r.clicked && !run.sequence.empty()) {
      const int e =
          static_cast<int>(std::clamp<double>(std::round(r.x), 0, static_cast<double>(run.sequence.size() - 1)));
      select_node(run, run.sequence[e]);
    }
  }
  if (wp.probe_name) probe(wp.probe_name);
}

// A row of two work plots side by side.
void plot_row(Run& run, ImVec2 cell, const WorkPlot& left, const std::function<void(plot::Plot&)>& left_series,
              const WorkPlot& right, const std::function<void(plot::Plot&)>& right_series) {
  work_plot(run, left, cell, left_series);
  ImGui::SameLine();
  work_plot(run, right, cell, right_series);
}

}  // namespace

// --r adaptive's restart (the high level left FOCAL, or the CT reached 10 expansions per agent; a new root planned at r = inf, w_h = 1)
constexpr ImU32 kRestartColor = IM_COL32(255, 110, 200, 255);

void draw_work_view(Run& run) {
  if (!run.data) return;
  const TraceData& d = *run.data;
  const WorkSeries& w = run.work_series();
  const Stats& st = d.result.stats;
  const double calls = static_cast<double>(std::max<int64_t>(1, st.ll_calls));
  ImGui::Text(
      "LL pops %s in %lld calls (%s per call; root planning %s = %.0f%%), CT expanded %lld, generated %lld (%lld "
      "bypasses)",
      plot::short_number(static_cast<double>(st.ll_expanded)).c_str(), static_cast<long long>(st.ll_calls),
      plot::short_number(static_cast<double>(st.ll_expanded) / calls).c_str(),
      plot::short_number(static_cast<double>(w.root_pops)).c_str(),
      w.total_pops > 0 ? 100.0 * static_cast<double>(w.root_pops) / static_cast<double>(w.total_pops) : 0.0,
      static_cast<long long>(st.hl_expanded), static_cast<long long>(st.hl_generated),
      static_cast<long long>(st.bypasses));
  if (w.max_pops_search >= 0) {
    ImGui::SameLine();
    char buf[64];
    std::snprintf(buf, sizeof buf, "largest call: #%d (%s pops)", w.max_pops_search,
                  plot::short_number(static_cast<double>(w.max_pops)).c_str());
    if (ImGui::SmallButton(buf)) select_search(run, w.max_pops_search, -1);
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float sp = ImGui::GetStyle().ItemSpacing.x;
  // --r adaptive: a third row plots the r of each call beside its pops and the CT expansions so far
  const bool adaptive = d.params.solver.policy.r_adaptive && !w.r_per_call.empty();
  const float rows = adaptive ? 3.0f : 2.0f;
  const ImVec2 cell((avail.x - sp) / 2,
                    std::max(80.0f, (avail.y - (rows - 1) * ImGui::GetStyle().ItemSpacing.y) / rows));
  using plot::Plot;
  using plot::Scale;
  auto series = [](const std::vector<float>& v) { return plot::col(std::span<const float>(v)); };
  plot_row(
      run, cell,
      {.id = "##cum",
       .title = "cumulative LL pops over CT expansions",
       .by_search = false,
       .probe_name = "work_cum_plot"},
      [&](Plot& p) { p.line("LL pops so far", series(w.cum_pops), IM_COL32(120, 170, 255, 255), 2); },
      {.id = "##percall", .title = "LL pops per low-level call", .by_search = true, .y_scale = Scale::Log},
      [&](Plot& p) { p.points("pops", series(w.pops_per_call), IM_COL32(255, 160, 80, 255)); });
  plot_row(
      run, cell,
      {.id = "##sizes_end", .title = "OPEN / FOCAL at each call's end", .by_search = true, .y_scale = Scale::Log},
      [&](Plot& p) {
        p.points("OPEN", series(w.open_end), IM_COL32(52, 152, 219, 255));
        p.points("FOCAL", series(w.focal_end), IM_COL32(46, 204, 113, 255));
      },
      {.id = "##costlb", .title = "cost and LB over expansions", .by_search = false, .y_include_zero = false},
      [&](Plot& p) {
        p.line("cost", series(w.cost), colors::kSolution);
        p.line("f = LB + h", series(w.f), IM_COL32(170, 120, 255, 255));
        p.line("LB", series(w.lb), IM_COL32(80, 200, 220, 255), 2);
        if (st.lb > 0)
          p.hline(d.params.solver.policy.w_so * static_cast<double>(st.lb), IM_COL32(240, 120, 120, 255),
                  "w_so x final LB");
        if (w.restart_choice >= 0) p.vline(w.restart_choice, kRestartColor, "restart");
      });
  if (!adaptive) return;
  plot_row(
      run, cell,
      {.id = "##r_per_call",
       .title = "r and w_h of each low-level call (--r adaptive; r = inf at 64)",
       .by_search = true,
       .y_scale = Scale::Log,
       .probe_name = "work_r_plot"},
      [&](Plot& p) {
        p.points("r", series(w.r_per_call), IM_COL32(240, 200, 60, 255));
        p.points("w_h", series(w.wh_per_call), IM_COL32(120, 200, 255, 255));
        if (w.restart_call >= 0) p.vline(w.restart_call, kRestartColor, "restart: r = inf, w_h = 1");
      },
      {.id = "##ct_per_call", .title = "CT expansions before each low-level call", .by_search = true},
      [&](Plot& p) { p.line("CT expansions", series(w.ct_per_call), IM_COL32(170, 120, 255, 255), 2); });
}

}  // namespace weecbs::viewer
