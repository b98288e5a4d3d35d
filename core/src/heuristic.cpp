#include "heuristic.hpp"

#include <algorithm>
#include <cstring>

#include "deadline.hpp"

namespace weecbs {

// The padded grid starts each run as a copy of `init_`: free cells kUnreachable, blocked cells
// and the border 0, so one test (still kUnreachable?) says whether a neighbour is free and
// unvisited: one unpredictable branch per neighbour instead of two. On the way out, `blocked_`
// (0xFFFF on blocked cells) turns blocked cells back into kUnreachable.
GridBfs::GridBfs(const Grid& g) : width_(g.width), height_(g.height), pw_(g.width + 2) {
  init_.assign(static_cast<size_t>(pw_) * (height_ + 2), 0);
  blocked_.assign(static_cast<size_t>(width_) * height_, 0);
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c) {
      const bool free = g.free[g.cell(r, c)];
      init_[static_cast<size_t>(r + 1) * pw_ + c + 1] = free ? DistanceTables::kUnreachable : 0;
      blocked_[static_cast<size_t>(r) * width_ + c] = free ? 0 : DistanceTables::kUnreachable;
    }
  dist_.resize(init_.size());
  queue_.resize(init_.size());
}

void GridBfs::run(int source, uint16_t* out) {
  std::memcpy(dist_.data(), init_.data(), sizeof(uint16_t) * init_.size());
  const int s = (source / width_ + 1) * pw_ + source % width_ + 1;
  const int off[4] = {1, -1, pw_, -pw_};
  size_t head = 0, tail = 0;
  dist_[s] = 0;
  queue_[tail++] = s;
  while (head < tail) {
    const int u = queue_[head++];
    const uint16_t dv = std::min<uint16_t>(static_cast<uint16_t>(dist_[u] + 1), DistanceTables::kMaxDist);
    for (int k = 0; k < 4; ++k) {
      const int v = u + off[k];
      if (dist_[v] == DistanceTables::kUnreachable) {
        dist_[v] = dv;
        queue_[tail++] = v;
      }
    }
  }
  for (int r = 0; r < height_; ++r) {
    const uint16_t* d = dist_.data() + static_cast<size_t>(r + 1) * pw_ + 1;
    const uint16_t* b = blocked_.data() + static_cast<size_t>(r) * width_;
    uint16_t* o = out + static_cast<size_t>(r) * width_;
    for (int c = 0; c < width_; ++c) o[c] = d[c] | b[c];
  }
}

bool compute_distances(const Grid& g, const std::vector<int>& goals, DistanceTables& out, const Deadline* deadline) {
  out.cells = g.cells();
  out.data.resize(static_cast<size_t>(g.cells()) * goals.size());
  GridBfs bfs(g);
  for (size_t a = 0; a < goals.size(); ++a) {
    if (deadline && (a & 15) == 0 && deadline->expired()) return false;
    bfs.run(goals[a], out.data.data() + a * static_cast<size_t>(g.cells()));
  }
  return true;
}

}  // namespace weecbs
