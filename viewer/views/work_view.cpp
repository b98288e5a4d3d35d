#include "views/work_view.hpp"

#include "views/palette.hpp"
#include "views/plot.hpp"
#include "views/probe.hpp"

#include <algorithm>
#include <cmath>

namespace weecbs::viewer {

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
  const int pos = run.valid_node(run.cursor.node) ? run.sequence_pos[run.cursor.node] : -1;
  auto pick_choice = [&](const plot::Result& r) {
    if (!r.clicked || run.sequence.empty()) return;
    const int e =
        static_cast<int>(std::clamp<double>(std::round(r.x), 0, static_cast<double>(run.sequence.size() - 1)));
    select_node(run, run.sequence[e]);
  };
  auto pick_search = [&](const plot::Result& r) {
    if (!r.clicked || d.searches.empty()) return;
    select_search(
        run, static_cast<int>(std::clamp<double>(std::round(r.x), 0, static_cast<double>(d.searches.size() - 1))), -1);
  };
  {
    plot::Spec s;
    s.title = "cumulative LL pops over CT expansions";
    s.x_label = "expansion (chosen order)";
    plot::Plot p("##cum", s);
    p.line("LL pops so far", plot::col(std::span<const float>(w.cum_pops)), IM_COL32(120, 170, 255, 255), 2);
    if (pos >= 0) p.vline(pos, colors::kSelected);
    pick_choice(p.show(cell));
    probe("work_cum_plot");
  }
  ImGui::SameLine();
  {
    plot::Spec s;
    s.title = "LL pops per low-level call";
    s.x_label = "search (order run)";
    s.y_scale = plot::Scale::Log;
    plot::Plot p("##percall", s);
    p.points("pops", plot::col(std::span<const float>(w.pops_per_call)), IM_COL32(255, 160, 80, 255));
    if (run.cursor.search >= 0) p.vline(run.cursor.search, colors::kSelected);
    pick_search(p.show(cell));
  }
  {
    plot::Spec s;
    s.title = "OPEN / FOCAL at each call's end";
    s.x_label = "search (order run)";
    s.y_scale = plot::Scale::Log;
    plot::Plot p("##sizes_end", s);
    p.points("OPEN", plot::col(std::span<const float>(w.open_end)), IM_COL32(52, 152, 219, 255));
    p.points("FOCAL", plot::col(std::span<const float>(w.focal_end)), IM_COL32(46, 204, 113, 255));
    if (run.cursor.search >= 0) p.vline(run.cursor.search, colors::kSelected);
    pick_search(p.show(cell));
  }
  ImGui::SameLine();
  {
    plot::Spec s;
    s.title = "cost and LB over expansions";
    s.x_label = "expansion (chosen order)";
    s.y_include_zero = false;
    plot::Plot p("##costlb", s);
    p.line("cost", plot::col(std::span<const float>(w.cost)), colors::kSolution);
    p.line("f = LB + h", plot::col(std::span<const float>(w.f)), IM_COL32(170, 120, 255, 255));
    p.line("LB", plot::col(std::span<const float>(w.lb)), IM_COL32(80, 200, 220, 255), 2);
    if (st.lb > 0)
      p.hline(d.params.solver.policy.w_so * static_cast<double>(st.lb), IM_COL32(240, 120, 120, 255),
              "w_so x final LB");
    if (pos >= 0) p.vline(pos, colors::kSelected);
    pick_choice(p.show(cell));
  }
  if (!adaptive) return;
  {
    plot::Spec s;
    s.title = "r of each low-level call (--r adaptive; inf at 64)";
    s.x_label = "search (order run)";
    s.y_scale = plot::Scale::Log;
    plot::Plot p("##r_per_call", s);
    p.points("r", plot::col(std::span<const float>(w.r_per_call)), IM_COL32(240, 200, 60, 255));
    if (run.cursor.search >= 0) p.vline(run.cursor.search, colors::kSelected);
    pick_search(p.show(cell));
    probe("work_r_plot");
  }
  ImGui::SameLine();
  {
    plot::Spec s;
    s.title = "CT expansions before each low-level call";
    s.x_label = "search (order run)";
    plot::Plot p("##ct_per_call", s);
    p.line("CT expansions", plot::col(std::span<const float>(w.ct_per_call)), IM_COL32(170, 120, 255, 255), 2);
    if (run.cursor.search >= 0) p.vline(run.cursor.search, colors::kSelected);
    pick_search(p.show(cell));
  }
}

}  // namespace weecbs::viewer
