// Opening runs: a file by path (natively; the web page has its own picker), the bundled
// instances with their suggested runs, recent files, and the solve form (k, high level,
// low-level policy, w_so, r, w_h, LB mode, target counting, limits) with live progress and
// cancel. Returns what the user asked for; the app carries it out.
#pragma once

#include "model/bundled.hpp"
#include "model/job.hpp"
#include "model/recent.hpp"
#include "model/run.hpp"

#include "weecbs/options.hpp"

#include <string>
#include <vector>

namespace weecbs::viewer {

struct SolveForm {
  std::string map_path, scen_path;  // the instance to solve (files)
  int rows = 0;                     // agents in the scen
  std::string description;          // from the bundled .presets file
  std::vector<Preset> presets;      // suggested runs for this instance
  bool use_run = false;             // solve the active run's instance instead (e.g. a loaded trace)
  int agents = 2;
  SolverOptions options;
  long long trace_pops = 5000;            // pops recorded per low-level search (-1 all); the teaching
                                          // cases stay far below, big solves stay bounded
  long long trace_max_events = 20000000;  // keeps a long solve's model bounded
  char path[1024] = "";
};

struct OpenActions {
  std::string open_path;
  int bundled = -1, preset = -1;  // open bundled instance `bundled` with its preset `preset`
  int form_preset = -1;           // apply preset to the form (no solve)
  bool solve = false;
  bool cancel = false;
  bool resume = false;  // a solve paused at a breakpoint goes on
};

OpenActions draw_open_view(SolveForm& form, const std::vector<BundledInstance>& bundled, const RecentFiles& recent,
                           const Job* job, const Run* active, bool native_files);

// The solve parameters as widgets (also used by the tests to check ranges).
void draw_solver_options(SolverOptions& o);

}  // namespace weecbs::viewer
