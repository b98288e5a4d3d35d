// weecbs_bench_solve: a solve with no UI and no trace, timed inside the page, for the
// browser-vs-native benchmark (scripts/bench-web.sh). The same Solver::solve() the CLI runs,
// built with the page's flags. Linked into the web build of weecbs-viewer only.
#include "model/solver_flags.hpp"

#include "weecbs/instance.hpp"
#include "weecbs/solver.hpp"

#include <emscripten.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <string>

extern "C" {

// Solves map + scen with k agents and `flags` (CLI spelling) and returns JSON:
// {"status","cost","lb","runtime_s","preprocess_s","wall_s","hl_expanded","hl_generated",
//  "ll_calls","ll_expanded"} or {"error": "..."}. The pointer is valid until the next call.
EMSCRIPTEN_KEEPALIVE const char* weecbs_bench_solve(const char* map, const char* scen, int k, const char* flags) {
  static std::string out;
  using namespace weecbs;
  try {
    const viewer::SolverFlags f = viewer::parse_solver_flags(viewer::split_flags(flags ? flags : ""));
    const auto t0 = std::chrono::steady_clock::now();
    const Instance inst = load_instance(map, scen, k);
    Solver solver(inst, f.options);
    solver.solve();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Stats& s = solver.stats();
    char buf[512];
    std::snprintf(
        buf, sizeof buf,
        "{\"status\":\"%s\",\"cost\":%lld,\"lb\":%lld,\"runtime_s\":%.6f,\"preprocess_s\":%.6f,\"wall_s\":%.6f,"
        "\"hl_expanded\":%lld,\"hl_generated\":%lld,\"ll_calls\":%lld,\"ll_expanded\":%lld}",
        to_string(s.status), static_cast<long long>(s.cost), static_cast<long long>(s.lb), s.runtime_s, s.preprocess_s,
        wall, static_cast<long long>(s.hl_expanded), static_cast<long long>(s.hl_generated),
        static_cast<long long>(s.ll_calls), static_cast<long long>(s.ll_expanded));
    out = buf;
  } catch (const std::exception& e) {
    std::string msg = e.what();
    std::string esc;
    for (char c : msg) {
      if (c == '"' || c == '\\') esc += '\\';
      if (static_cast<unsigned char>(c) >= 0x20) esc += c;
    }
    out = "{\"error\":\"" + esc + "\"}";
  }
  return out.c_str();
}

}  // extern "C"
