// The r sweep panel: the r and w_h lists, start / cancel, a table of CT nodes (+ bypasses),
// total LL nodes, LL nodes per call, runtime, cost/LB and speed-up per setting, and small
// bar charts of the same (log y). The charts also draw into an offscreen list for the PNG.
#pragma once

#include "model/run.hpp"
#include "model/sweep.hpp"

#include <imgui.h>

#include <string>
#include <vector>

namespace weecbs::viewer {

struct SweepUi {
  char rs[160] = "inf,16,8,4,2";
  char whs[64] = "4";
  bool baseline = true;
  bool adaptive = true;  // an "r=adaptive" row
  double time_limit = 60;
  std::string error;           // a bad list, shown under the inputs
  std::vector<SweepRow> rows;  // the running or last sweep's rows (copied each frame while it runs)
  SweepRequest request;        // what they were run with
  std::string title;           // "den312d-random-1, k = 150, eecbs, w_so = 2"
  bool cancelled = false;
};

struct SweepActions {
  bool start = false, cancel = false, csv = false, png = false;
  int open_row = -1;  // solve this row's setting as a traced run
};

SweepActions draw_sweep_view(SweepUi& ui, const SweepJob* job, const Run* run, bool other_job_running);

// Title, table and charts of the rows into any draw list (the PNG export).
void draw_sweep_summary(ImDrawList* dl, ImVec2 min, ImVec2 max, const SweepUi& ui);

}  // namespace weecbs::viewer
