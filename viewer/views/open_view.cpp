#include "views/open_view.hpp"

#include "model/breakpoints.hpp"
#include "model/file_names.hpp"
#include "model/job.hpp"
#include "views/probe.hpp"
#include "views/widgets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace weecbs::viewer {

void draw_solver_options(SolverOptions& o) {
  int hl = static_cast<int>(o.high_level);
  if (ImGui::Combo("high level", &hl, "CBS\0ECBS\0EECBS\0PP (prioritized)\0"))
    o.high_level = static_cast<HighLevel>(hl);
  int ll = static_cast<int>(o.policy.kind);
  if (ImGui::Combo("low level", &ll, "focal: FOCAL by c\0wf: FOCAL by g + w_h (h + r c)\0wo: OPEN by g + w_h h\0"))
    o.policy.kind = static_cast<LowLevelKind>(ll);
  Policy& p = o.policy;
  double w = p.w_so;
  if (o.high_level == HighLevel::CBS) ImGui::BeginDisabled();
  if (ImGui::InputDouble("w_so", &w, 0.05, 0.5, "%.3f")) p.w_so = std::max(1.0, w);
  if (o.high_level == HighLevel::CBS) {
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("CBS runs with w_so = 1");
  }
  double wh = p.w_h;
  if (ImGui::InputDouble("w_h", &wh, 0.1, 1.0, "%.3f")) p.w_h = std::max(1.0, wh);
  if (p.kind == LowLevelKind::WF) {
    bool inf = std::isinf(p.r);
    if (ImGui::Checkbox("r = inf", &inf)) p.r = inf ? std::numeric_limits<double>::infinity() : 1.0;
    if (!inf) {
      ImGui::SameLine();
      double r = p.r;
      ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
      if (ImGui::InputDouble("r", &r, 0.5, 2.0, "%.3f")) p.r = std::max(0.0, r);
    }
  }
  if (p.kind == LowLevelKind::WO) {
    int lb = static_cast<int>(p.lb);
    if (ImGui::Combo("LB", &lb, "naive: F_best / w_h\0improved\0")) p.lb = static_cast<LBMode>(lb);
  }
  ImGui::Checkbox("target conflicts in c", &o.target_conflicts);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("count agents passing a goal after its agent arrived (the paper's original code)");
  ImGui::Checkbox("prioritize", &o.prioritize);
  ImGui::SameLine();
  ImGui::Checkbox("bypass", &o.bypass);
  ImGui::SameLine();
  ImGui::Checkbox("target", &o.target_reasoning);
  ImGui::SameLine();
  ImGui::Checkbox("corridor", &o.corridor_reasoning);
  int rect = o.rectangle_reasoning ? 1 + static_cast<int>(o.rectangle_kind) : 0;
  if (ImGui::Combo("rectangle", &rect, "off\0start-goal (SG)\0path stretches (RM)\0")) {
    o.rectangle_reasoning = rect > 0;
    if (rect > 0) o.rectangle_kind = static_cast<RectangleKind>(rect - 1);
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("barrier constraints for two agents crossing a rectangle on time");
  int h = static_cast<int>(o.heuristic);
  if (ImGui::Combo("CT heuristic h", &h,
                   "zero\0CG (cardinal conflict graph)\0DG (dependency graph)\0WDG (weighted DG)\0"))
    o.heuristic = static_cast<HeuristicKind>(h);
  double t = o.time_limit;
  if (ImGui::InputDouble("time limit (s)", &t, 1, 10, "%.1f")) o.time_limit = std::max(0.01, t);
  long long nl = o.node_limit;
  if (ImGui::InputScalar("CT node limit", ImGuiDataType_S64, &nl)) o.node_limit = nl < 1 ? -1 : nl;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("-1: none");
}

OpenActions draw_open_view(SolveForm& form, const std::vector<BundledInstance>& bundled, const RecentFiles& recent,
                           const Job* job, const Run* active, bool native_files) {
  OpenActions a;
  if (job) {
    const JobProgress p = job->progress();
    section(job->title().c_str());
    ImGui::Text("%s  %.1f s", p.phase.c_str(), p.elapsed);
    if (p.stats.hl_generated > 0 || p.stats.ll_calls > 0) {
      ImGui::Text("CT expanded %lld  generated %lld  LB %lld", static_cast<long long>(p.stats.hl_expanded),
                  static_cast<long long>(p.stats.hl_generated), static_cast<long long>(p.stats.lb));
      ImGui::Text("LL calls %lld  expanded %lld  pops recorded %lld", static_cast<long long>(p.stats.ll_calls),
                  static_cast<long long>(p.stats.ll_expanded), static_cast<long long>(p.pops));
    }
    const float frac =
        static_cast<float>(p.fraction >= 0 ? p.fraction : std::fmod(p.elapsed, 2.0) / 2.0);  // else a sweep
    ImGui::ProgressBar(frac, ImVec2(-1, 4), "");
    if (const BreakHit* hit = job->pause_hit()) {
      ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "paused at a breakpoint: %s", hit->why.c_str());
      if (ImGui::Button("Continue")) a.resume = true;
      ImGui::SameLine();
    }
    if (ImGui::Button("Cancel")) a.cancel = true;
    probe("cancel");
  }

  if (native_files) {
    section("open a file");
    ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 4);
    const bool enter = ImGui::InputTextWithHint("##path", "trace .json, instance .scen (or its .map)", form.path,
                                                sizeof form.path, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Open") || enter) && form.path[0]) a.open_path = form.path;
    ImGui::TextDisabled("or drop files on the window");
  } else {
    ImGui::TextDisabled("Open a trace or a map + scen with the page's button, or drop files here.");
  }

  section("bundled instances");
  for (size_t i = 0; i < bundled.size(); ++i) {
    const BundledInstance& b = bundled[i];
    ImGui::PushID(static_cast<int>(i));
    ImGui::TextUnformatted(b.name.c_str());
    if (!b.description.empty() && ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30);
      ImGui::TextUnformatted(b.description.c_str());
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
    if (b.presets.empty()) {
      ImGui::SameLine();
      if (ImGui::SmallButton("open")) a.bundled = static_cast<int>(i);
      if (i == 0) probe("bundled_first");
    }
    for (size_t p = 0; p < b.presets.size(); ++p) {
      same_line_if_fits(button_width(b.presets[p].label.c_str()));
      if (ImGui::SmallButton(b.presets[p].label.c_str()))
        a.bundled = static_cast<int>(i), a.preset = static_cast<int>(p);
      if (i == 0 && p == 0) probe("bundled_first");
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s%s%s", b.presets[p].flags.c_str(), b.presets[p].error.empty() ? "" : "\n",
                          b.presets[p].error.c_str());
    }
    ImGui::PopID();
  }

  if (!recent.items.empty()) {
    section("recent");
    for (const std::string& r : recent.items) {
      if (ImGui::Selectable(base_of(r).c_str())) a.open_path = r;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", r.c_str());
    }
  }

  section("solve");
  const bool have_files = !form.scen_path.empty();
  const bool have_run = active && active->data;
  if (!have_files && !have_run) {
    ImGui::TextDisabled("open a .scen (or a bundled instance) to solve it here");
    return a;
  }
  if (have_files && have_run) {
    int src = form.use_run ? 1 : 0;
    ImGui::RadioButton(base_of(form.scen_path).c_str(), &src, 0);
    ImGui::SameLine();
    ImGui::RadioButton("the open run's instance", &src, 1);
    form.use_run = src == 1;
  } else {
    form.use_run = !have_files;
    ImGui::Text("%s", form.use_run ? "the open run's instance" : base_of(form.scen_path).c_str());
  }
  if (!form.use_run) {
    ImGui::TextDisabled("map %s, %d agents in the scen", base_of(form.map_path).c_str(), form.rows);
    if (!form.description.empty()) ImGui::TextWrapped("%s", form.description.c_str());
    for (size_t p = 0; p < form.presets.size(); ++p) {
      if (p) same_line_if_fits(button_width(form.presets[p].label.c_str()));
      ImGui::PushID(static_cast<int>(p) + 1000);
      if (ImGui::SmallButton(form.presets[p].label.c_str())) a.form_preset = static_cast<int>(p);
      ImGui::PopID();
    }
  }
  const int max_k = form.use_run ? active->data->agents() : std::max(1, form.rows);
  form.agents = std::clamp(form.agents, 1, max_k);
  ImGui::SliderInt("agents k", &form.agents, 1, max_k, "%d", ImGuiSliderFlags_AlwaysClamp);
  draw_solver_options(form.options);
  long long tp = form.trace_pops;
  if (ImGui::InputScalar("pops per search", ImGuiDataType_S64, &tp)) form.trace_pops = std::max(-1LL, tp);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("low-level pops recorded per search (-1: all, 0: none)");
  const bool busy = job != nullptr;
  if (busy) ImGui::BeginDisabled();
  if (ImGui::Button("Solve", ImVec2(ImGui::GetFontSize() * 6, 0))) a.solve = true;
  probe("solve");
  if (busy) ImGui::EndDisabled();
  return a;
}

}  // namespace weecbs::viewer
