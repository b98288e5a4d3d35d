#include "views/breakpoint_view.hpp"

#include "model/describe.hpp"
#include "views/probe.hpp"
#include "views/widgets.hpp"

#include <algorithm>
#include <cstdio>

namespace weecbs::viewer {

const std::vector<BreakHit>& break_hits(BreakUi& ui, const Run& run) {
  if (ui.hits_for != run.serial || ui.hits_version != ui.version) {
    ui.hits = find_hits(run, ui.list);
    ui.hits_for = run.serial;
    ui.hits_version = ui.version;
    ui.last_hit = -1;
  }
  return ui.hits;
}

bool step_break(BreakUi& ui, Run& run, int dir) {
  const auto& hits = break_hits(ui, run);
  const int i = next_hit(run, hits, dir);
  if (i < 0) return false;
  go_to_hit(run, hits[i]);
  ui.last_hit = i;
  return true;
}

namespace {

void edit_draft(Breakpoint& b, int agents) {
  int kind = static_cast<int>(b.kind);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 13);
  ImGui::Combo("##kind", &kind,
               "an agent gets constrained\0a search exceeds N pops\0a split on a conflict type\0the chosen node's cost "
               "rises\0the LB rises\0"
               "a node is chosen from a queue\0");
  b.kind = static_cast<BreakKind>(kind);
  ImGui::SameLine();
  switch (b.kind) {
    case BreakKind::AgentConstrained:
      ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
      ImGui::InputInt("agent", &b.agent);
      b.agent = std::clamp(b.agent, 0, std::max(0, agents - 1));
      break;
    case BreakKind::SearchOver: {
      ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
      long long n = b.pops;
      if (ImGui::InputScalar("pops", ImGuiDataType_S64, &n)) b.pops = std::max(0LL, n);
      break;
    }
    case BreakKind::ConflictSplit: {
      int t = static_cast<int>(b.conflict);
      ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
      ImGui::Combo("type", &t, "vertex\0edge\0target\0corridor\0rectangle\0");
      b.conflict = static_cast<ConflictType>(t);
      ImGui::SameLine();
      int c = b.cardinality + 1;
      ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
      ImGui::Combo("cardinality", &c, "any\0cardinal\0semi\0non\0");
      b.cardinality = c - 1;
      break;
    }
    case BreakKind::ChosenFrom: {
      int q = std::max(0, static_cast<int>(b.queue) - 1);
      ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
      ImGui::Combo("queue", &q, "CLEANUP\0OPEN\0FOCAL\0");
      b.queue = static_cast<Queue>(q + 1);
      break;
    }
    default: ImGui::TextDisabled("(no parameter)"); break;
  }
}

}  // namespace

BreakActions draw_breakpoint_view(BreakUi& ui, Run* run, const BreakHit* paused, bool can_solve) {
  BreakActions a;
  const int agents = run && run->data ? run->data->agents() : 1;
  edit_draft(ui.draft, agents);
  ImGui::SameLine();
  if (ImGui::Button("Add##bp")) {
    ui.list.push_back(ui.draft);
    ++ui.version;
  }
  probe("break_add");
  int remove = -1;
  for (size_t i = 0; i < ui.list.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::Checkbox("##on", &ui.list[i].enabled)) ++ui.version;
    ImGui::SameLine();
    ImGui::TextUnformatted(describe(ui.list[i]).c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) remove = static_cast<int>(i);
    ImGui::PopID();
  }
  if (remove >= 0) ui.list.erase(ui.list.begin() + remove), ++ui.version;
  if (ui.list.empty()) ImGui::TextDisabled("no breakpoints yet: pick a condition and Add");

  section("replay the open run");
  if (run) {
    const auto& hits = break_hits(ui, *run);
    if (ImGui::Button("< previous hit")) step_break(ui, *run, -1);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("B");
    ImGui::SameLine();
    if (ImGui::Button("next hit >")) step_break(ui, *run, +1);
    probe("break_next");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("b: from the cursor on (CT node, search, pop)");
    ImGui::SameLine();
    ImGui::Text("%zu hits in %s", hits.size(), run->label.c_str());
    const float h = std::max(ImGui::GetTextLineHeightWithSpacing() * 3,
                             ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing() * 3.2f);
    if (ImGui::BeginChild("##hits", ImVec2(0, h), true)) {
      ImGuiListClipper clip;
      clip.Begin(static_cast<int>(hits.size()));
      while (clip.Step())
        for (int i = clip.DisplayStart; i < clip.DisplayEnd; ++i) {
          char label[240];
          std::snprintf(label, sizeof label, "%s##hit%d", hits[i].why.c_str(), i);
          if (ImGui::Selectable(label, i == ui.last_hit)) go_to_hit(*run, hits[i]), ui.last_hit = i;
        }
    }
    ImGui::EndChild();
  } else {
    ImGui::TextDisabled("open a run to replay it to its breakpoints");
  }

  section("solve until a breakpoint");
  if (paused) {
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "paused: %s", paused->why.c_str());
    if (ImGui::Button("Continue")) a.resume = true;
    probe("break_continue");
    ImGui::SameLine();
    if (ImGui::Button("Cancel##bpjob")) a.cancel = true;
  } else {
    const bool ok = can_solve && !ui.list.empty();
    if (!ok) ImGui::BeginDisabled();
    if (ImGui::Button("Run until a breakpoint")) a.run_until = true;
    if (!ok) ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("solves with the Open and solve form's settings and pauses at each hit");
  }
  return a;
}

}  // namespace weecbs::viewer
