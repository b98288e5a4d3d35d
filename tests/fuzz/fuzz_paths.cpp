// Fuzz target: the paths reader (`weecbs validate --paths`) and the validator behind it, on
// a fixed 8x6 map. The first byte picks the number of agents (1-4), the rest is the file.
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "fuzz_check.hpp"
#include "weecbs/error.hpp"
#include "weecbs/grid.hpp"
#include "weecbs/paths_io.hpp"
#include "weecbs/validate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const weecbs::Grid g =
      weecbs::grid_from_rows({"........", ".@@..@..", ".@...@..", "....@@@.", "@@......", "..@....."}, "fuzz.map");
  if (size == 0) return 0;
  const int k = 1 + data[0] % 4;
  // agents i: start (0, i) -> goal (5, 7 - i)
  std::vector<int> starts, goals;
  for (int i = 0; i < k; ++i) starts.push_back(g.cell(0, i)), goals.push_back(g.cell(5, 7 - i));
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    const auto paths = weecbs::read_paths(in, "fuzz.txt", g, k);
    FUZZ_CHECK(static_cast<int>(paths.size()) == k);
    for (const auto& p : paths) {
      FUZZ_CHECK(!p.empty());
      for (int c : p) FUZZ_CHECK(c >= 0 && c < g.cells());
    }
    const weecbs::ValidationReport r = weecbs::validate_solution(g, starts, goals, paths, int64_t{7}, int64_t{3}, 1.5);
    FUZZ_CHECK(r.ok == r.errors.empty());
    FUZZ_CHECK(r.cost >= 0);
  } catch (const weecbs::InputError& e) {
    FUZZ_CHECK(fuzz::names_file(e.what(), "fuzz.txt"));
  }
  return 0;
}
