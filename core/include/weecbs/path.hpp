#pragma once
// Paths: path[t] is the agent's cell at time t; after the last entry the agent stays at
// its goal. cost = size - 1 (the time it last arrives at its goal).
// Paths live in an append-only chunked arena so a PathRef stays valid for the whole solve
// and CT nodes can share paths without copying or reference counting.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace weecbs {

struct PathRef {
  const int32_t* cells = nullptr;
  int32_t size = 0;

  bool empty() const { return size == 0; }
  int cost() const { return size - 1; }
  int at(int t) const { return t < size ? cells[t] : cells[size - 1]; }  // parked after arrival
  std::span<const int32_t> span() const { return {cells, static_cast<size_t>(size)}; }
  bool operator==(const PathRef& o) const { return cells == o.cells && size == o.size; }
};

class PathStore {
 public:
  PathRef add(std::span<const int32_t> path) {
    size_t n = path.size();
    if (chunks_.empty() || used_ + n > chunk_size(chunks_.size() - 1)) {
      size_t cap = std::max(kChunk, n);
      chunks_.push_back(std::make_unique<int32_t[]>(cap));
      caps_.push_back(cap);
      used_ = 0;
    }
    int32_t* dst = chunks_.back().get() + used_;
    for (size_t i = 0; i < n; ++i) dst[i] = path[i];
    used_ += n;
    return PathRef{dst, static_cast<int32_t>(n)};
  }
  size_t bytes() const {
    size_t b = 0;
    for (size_t c : caps_) b += c * sizeof(int32_t);
    return b;
  }

 private:
  static constexpr size_t kChunk = 1 << 18;
  size_t chunk_size(size_t i) const { return caps_[i]; }
  std::vector<std::unique_ptr<int32_t[]>> chunks_;
  std::vector<size_t> caps_;
  size_t used_ = 0;
};

}  // namespace weecbs
