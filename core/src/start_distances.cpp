#include "start_distances.hpp"

#include <algorithm>

namespace weecbs {

void StartDistances::init(int cells, int agents, size_t budget_bytes) {
  cells_ = cells;
  const size_t per = std::max<size_t>(1, static_cast<size_t>(cells)) * sizeof(uint16_t);
  capacity_ = static_cast<int>(std::clamp<size_t>(budget_bytes / per, 2, static_cast<size_t>(std::max(agents, 2))));
  tables_.clear();
  slot_of_.assign(static_cast<size_t>(agents), -1);
  agent_in_.clear();
  used_.clear();
  clock_ = 0;
}

const uint16_t* StartDistances::get(int agent, int start, GridBfs& bfs) {
  int slot = slot_of_[agent];
  if (slot < 0) {
    if (static_cast<int>(agent_in_.size()) < capacity_) {  // grow lazily: small runs never pay the budget
      slot = static_cast<int>(agent_in_.size());
      agent_in_.push_back(-1);
      used_.push_back(0);
      tables_.emplace_back(static_cast<size_t>(cells_));
    } else {
      slot = static_cast<int>(std::min_element(used_.begin(), used_.end()) - used_.begin());
      slot_of_[agent_in_[slot]] = -1;
    }
    agent_in_[slot] = agent;
    slot_of_[agent] = slot;
    bfs.run(start, tables_[slot].data());
  }
  used_[slot] = ++clock_;
  return tables_[slot].data();
}

}  // namespace weecbs
