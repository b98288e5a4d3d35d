#include "model/solver_flags.hpp"

#include "args.hpp"  // the CLI's parser (weecbs_cli_lib)

#include <cmath>
#include <cstdio>
#include <sstream>

namespace weecbs::viewer {

std::vector<std::string> split_flags(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) out.push_back(tok);
  return out;
}

SolverFlags parse_solver_flags(const std::vector<std::string>& flags) {
  std::vector<std::string> argv = flags;
  bool has_map = false, has_scen = false, has_k = false;
  for (const std::string& f : flags) {
    has_map = has_map || f == "-m" || f == "--map" || f.rfind("--map=", 0) == 0;
    has_scen = has_scen || f == "-a" || f == "--scen" || f.rfind("--scen=", 0) == 0;
    has_k = has_k || f == "-k" || f == "--agents" || f.rfind("--agents=", 0) == 0;
  }
  // The CLI insists on an instance; the viewer gets it elsewhere, so placeholders fill in.
  if (!has_map) argv.insert(argv.end(), {"--map", "-"});
  if (!has_scen) argv.insert(argv.end(), {"--scen", "-"});
  if (!has_k) argv.insert(argv.end(), {"--agents", "1"});
  const CliArgs a = parse_args(argv);
  SolverFlags s;
  s.options = a.solver;
  s.agents = has_k ? a.agents : -1;
  s.trace_pops = a.trace_pops;
  s.trace_max_events = a.trace_max_events;
  if (has_map) s.map = a.map;
  if (has_scen) s.scen = a.scen;
  return s;
}

std::string flags_text(const SolverOptions& o) {
  char buf[64];
  std::string s = "--high-level ";
  s += to_string(o.high_level);
  s += " --low-level ";
  s += to_string(o.policy.kind);
  std::snprintf(buf, sizeof buf, " -w %g", o.policy.w_so);
  s += buf;
  if (o.policy.kind == LowLevelKind::WF) {
    if (std::isinf(o.policy.r)) s += " --r inf";
    else std::snprintf(buf, sizeof buf, " --r %g", o.policy.r), s += buf;
  }
  if (o.policy.w_h != 1.0) std::snprintf(buf, sizeof buf, " --wh %g", o.policy.w_h), s += buf;
  if (o.policy.kind == LowLevelKind::WO && o.policy.lb == LBMode::Improved) s += " --lb improved";
  if (o.target_conflicts) s += " --target-conflicts";
  if (!o.prioritize) s += " --no-prioritize";
  if (!o.bypass) s += " --no-bypass";
  if (!o.target_reasoning) s += " --no-target";
  if (!o.corridor_reasoning) s += " --no-corridor";
  if (!o.rectangle_reasoning) s += " --no-rectangle";
  else if (o.rectangle_kind != RectangleKind::RM) s += std::string(" --rectangle ") + to_string(o.rectangle_kind);
  if (o.heuristic != HeuristicKind::WDG) s += std::string(" --heuristic ") + to_string(o.heuristic);
  if (o.seed) s += " --seed " + std::to_string(o.seed);
  std::snprintf(buf, sizeof buf, " -t %g", o.time_limit);
  s += buf;
  if (o.node_limit >= 0) s += " --node-limit " + std::to_string(o.node_limit);
  return s;
}

}  // namespace weecbs::viewer
