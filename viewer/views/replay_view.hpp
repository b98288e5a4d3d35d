// The low-level replay panel: the selected CT node's searches, the selected search's pops
// (step, play, scrub, speed), the popped node and its FOCAL key in parts, the pops around
// the cursor, and plots over pops (OPEN and FOCAL sizes; F_best and the focal bound
// w_f * F_best; the key parts). Every selection goes through model/replay.hpp, so the CT
// view, the map and the plan time follow.
#pragma once

#include "model/run.hpp"

namespace weecbs::viewer {

struct ReplayUi {
  bool follow = true;          // a CT node selected elsewhere selects its first search
  int32_t followed_node = -2;  // node `follow` last acted on
  int32_t listed_search = -2;  // search the list last scrolled to
};

void draw_replay_view(Run& run, ReplayUi& ui);

// The FOCAL key of one pop as a stacked bar (g | w_h h | w_h r c) with the focal bound.
void draw_key_bar(const KeyParts& k, float width);

}  // namespace weecbs::viewer
