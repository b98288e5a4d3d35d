// Frame and solver-slice timings for the page's responsiveness checks (weecbs_frame_stats):
// the wall time of each main-loop iteration (events, the app's frame with its solver slice,
// render, swap) and the longest single job step the worker ran.
#pragma once

#include <string>

namespace weecbs::platform {

void record_frame(double ms);
// {"frames","mean_ms","p50_ms","p95_ms","p99_ms","max_ms","over_50ms","over_100ms",
//  "steps","max_step_ms","max_pump_ms"} since the last reset.
std::string frame_stats_json(bool reset);

}  // namespace weecbs::platform
