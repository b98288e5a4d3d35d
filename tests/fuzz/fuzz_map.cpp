// Fuzz target: the MovingAI map parser. Every input either parses into a consistent grid
// or throws InputError naming the file; anything else (another exception, a crash, UB, a
// leak, a huge allocation) is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "fuzz_check.hpp"
#include "weecbs/error.hpp"
#include "weecbs/grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const weecbs::Grid g = weecbs::parse_map(in, "fuzz.map");
    FUZZ_CHECK(g.width >= 1 && g.height >= 1);
    FUZZ_CHECK(g.free.size() == static_cast<size_t>(g.cells()));
    FUZZ_CHECK(g.adj_begin.size() == static_cast<size_t>(g.cells()) + 1);
    FUZZ_CHECK(g.adj_begin.back() == static_cast<int32_t>(g.adj.size()));
    for (int c = 0; c < g.cells(); ++c) {
      FUZZ_CHECK(g.adj_begin[c] <= g.adj_begin[c + 1]);
      FUZZ_CHECK(g.adj_begin[c + 1] - g.adj_begin[c] <= 4);
      for (int i = g.adj_begin[c]; i < g.adj_begin[c + 1]; ++i) {
        FUZZ_CHECK(g.free[c] && g.is_free(g.adj[i]));
        FUZZ_CHECK(g.adjacent(c, g.adj[i]));
      }
    }
  } catch (const weecbs::InputError& e) {
    FUZZ_CHECK(fuzz::names_file(e.what(), "fuzz.map"));
  }
  return 0;
}
