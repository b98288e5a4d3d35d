#pragma once
// FOCAL's priority queue for the low level (internal to core/src). It pops entries in the
// order `After` (a total order: "a after b"), so it pops the same sequence as any other
// correct heap, and it defers a pop: after defer_pop() the top entry counts as removed, but
// the next push may overwrite it in place (the expanded node's best successor, often the next
// pop, then sifts down from the root and stops at once) instead of removing the root and
// sifting a new entry up from a leaf. settle() carries out a deferred pop that no push took.
//
// LazyHeap is one 4-ary heap (half a binary heap's levels; a node's four children are
// adjacent). (A heap per (c, f) group under a heap of the groups, tried for the focal policy:
// 43% fewer instructions in the sifts, but finding a successor's group cost nearly as many,
// and it ran 3-7% slower.)
#include <cstdint>
#include <vector>

namespace weecbs {

template <class E, class After>
class LazyHeap {
 public:
  void clear() { h_.clear(), deferred_ = false; }
  const E& top() const { return h_[0]; }  // after settle()
  void pop() { pop_root(h_, After{}); }
  void defer_pop() { deferred_ = true; }
  void settle() {
    if (deferred_) deferred_ = false, pop_root(h_, After{});
  }
  void push(const E& e) {
    if (deferred_) {
      deferred_ = false;
      h_[0] = e;
      sift_down(h_, 0, After{});
    } else {
      h_.push_back(e);
      sift_up(h_, h_.size() - 1, After{});
    }
  }
  size_t bytes() const { return h_.capacity() * sizeof(E); }

 private:
  static void sift_down(std::vector<E>& h, size_t i, After after) {
    const size_t n = h.size();
    const E x = h[i];
    while (true) {
      const size_t c = 4 * i + 1;
      if (c >= n) break;
      size_t best;
      if (c + 3 < n) {  // the usual case: the best of four as a tournament, no branch on its outcomes
        const size_t a = c + static_cast<size_t>(after(h[c], h[c + 1]));
        const size_t b = c + 2 + static_cast<size_t>(after(h[c + 2], h[c + 3]));
        best = after(h[a], h[b]) ? b : a;
      } else {
        best = c;
        for (size_t k = c + 1; k < n; ++k)
          if (after(h[best], h[k])) best = k;
      }
      if (!after(x, h[best])) break;
      h[i] = h[best];
      i = best;
    }
    h[i] = x;
  }
  static void sift_up(std::vector<E>& h, size_t i, After after) {
    const E x = h[i];
    while (i > 0) {
      const size_t p = (i - 1) / 4;
      if (!after(h[p], x)) break;
      h[i] = h[p];
      i = p;
    }
    h[i] = x;
  }
  static void pop_root(std::vector<E>& h, After after) {
    h[0] = h.back();
    h.pop_back();
    if (!h.empty()) sift_down(h, 0, after);
  }

  std::vector<E> h_;
  bool deferred_ = false;
};

}  // namespace weecbs
