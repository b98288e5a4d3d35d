#include "weecbs/instance.hpp"

#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "text_lines.hpp"
#include "weecbs/error.hpp"
#include "weecbs/numbers.hpp"

namespace weecbs {
namespace {

std::vector<std::string> split_tabs(const std::string& line, std::vector<int>& columns) {
  std::vector<std::string> out;
  columns.clear();
  size_t b = 0;
  while (true) {
    size_t e = line.find('\t', b);
    out.push_back(line.substr(b, e == std::string::npos ? std::string::npos : e - b));
    columns.push_back(static_cast<int>(b) + 1);
    if (e == std::string::npos) break;
    b = e + 1;
  }
  return out;
}

int scen_int(const std::string& s, const std::string& file, int line, int col, const char* what) {
  int v = 0;
  if (!parse_integer(s, v))
    throw InputError(file, line, col, std::string(what) + " must be an integer, got '" + TextLines::shorten(s) + "'");
  return v;
}

// Connected components of the 4-connected free cells (one flood fill for all agents).
std::vector<int> components(const Grid& g) {
  std::vector<int> comp(g.cells(), -1);
  std::vector<int> stack;
  int next = 0;
  for (int c = 0; c < g.cells(); ++c) {
    if (!g.free[c] || comp[c] >= 0) continue;
    comp[c] = next;
    stack.push_back(c);
    while (!stack.empty()) {
      int u = stack.back();
      stack.pop_back();
      for (int i = g.adj_begin[u]; i < g.adj_begin[u + 1]; ++i)
        if (comp[g.adj[i]] < 0) comp[g.adj[i]] = next, stack.push_back(g.adj[i]);
    }
    ++next;
  }
  return comp;
}

std::string where(const Grid& g, int cell) {
  return "(row " + std::to_string(g.row(cell)) + ", col " + std::to_string(g.col(cell)) + ")";
}

}  // namespace

std::vector<ScenRow> parse_scen(std::istream& in, const std::string& file, const Grid& grid) {
  TextLines lines(in, file);
  std::string line;
  if (!lines.next(line)) throw InputError(file, 1, 0, "empty scen file (expected 'version 1')");
  {
    std::string v = line;
    while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.pop_back();
    if (v.rfind("version", 0) != 0)
      throw InputError(file, 1, 1, "scen file must start with 'version 1', got '" + TextLines::shorten(line) + "'");
    size_t at = 7;  // after "version"
    while (at < v.size() && (v[at] == ' ' || v[at] == '\t')) ++at;
    const std::string number = v.substr(at);
    if (at == 7 || (number != "1" && number != "1.0"))
      throw InputError(file, 1, static_cast<int>(at) + 1,
                       "unsupported scen version '" + TextLines::shorten(number) +
                           "' (MovingAI scens are 'version 1' or 'version 1.0')");
  }
  std::vector<ScenRow> rows;
  std::vector<int> cols;
  while (lines.next(line)) {
    if (line.empty()) continue;
    auto f = split_tabs(line, cols);
    int ln = lines.number();
    if (f.size() != 9)
      throw InputError(file, ln, 1, "expected 9 tab-separated fields, got " + std::to_string(f.size()));
    int w = scen_int(f[2], file, ln, cols[2], "map width");
    int h = scen_int(f[3], file, ln, cols[3], "map height");
    if (w != grid.width || h != grid.height)
      throw InputError(file, ln, cols[2],
                       "scen says the map is " + std::to_string(w) + "x" + std::to_string(h) +
                           " (width x height) but " + grid.name + " is " + std::to_string(grid.width) + "x" +
                           std::to_string(grid.height));
    ScenRow r;
    r.start_col = scen_int(f[4], file, ln, cols[4], "start x");
    r.start_row = scen_int(f[5], file, ln, cols[5], "start y");
    r.goal_col = scen_int(f[6], file, ln, cols[6], "goal x");
    r.goal_row = scen_int(f[7], file, ln, cols[7], "goal y");
    r.line = ln;
    rows.push_back(r);
  }
  return rows;
}

Instance make_instance(Grid grid, const std::vector<ScenRow>& rows, int k, const std::string& scen_path) {
  if (k <= 0) throw InputError(scen_path, 0, 0, "the number of agents must be at least 1, got " + std::to_string(k));
  if (k > static_cast<int>(rows.size()))
    throw InputError(scen_path, 0, 0,
                     "asked for " + std::to_string(k) + " agents but the scen file has only " +
                         std::to_string(rows.size()) + " rows");
  Instance inst;
  for (int i = 0; i < k; ++i) {
    const ScenRow& r = rows[i];
    if (!grid.in_bounds(r.start_row, r.start_col))
      throw InputError(scen_path, r.line, 0,
                       "agent " + std::to_string(i) + ": start (x " + std::to_string(r.start_col) + ", y " +
                           std::to_string(r.start_row) + ") is outside the map");
    if (!grid.in_bounds(r.goal_row, r.goal_col))
      throw InputError(scen_path, r.line, 0,
                       "agent " + std::to_string(i) + ": goal (x " + std::to_string(r.goal_col) + ", y " +
                           std::to_string(r.goal_row) + ") is outside the map");
    inst.starts.push_back(grid.cell(r.start_row, r.start_col));
    inst.goals.push_back(grid.cell(r.goal_row, r.goal_col));
    inst.scen_lines.push_back(r.line);
  }
  inst.grid = std::move(grid);
  inst.scen_path = scen_path;
  inst.map_path = inst.grid.name;
  check_instance(inst);
  return inst;
}

void check_instance(const Instance& inst) {
  const Grid& g = inst.grid;
  const std::string& file = inst.scen_path;
  auto line_of = [&](int i) { return i < static_cast<int>(inst.scen_lines.size()) ? inst.scen_lines[i] : 0; };
  if (inst.starts.size() != inst.goals.size() || inst.starts.empty())
    throw InputError(file, 0, 0, "an instance needs at least one agent and as many goals as starts");
  std::unordered_map<int, int> start_of, goal_of;
  for (int i = 0; i < inst.agents(); ++i) {
    int s = inst.starts[i], t = inst.goals[i];
    if (s < 0 || s >= g.cells())
      throw InputError(file, line_of(i), 0, "agent " + std::to_string(i) + ": start is outside the map");
    if (t < 0 || t >= g.cells())
      throw InputError(file, line_of(i), 0, "agent " + std::to_string(i) + ": goal is outside the map");
    if (!g.free[s])
      throw InputError(file, line_of(i), 0,
                       "agent " + std::to_string(i) + ": start " + where(g, s) + " is a blocked cell");
    if (!g.free[t])
      throw InputError(file, line_of(i), 0,
                       "agent " + std::to_string(i) + ": goal " + where(g, t) + " is a blocked cell");
    auto [it, fresh] = start_of.emplace(s, i);
    if (!fresh)
      throw InputError(
          file, line_of(i), 0,
          "agents " + std::to_string(it->second) + " and " + std::to_string(i) + " have the same start " + where(g, s));
    auto [jt, fresh2] = goal_of.emplace(t, i);
    if (!fresh2)
      throw InputError(
          file, line_of(i), 0,
          "agents " + std::to_string(jt->second) + " and " + std::to_string(i) + " have the same goal " + where(g, t));
  }
  auto comp = components(g);
  for (int i = 0; i < inst.agents(); ++i)
    if (comp[inst.starts[i]] != comp[inst.goals[i]])
      throw InputError(file, line_of(i), 0,
                       "agent " + std::to_string(i) + ": goal " + where(g, inst.goals[i]) +
                           " is unreachable from start " + where(g, inst.starts[i]));
}

Instance load_instance(const std::string& map_path, const std::string& scen_path, int k) {
  Grid g = load_map(map_path);
  std::error_code ec;
  if (std::filesystem::is_directory(scen_path, ec)) throw InputError(scen_path, 0, 0, "is a folder, not a scen file");
  std::ifstream in(scen_path, std::ios::binary);
  if (!in) throw InputError(scen_path, 0, 0, "cannot open scen file");
  auto rows = parse_scen(in, scen_path, g);
  return make_instance(std::move(g), rows, k, scen_path);
}

}  // namespace weecbs
