// Comparing two runs of one instance: the summary of where each run's work went, then
// either both CTs side by side (selection linked: a node selected in one selects its match,
// or the match of its nearest matched ancestor, in the other) or one merged CT with the
// nodes only in A, only in B and the divergence points marked.
#pragma once

#include "model/compare.hpp"
#include "model/run.hpp"
#include "views/canvas.hpp"
#include "views/ct_view.hpp"

#include <string>
#include <vector>

namespace weecbs::viewer {

struct CompareUi {
  int a = -1, b = -1;  // indices into the app's runs (-1: pick)
  int mode = 0;        // 0 side by side, 1 merged CT
  CtUi ct_a, ct_b;
  PanZoom pz;
  bool fit_request = true;
  int last_a = -2, last_b = -2;  // cursors seen last frame (to tell which side moved)
  Comparison cmp;
  int hovered = -1;
  int drawn = 0;
};

// `runs` are the open runs (null-free), `labels` their names.
void draw_compare_view(CompareUi& ui, const std::vector<Run*>& runs);

// Keeps the two runs' selections linked (call once per frame while comparing).
void link_compare(CompareUi& ui, Run& a, Run& b);

}  // namespace weecbs::viewer
