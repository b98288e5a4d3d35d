// Fuzz target: the MovingAI scen parser and the instance checks, on a fixed 8x6 map.
// Every input either gives a checked instance or throws InputError naming the scen file.
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "fuzz_check.hpp"
#include "weecbs/error.hpp"
#include "weecbs/instance.hpp"

namespace {

const weecbs::Grid& fixed_map() {
  static const weecbs::Grid g =
      weecbs::grid_from_rows({"........", ".@@..@..", ".@...@..", "....@@@.", "@@......", "..@....."}, "fuzz.map");
  return g;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const weecbs::Grid& g = fixed_map();
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto rows = weecbs::parse_scen(in, "fuzz.scen", g);
    // all rows, then the first one only (the CLI's -k picks a prefix)
    for (int k : {static_cast<int>(rows.size()), 1}) {
      try {
        const weecbs::Instance inst = weecbs::make_instance(g, rows, k, "fuzz.scen");
        FUZZ_CHECK(inst.agents() == k);
        for (int i = 0; i < k; ++i) FUZZ_CHECK(inst.grid.is_free(inst.starts[i]) && inst.grid.is_free(inst.goals[i]));
      } catch (const weecbs::InputError& e) {
        FUZZ_CHECK(fuzz::names_file(e.what(), "fuzz.scen"));
      }
    }
  } catch (const weecbs::InputError& e) {
    FUZZ_CHECK(fuzz::names_file(e.what(), "fuzz.scen"));
  }
  return 0;
}
