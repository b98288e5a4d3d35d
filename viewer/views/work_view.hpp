// Work balance of one run: cumulative low-level pops against CT expansions, pops per
// low-level call, OPEN and FOCAL sizes at the end of each call, cost and LB over expansions.
// A click on an "over expansions" plot selects that CT node; on a "per call" plot, that search.
#pragma once

#include "model/run.hpp"

namespace weecbs::viewer {

void draw_work_view(Run& run);

}  // namespace weecbs::viewer
