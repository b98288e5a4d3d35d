#include "args.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "weecbs/error.hpp"

namespace weecbs {
namespace {

double parse_double(const std::string& flag, const std::string& v, bool allow_inf) {
  if (allow_inf && (v == "inf" || v == "infinity" || v == "Inf")) return INFINITY;
  char* end = nullptr;
  errno = 0;
  double d = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || errno == ERANGE || std::isnan(d) || std::isinf(d))
    throw UsageError(flag + " needs a number" + (allow_inf ? " or 'inf'" : "") + ", got '" + v + "'");
  return d;
}

long long parse_int(const std::string& flag, const std::string& v) {
  long long x = 0;
  auto r = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size()) throw UsageError(flag + " needs an integer, got '" + v + "'");
  return x;
}

}  // namespace

std::string usage() {
  return "usage: weecbs --map M.map --scen S.scen --agents K [options]\n"
         "       weecbs validate --map M.map --scen S.scen --agents K --paths P.txt [--cost C --lb LB --suboptimality W]\n"
         "       weecbs trace-info FILE.json   check a trace file and print what it holds\n"
         "solver:\n"
         "  -m, --map FILE            MovingAI map\n"
         "  -a, --scen FILE           MovingAI scen (the first K rows are the agents)\n"
         "  -k, --agents K            number of agents\n"
         "  -t, --time-limit SEC      time limit including preprocessing (default 60)\n"
         "  -w, --suboptimality W     w_so, the bound on cost / optimal cost (default 1.2)\n"
         "  --high-level H            cbs | ecbs | eecbs | pp | cbspp (default eecbs; cbspp = eecbs + wo with w_so 10000)\n"
         "  --low-level L             focal | wf | wo (default focal)\n"
         "  --r R                     relative conflict weight for wf (number >= 0 or inf; default inf)\n"
         "  --wh WH                   cost-to-go weight w_h (default 1)\n"
         "  --lb naive|improved       lower bound of wo (default naive)\n"
         "  --target-conflicts        count agents passing the goal after arrival in c (the paper's original code)\n"
         "  --no-prioritize --no-bypass --no-target --no-corridor --no-rectangle   switch improvements off\n"
         "  --heuristic zero|cg|dg|wdg   admissible high-level heuristic (default wdg)\n"
         "  --rectangle sg|rm         rectangles from whole Manhattan paths (sg) or from the paths' Manhattan\n"
         "                            stretches around the conflict (rm, default)\n"
         "  --seed N                  tie-breaking seed (default 0)\n"
         "  --node-limit N            stop after N generated CT nodes\n"
         "  --memory-limit MB         stop (status memory) above about MB of solver memory\n"
         "output:\n"
         "  --stats FILE.csv          append one CSV row (header when the file is new)\n"
         "  --paths FILE.txt          write the paths (Agent i: (row,col)->...)\n"
         "  --trace FILE              write a trace of the search\n"
         "  --trace-format json|chrome   trace format (default json)\n"
         "  --trace-pops all|none|N   low-level pops recorded per search (default all)\n"
         "  --trace-max-events N      cap on recorded events (CT nodes + searches + pops)\n"
         "  --quiet                   no progress on stderr\n"
         "exit codes: 0 solved, 3 no solution within the limits, 2 bad input or usage, 1 internal error\n";
}

CliArgs parse_args(const std::vector<std::string>& argv) {
  CliArgs a;
  size_t i = 0;
  if (!argv.empty() && argv[0] == "trace-info") {
    if (argv.size() == 2 && (argv[1] == "-h" || argv[1] == "--help")) return a.command = Command::Help, a;
    if (argv.size() != 2 || argv[1].empty()) throw UsageError("trace-info needs exactly one trace file: weecbs trace-info FILE.json");
    a.command = Command::TraceInfo;
    a.trace_file = argv[1];
    return a;
  }
  if (!argv.empty() && argv[0] == "validate") a.command = Command::Validate, i = 1;
  bool cbspp = false, wh_given = false;
  for (; i < argv.size(); ++i) {
    std::string flag = argv[i], value;
    bool has_inline = false;
    if (flag.rfind("--", 0) == 0) {
      size_t eq = flag.find('=');
      if (eq != std::string::npos) value = flag.substr(eq + 1), flag = flag.substr(0, eq), has_inline = true;
    }
    auto val = [&]() -> const std::string& {
      if (has_inline) return value;
      if (i + 1 >= argv.size()) throw UsageError(flag + " needs a value");
      return argv[++i];
    };
    auto no_value = [&] {
      if (has_inline) throw UsageError(flag + " takes no value");
    };
    if (flag == "-h" || flag == "--help") a.command = Command::Help;
    else if (flag == "--version") a.command = Command::Version;
    else if (flag == "-m" || flag == "--map") a.map = val();
    else if (flag == "-a" || flag == "--scen") a.scen = val();
    else if (flag == "-k" || flag == "--agents") {
      long long k = parse_int(flag, val());
      if (k < 1 || k > 1000000) throw UsageError(flag + " must be between 1 and 1000000, got " + std::to_string(k));
      a.agents = static_cast<int>(k);
    } else if (flag == "-t" || flag == "--time-limit") {
      double t = parse_double(flag, val(), false);
      if (!(t > 0) || t > 1e7) throw UsageError(flag + " must be a positive number of seconds");
      a.solver.time_limit = t;
    } else if (flag == "-w" || flag == "--suboptimality") {
      double w = parse_double(flag, val(), false);
      if (!(w >= 1)) throw UsageError(flag + " must be >= 1, got " + std::to_string(w));
      a.solver.policy.w_so = w;
      a.suboptimality_given = true;
    } else if (flag == "--high-level") {
      std::string v = val();
      if (v == "cbspp") cbspp = true, a.solver.high_level = HighLevel::EECBS;
      else if (!parse_high_level(v, a.solver.high_level)) throw UsageError("--high-level must be cbs, ecbs, eecbs, pp or cbspp, got '" + v + "'");
    } else if (flag == "--low-level") {
      std::string v = val();
      if (!parse_low_level(v, a.solver.policy.kind)) throw UsageError("--low-level must be focal, wf or wo, got '" + v + "'");
    } else if (flag == "--r") {
      double r = parse_double(flag, val(), true);
      if (r < 0) throw UsageError("--r must be >= 0 (or inf), got " + std::to_string(r));
      a.solver.policy.r = r;
    } else if (flag == "--wh") {
      double w = parse_double(flag, val(), false);
      if (!(w >= 1)) throw UsageError("--wh must be >= 1, got " + std::to_string(w));
      a.solver.policy.w_h = w;
      wh_given = true;
    } else if (flag == "--lb" && a.command == Command::Validate) {
      a.claimed_lb = parse_int(flag, val());
    } else if (flag == "--lb") {
      std::string v = val();
      if (!parse_lb_mode(v, a.solver.policy.lb)) throw UsageError("--lb must be naive or improved, got '" + v + "'");
    } else if (flag == "--heuristic") {
      std::string v = val();
      if (!parse_heuristic(v, a.solver.heuristic)) throw UsageError("--heuristic must be zero, cg, dg or wdg, got '" + v + "'");
    } else if (flag == "--rectangle") {
      std::string v = val();
      if (!parse_rectangle(v, a.solver.rectangle_kind)) throw UsageError("--rectangle must be sg or rm, got '" + v + "'");
    } else if (flag == "--target-conflicts") no_value(), a.solver.target_conflicts = true;
    else if (flag == "--no-prioritize") no_value(), a.solver.prioritize = false;
    else if (flag == "--no-bypass") no_value(), a.solver.bypass = false;
    else if (flag == "--no-target") no_value(), a.solver.target_reasoning = false;
    else if (flag == "--no-corridor") no_value(), a.solver.corridor_reasoning = false;
    else if (flag == "--no-rectangle") no_value(), a.solver.rectangle_reasoning = false;
    else if (flag == "--seed") {
      long long s = parse_int(flag, val());
      if (s < 0) throw UsageError("--seed must be >= 0");
      a.solver.seed = static_cast<uint64_t>(s);
    } else if (flag == "--node-limit") {
      long long n = parse_int(flag, val());
      if (n < 1) throw UsageError("--node-limit must be >= 1");
      a.solver.node_limit = n;
    } else if (flag == "--memory-limit") {
      long long n = parse_int(flag, val());
      if (n < 1) throw UsageError("--memory-limit must be >= 1 (MB)");
      a.solver.memory_limit_mb = n;
    } else if (flag == "--stats") a.stats_file = val();
    else if (flag == "--paths") a.paths_file = val();
    else if (flag == "--quiet" || flag == "-q") no_value(), a.quiet = true;
    else if (flag == "--trace") a.trace_file = val();
    else if (flag == "--trace-format") {
      a.trace_format = val();
      if (a.trace_format != "json" && a.trace_format != "chrome") throw UsageError("--trace-format must be json or chrome, got '" + a.trace_format + "'");
    } else if (flag == "--trace-pops") {
      std::string v = val();
      if (v == "all") a.trace_pops = -1;
      else if (v == "none") a.trace_pops = 0;
      else {
        a.trace_pops = parse_int(flag, v);
        if (a.trace_pops < 0) throw UsageError("--trace-pops must be all, none or a count >= 0");
      }
    } else if (flag == "--trace-max-events") {
      a.trace_max_events = parse_int(flag, val());
      if (a.trace_max_events < 1) throw UsageError("--trace-max-events must be >= 1");
    } else if (flag == "--cost" && a.command == Command::Validate) a.claimed_cost = parse_int(flag, val());
    else throw UsageError("unknown option '" + argv[i] + "' (see weecbs --help)");
  }
  if (cbspp) {  // the paper's CBSPP: WO-EECBS with a huge w_so, so the root is (weighted) PP
    a.solver.policy.kind = LowLevelKind::WO;
    a.solver.policy.w_so = 10000;
    if (!wh_given) a.solver.policy.w_h = 1;
  }
  if (a.command == Command::Help || a.command == Command::Version) return a;
  if (a.map.empty()) throw UsageError("missing --map FILE");
  if (a.scen.empty()) throw UsageError("missing --scen FILE");
  if (a.agents < 0) throw UsageError("missing --agents K");
  if (a.command == Command::Validate && a.paths_file.empty()) throw UsageError("validate needs --paths FILE");
  std::string problem = check_options(a.solver);
  if (!problem.empty()) throw UsageError(problem);
  return a;
}

}  // namespace weecbs
