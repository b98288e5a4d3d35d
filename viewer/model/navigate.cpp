#include "model/navigate.hpp"

#include <algorithm>

namespace weecbs::viewer {
namespace {

// Position in the chosen order; a node never chosen sits just after its nearest chosen ancestor.
double order_pos(const Run& run, int node) {
  for (int x = node, guard = 0; run.valid_node(x) && guard <= run.nodes(); x = run.data->nodes[x].parent, ++guard)
    if (run.sequence_pos[x] >= 0) return run.sequence_pos[x] + (x == node ? 0.0 : 0.5);
  return -0.5;
}

}  // namespace

int next_expansion(const Run& run, int node) {
  if (run.sequence.empty()) return -1;
  if (!run.valid_node(node)) return run.sequence.front();
  const double p = order_pos(run, node);
  for (size_t i = 0; i < run.sequence.size(); ++i)
    if (static_cast<double>(i) > p) return run.sequence[i];
  return -1;
}

int prev_expansion(const Run& run, int node) {
  if (run.sequence.empty()) return -1;
  if (!run.valid_node(node)) return run.sequence.back();
  const double p = order_pos(run, node);
  for (size_t i = run.sequence.size(); i-- > 0;)
    if (static_cast<double>(i) < p) return run.sequence[i];
  return -1;
}

int parent_of(const Run& run, int node) { return run.valid_node(node) ? run.data->nodes[node].parent : -1; }

int first_child(const Run& run, int node) {
  if (!run.valid_node(node)) return -1;
  const auto& ch = run.data->nodes[node].children;
  // prefer the child on the solution path, so Down walks towards the solution
  for (int c : ch)
    if (run.valid_node(c) && run.on_solution_path[c]) return c;
  return ch.empty() ? -1 : ch.front();
}

int sibling(const Run& run, int node, int step) {
  const int p = parent_of(run, node);
  if (!run.valid_node(p)) return -1;
  const auto& ch = run.data->nodes[p].children;
  const auto it = std::find(ch.begin(), ch.end(), node);
  if (it == ch.end()) return -1;
  const long i = (it - ch.begin()) + step;
  return i >= 0 && i < static_cast<long>(ch.size()) ? ch[static_cast<size_t>(i)] : -1;
}

int root_of(const Run& run) { return run.nodes() > 0 ? 0 : -1; }

int solution_of(const Run& run) {
  return run.data && run.valid_node(run.data->solution_node) ? run.data->solution_node : -1;
}

}  // namespace weecbs::viewer
