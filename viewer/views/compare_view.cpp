#include "views/compare_view.hpp"

#include "model/describe.hpp"
#include "views/palette.hpp"
#include "views/plot.hpp"
#include "views/probe.hpp"
#include "views/widgets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace weecbs::viewer {
namespace {

constexpr ImU32 kShared = IM_COL32(150, 160, 185, 255);
constexpr ImU32 kOnlyA = IM_COL32(230, 126, 34, 255);
constexpr ImU32 kOnlyB = IM_COL32(170, 100, 230, 255);
constexpr ImU32 kDiverge = IM_COL32(240, 60, 60, 255);

ImU32 side_color(Side s) { return s == Side::Both ? kShared : s == Side::OnlyA ? kOnlyA : kOnlyB; }

void summary_table(const Comparison& c) {
  if (!ImGui::BeginTable("##cmp", 3,
                         ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_RowBg))
    return;
  ImGui::TableSetupColumn("");
  ImGui::TableSetupColumn("A");
  ImGui::TableSetupColumn("B");
  ImGui::TableHeadersRow();
  auto row = [](const char* k, int64_t a, int64_t b, const char* tip) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextDisabled("%s", k);
    if (tip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(plot::short_number(static_cast<double>(a)).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(plot::short_number(static_cast<double>(b)).c_str());
  };
  row("CT nodes", c.sa.nodes, c.sb.nodes, nullptr);
  row("  shared", c.sa.shared, c.sb.shared, "nodes with a match in the other run (same branch constraints)");
  row("  only here", c.sa.only, c.sb.only, nullptr);
  row("expansions", c.sa.expansions, c.sb.expansions, nullptr);
  row("LL calls", c.sa.calls, c.sb.calls, nullptr);
  row("LL pops", c.sa.pops, c.sb.pops, nullptr);
  row("  at the root", c.sa.root_pops, c.sb.root_pops, "planning every agent once");
  row("  in shared nodes", c.sa.shared_pops, c.sb.shared_pops, "the root included");
  row("  in own nodes", c.sa.only_pops, c.sb.only_pops, nullptr);
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextDisabled("pops per call");
  ImGui::TableNextColumn();
  ImGui::Text("%.0f", c.sa.calls ? static_cast<double>(c.sa.pops) / static_cast<double>(c.sa.calls) : 0.0);
  ImGui::TableNextColumn();
  ImGui::Text("%.0f", c.sb.calls ? static_cast<double>(c.sb.pops) / static_cast<double>(c.sb.calls) : 0.0);
  ImGui::EndTable();
}

void select_merged(CompareUi& ui, int m) {
  Comparison& c = ui.cmp;
  Run* A = const_cast<Run*>(c.a);
  Run* B = const_cast<Run*>(c.b);
  const int x = c.m_a[m], y = c.m_b[m];
  if (x >= 0) select_node(*A, x);
  if (y >= 0) select_node(*B, y);
  if (x < 0 && y >= 0) {
    const int cx = counterpart(c, false, y);
    if (cx >= 0) select_node(*A, cx);
  }
  if (y < 0 && x >= 0) {
    const int cy = counterpart(c, true, x);
    if (cy >= 0) select_node(*B, cy);
  }
  ui.last_a = A->cursor.node, ui.last_b = B->cursor.node;
}

void draw_merged(CompareUi& ui) {
  Comparison& c = ui.cmp;
  const TreeLayout& L = c.layout;
  CanvasFrame f = canvas("##merged", ui.pz);
  probe("compare_canvas");
  const ImVec2 o = f.min;
  if (ui.fit_request) {
    fit(ui.pz, f.size(), -0.5f, -0.5f, L.max_x + 0.5f, static_cast<float>(L.max_depth) + 0.5f, false, 16, 60, 56);
    ui.fit_request = false;
  }
  const PanZoom& pz = ui.pz;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(f.min, f.max, true);
  const float r = std::clamp(std::min(pz.sx * 0.36f, pz.sy * 0.28f), 1.0f, 11.0f);
  const float wx0 = pz.world_x(o, f.min.x - r), wx1 = pz.world_x(o, f.max.x + r), widen = (wx1 - wx0) * 0.5f;
  const int d0 = std::max(0, static_cast<int>(std::floor(pz.world_y(o, f.min.y - r))));
  const int d1 = std::min(static_cast<int>(L.rows.size()) - 1, static_cast<int>(std::ceil(pz.world_y(o, f.max.y + r))));
  const int row_step = std::max(1, static_cast<int>(std::ceil(2.0f / std::max(pz.sy, 1e-6f))));
  const TraceData& M = c.merged;
  const ImVec2 uv = ImGui::GetFontTexUvWhitePixel();
  ui.drawn = 0;
  // edges, then nodes; nodes closer than 2 px in a row merge (as in the CT view)
  for (int pass = 0; pass < 2; ++pass)
    for (int dep = pass == 0 ? std::max(1, d0) : d0;
         dep <= d1 + (pass == 0 ? 1 : 0) && dep < static_cast<int>(L.rows.size()); dep += row_step) {
      const TreeRow& row = L.rows[dep];
      float last = -1e30f;
      const float lo = pass == 0 ? wx0 - widen : wx0, hi = pass == 0 ? wx1 + widen : wx1;
      size_t i = static_cast<size_t>(std::lower_bound(row.xs.begin(), row.xs.end(), lo) - row.xs.begin());
      for (; i < row.ids.size() && row.xs[i] <= hi; ++i) {
        const float px = o.x + pz.offset.x + row.xs[i] * pz.sx;
        if (px - last < 2.0f) continue;
        last = px;
        const int id = row.ids[i];
        const ImVec2 p(px, o.y + pz.offset.y + static_cast<float>(dep) * pz.sy);
        const ImU32 col = side_color(c.side[id]);
        if (pass == 0) {
          const int par = M.nodes[id].parent;
          if (par >= 0 && L.shown(par))
            dl->AddLine(pz.to_screen(o, L.x[par], static_cast<float>(L.depth[par])), p, with_alpha(col, 150),
                        c.side[id] == Side::Both ? 1.5f : 1.0f);
          continue;
        }
        ++ui.drawn;
        if (r < 3) {
          dl->PrimReserve(6, 4);
          dl->PrimRectUV(ImVec2(p.x - r, p.y - r), ImVec2(p.x + r, p.y + r), uv, uv, col);
        } else {
          dl->AddCircleFilled(p, r, col);
        }
        if (c.diverges[id]) dl->AddCircle(p, r + 3, kDiverge, 0, 2);
        const int x = c.m_a[id], y = c.m_b[id];
        if ((x >= 0 && x == c.a->data->solution_node) || (y >= 0 && y == c.b->data->solution_node))
          dl->AddCircle(p, r + 5.5f, colors::kSolution, 0, 1.5f);
      }
    }
  // the two cursors on top
  auto ring = [&](int m, ImU32 col, float extra) {
    if (!L.shown(m)) return;
    dl->AddCircle(pz.to_screen(o, L.x[m], static_cast<float>(L.depth[m])), std::max(r, 3.0f) + extra, col, 0, 2.5f);
  };
  if (c.a->valid_node(c.a->cursor.node)) ring(c.a_m[c.a->cursor.node], colors::kSelected, 4);
  if (c.b->valid_node(c.b->cursor.node)) ring(c.b_m[c.b->cursor.node], IM_COL32(255, 255, 255, 140), 7);
  dl->PopClipRect();

  ui.hovered = -1;
  if (f.hovered) ui.hovered = node_at(L, pz, o, f.mouse, 3);
  if (ui.hovered >= 0) {
    const int m = ui.hovered, x = c.m_a[m], y = c.m_b[m];
    ImGui::BeginTooltip();
    ImGui::Text("%s%s",
                c.side[m] == Side::Both    ? "in both runs"
                : c.side[m] == Side::OnlyA ? "only in A"
                                           : "only in B",
                c.diverges[m] ? ": the runs diverge here" : "");
    const TraceData& A = *c.a->data;
    const TraceData& B = *c.b->data;
    if (x >= 0)
      ImGui::Text("A: node %d  cost %lld  LL pops %lld%s%s", x, static_cast<long long>(A.nodes[x].cost),
                  static_cast<long long>(node_pops(A, x)), A.nodes[x].has_split ? "  split " : "",
                  A.nodes[x].has_split ? conflict_text(A.grid, A.nodes[x].split).c_str() : "");
    if (y >= 0)
      ImGui::Text("B: node %d  cost %lld  LL pops %lld%s%s", y, static_cast<long long>(B.nodes[y].cost),
                  static_cast<long long>(node_pops(B, y)), B.nodes[y].has_split ? "  split " : "",
                  B.nodes[y].has_split ? conflict_text(B.grid, B.nodes[y].split).c_str() : "");
    ImGui::EndTooltip();
  }
  if (f.clicked && ui.hovered >= 0) select_merged(ui, ui.hovered);
}

}  // namespace

void link_compare(CompareUi& ui, Run& a, Run& b) {
  Comparison& c = ui.cmp;
  if (c.a_serial != a.serial || c.b_serial != b.serial) return;
  if (a.cursor.node != ui.last_a && ui.last_a != -2) {
    const int y = counterpart(c, true, a.cursor.node);
    if (y >= 0 && y != b.cursor.node) select_node(b, y);
    b.cursor.t = std::min(a.cursor.t, static_cast<double>(b.node_detail().makespan));
  } else if (b.cursor.node != ui.last_b && ui.last_b != -2) {
    const int x = counterpart(c, false, b.cursor.node);
    if (x >= 0 && x != a.cursor.node) select_node(a, x);
    a.cursor.t = std::min(b.cursor.t, static_cast<double>(a.node_detail().makespan));
  }
  ui.last_a = a.cursor.node, ui.last_b = b.cursor.node;
}

void draw_compare_view(CompareUi& ui, const std::vector<Run*>& runs) {
  const int n = static_cast<int>(runs.size());
  if (n < 2) {
    ImGui::TextWrapped(
        "Open two runs of the same instance (say r = inf and r = 5: solve the open run's instance again from Open and "
        "solve, "
        "or use \"open\" on two rows of the r sweep), then pick them here.");
    return;
  }
  if (ui.a < 0 || ui.a >= n) ui.a = n - 2;
  if (ui.b < 0 || ui.b >= n || ui.b == ui.a) ui.b = ui.a == n - 1 ? n - 2 : n - 1;
  auto pick = [&](const char* label, int& idx) {
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 14);
    if (ImGui::BeginCombo(label, runs[idx]->label.c_str())) {
      for (int i = 0; i < n; ++i)
        if (ImGui::Selectable(runs[i]->label.c_str(), i == idx)) idx = i;
      ImGui::EndCombo();
    }
  };
  pick("A##cmpa", ui.a);
  ImGui::SameLine();
  pick("B##cmpb", ui.b);
  ImGui::SameLine();
  ImGui::RadioButton("side by side", &ui.mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("merged CT", &ui.mode, 1);
  Run& A = *runs[ui.a];
  Run& B = *runs[ui.b];
  if (ui.cmp.a_serial != A.serial || ui.cmp.b_serial != B.serial) {
    build_comparison(A, B, ui.cmp);
    ui.fit_request = true;
    ui.last_a = ui.last_b = -2;
  }
  if (ui.a == ui.b) {
    ImGui::TextDisabled("pick two different runs");
    return;
  }
  link_compare(ui, A, B);
  const Comparison& c = ui.cmp;

  const float left_w = std::clamp(ImGui::GetContentRegionAvail().x * 0.28f, 240.0f, 360.0f);
  ImGui::BeginChild("##cmp_summary", ImVec2(left_w, 0), false);
  if (!c.problem.empty())
    ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "not the same instance: %s", c.problem.c_str());
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kOnlyA), "A: %s", A.label.c_str());
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kOnlyB), "B: %s", B.label.c_str());
  summary_table(c);
  ImGui::TextWrapped("%s", c.summary.c_str());
  if (c.first_divergence >= 0 && ImGui::SmallButton("go to the divergence")) select_merged(ui, c.first_divergence);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("##cmp_trees", ImVec2(0, 0), false,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  if (ui.mode == 1) {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kShared), "shared");
    ImGui::SameLine();
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kOnlyA), "only A");
    ImGui::SameLine();
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kOnlyB), "only B");
    ImGui::SameLine();
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kDiverge), "(ring) diverge");
    ImGui::SameLine();
    ImGui::TextDisabled("%zu merged nodes", c.m_a.size());
    ImGui::SameLine();
    if (ImGui::SmallButton("Fit##merged")) ui.fit_request = true;
    draw_merged(ui);
  } else {
    const float w = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2;
    ui.ct_a.probe = ui.ct_b.probe = false;  // the main CT view owns the "ct_canvas" probe
    ImGui::BeginChild("##cmp_a", ImVec2(w, 0), true, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    draw_ct_view(A, ui.ct_a);
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("##cmp_b", ImVec2(0, 0), true, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    draw_ct_view(B, ui.ct_b);
    ImGui::EndChild();
    link_compare(ui, A, B);  // a click in either tree this frame moves the other at once
  }
  ImGui::EndChild();
}

}  // namespace weecbs::viewer
