#pragma once
// Shared by the fuzz targets: an invariant check that aborts (libFuzzer and the replay
// driver both report an abort as a crash, with the message).
#include <cstdio>
#include <cstdlib>
#include <string>

#define FUZZ_CHECK(cond)                                                                     \
  do {                                                                                       \
    if (!(cond)) {                                                                           \
      std::fprintf(stderr, "%s:%d: fuzz invariant failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                          \
    }                                                                                        \
  } while (0)

namespace fuzz {

// A message a user can act on: names the file it is about and says something.
inline bool names_file(const std::string& what, const std::string& file) {
  return what.rfind(file, 0) == 0 && what.size() > file.size() + 3;
}

}  // namespace fuzz
