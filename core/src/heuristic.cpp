#include "heuristic.hpp"

#include <algorithm>
#include <cstring>

#include "deadline.hpp"

namespace weecbs {

GridBfs::GridBfs(const Grid& g) : width_(g.width), height_(g.height), pw_(g.width + 2) {
  free_.assign(static_cast<size_t>(pw_) * (height_ + 2), 0);
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c) free_[static_cast<size_t>(r + 1) * pw_ + c + 1] = g.free[g.cell(r, c)];
  dist_.resize(free_.size());
  queue_.resize(free_.size());
}

void GridBfs::run(int source, uint16_t* out) {
  std::fill(dist_.begin(), dist_.end(), DistanceTables::kUnreachable);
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
      if (free_[v] && dist_[v] == DistanceTables::kUnreachable) {
        dist_[v] = dv;
        queue_[tail++] = v;
      }
    }
  }
  for (int r = 0; r < height_; ++r)
    std::memcpy(out + static_cast<size_t>(r) * width_, dist_.data() + static_cast<size_t>(r + 1) * pw_ + 1,
                sizeof(uint16_t) * width_);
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
