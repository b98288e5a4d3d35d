// The public Solver (weecbs/solver.hpp): forwards to the Search it owns (search.hpp).
#include "weecbs/solver.hpp"

#include "search.hpp"

namespace weecbs {

Solver::Solver(const Instance& inst, const SolverOptions& opt, Observer* obs)
    : s_(std::make_unique<Search>(inst, opt, obs)) {
  s_->owner = this;
}
Solver::~Solver() = default;

Status Solver::solve() { return s_->solve(); }
void Solver::begin() { s_->begin(); }
bool Solver::step() { return s_->step(); }
bool Solver::done() const { return s_->done(); }
void Solver::set_cancel_flag(const std::atomic<bool>* flag) { s_->set_cancel_flag(flag); }
void Solver::set_progress(std::function<void(const Solver&)> cb, double interval_s) {
  s_->set_progress(std::move(cb), interval_s);
}
const Instance& Solver::instance() const { return s_->instance(); }
const SolverOptions& Solver::options() const { return s_->options(); }
const Stats& Solver::stats() const { return s_->stats(); }
int Solver::solution_node() const { return s_->solution_node(); }
double Solver::elapsed() const { return s_->elapsed(); }
size_t Solver::memory_bytes() const { return s_->memory_bytes(); }
std::vector<PathRef> Solver::paths_at(int node) const { return s_->paths_at(node); }
std::vector<int32_t> Solver::lbs_at(int node) const { return s_->lbs_at(node); }
std::vector<PathRef> Solver::solution_paths() const { return s_->solution_paths(); }

}  // namespace weecbs
