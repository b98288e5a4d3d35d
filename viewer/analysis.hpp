// State of the analysis panels (one window docked under the map and the tree, a tab each):
// the low-level replay, work balance, the r sweep, comparing runs, breakpoints. The App
// drives them from app_analysis.cpp; this header only holds their state.
#pragma once

#include "model/sweep.hpp"
#include "platform/worker.hpp"
#include "views/breakpoint_view.hpp"
#include "views/compare_view.hpp"
#include "views/replay_view.hpp"
#include "views/sweep_view.hpp"

#include <memory>
#include <optional>
#include <string>

namespace weecbs::viewer {

enum class Panel : int { Replay, Work, Sweep, Compare, Breakpoints };
inline constexpr int kPanels = 5;
const char* panel_name(Panel p);  // "replay", "work", ...
bool parse_panel(const std::string& name, Panel& out);
std::string panel_names();  // "replay, work, sweep, compare, breakpoints"

struct AnalysisState {
  bool show = false;
  Panel tab = Panel::Replay;
  bool select_tab = false;  // make `tab` the selected tab next frame
  ReplayUi replay;
  SweepUi sweep;
  std::unique_ptr<SweepJob> sweep_job;
  platform::Worker sweep_worker;  // its own: a sweep and a solve may overlap
  CompareUi compare;
  BreakUi breaks;
  bool paused_handled = false;           // the paused solve's snapshot is shown
  std::vector<Breakpoint> solve_breaks;  // the next solve runs until one of these (run_until)
  uint64_t snapshot_serial = 0;          // Run::serial of the paused solve's snapshot (0: none)
  std::string sweep_csv_path;            // --sweep-csv: written when the sweep ends
  bool start_sweep_at_open = false;      // --sweep-r / --sweep-wh: sweep the first run
  std::optional<int> pending_search;     // --select-search / --pop, applied to the first run
  std::optional<long long> pending_pop;

  AnalysisState() = default;
  AnalysisState(const AnalysisState&) = delete;
  AnalysisState& operator=(const AnalysisState&) = delete;
  ~AnalysisState() {
    if (sweep_job) sweep_job->cancel();  // else the worker's join would wait for every setting
    sweep_worker.join();
  }
};

}  // namespace weecbs::viewer
