#include "weecbs/paths_io.hpp"

#include <cctype>

#include "text_lines.hpp"
#include "weecbs/error.hpp"

namespace weecbs {

void write_paths(std::ostream& out, const Grid& g, const std::vector<PathRef>& paths) {
  for (size_t i = 0; i < paths.size(); ++i) {
    out << "Agent " << i << ":";
    for (int t = 0; t < paths[i].size; ++t)
      out << (t ? "->" : " ") << "(" << g.row(paths[i].cells[t]) << "," << g.col(paths[i].cells[t]) << ")";
    out << "\n";
  }
}

std::vector<std::vector<int>> read_paths(std::istream& in, const std::string& file, const Grid& g, int k) {
  TextLines lines(in, file);
  std::vector<std::vector<int>> paths(static_cast<size_t>(k));
  std::vector<char> seen(static_cast<size_t>(k), 0);
  std::string line;
  while (lines.next(line)) {
    const int ln = lines.number();
    size_t i = 0;
    auto col = [&] { return static_cast<int>(i) + 1; };
    auto skip_ws = [&] {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    };
    auto number = [&](const char* what) {
      skip_ws();
      bool neg = i < line.size() && line[i] == '-';
      if (neg) ++i;
      if (i >= line.size() || !std::isdigit(static_cast<unsigned char>(line[i])))
        throw InputError(file, ln, col(), std::string("expected ") + what);
      long long v = 0;
      while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) {
        v = v * 10 + (line[i++] - '0');
        if (v > (1 << 30)) throw InputError(file, ln, col(), std::string(what) + " is too large");
      }
      return static_cast<int>(neg ? -v : v);
    };
    auto expect = [&](char ch) {
      skip_ws();
      if (i >= line.size() || line[i] != ch) throw InputError(file, ln, col(), std::string("expected '") + ch + "'");
      ++i;
    };
    skip_ws();
    if (i == line.size()) continue;
    if (line.compare(i, 5, "Agent") != 0) throw InputError(file, ln, col(), "expected 'Agent <i>:'");
    i += 5;
    const int a = number("an agent number");
    if (a < 0 || a >= k)
      throw InputError(file, ln, col(), "agent " + std::to_string(a) + " is not in 0.." + std::to_string(k - 1));
    if (seen[a]) throw InputError(file, ln, col(), "agent " + std::to_string(a) + " appears twice");
    seen[a] = 1;
    expect(':');
    while (true) {
      skip_ws();
      if (i == line.size()) break;
      expect('(');
      const int r = number("a row");
      expect(',');
      const int c = number("a column");
      expect(')');
      if (!g.in_bounds(r, c))
        throw InputError(file, ln, col(),
                         "cell (" + std::to_string(r) + "," + std::to_string(c) + ") is outside the map");
      paths[a].push_back(g.cell(r, c));
      skip_ws();
      if (i + 1 < line.size() + 1 && line.compare(i, 2, "->") == 0) i += 2;
    }
    if (paths[a].empty()) throw InputError(file, ln, col(), "agent " + std::to_string(a) + " has an empty path");
  }
  for (int a = 0; a < k; ++a)
    if (!seen[a])
      throw InputError(file, lines.number(), 0,
                       "no path for agent " + std::to_string(a) + " (expected " + std::to_string(k) + " agents)");
  return paths;
}

}  // namespace weecbs
