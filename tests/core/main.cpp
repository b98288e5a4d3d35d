#define CATCH_CONFIG_MAIN
// Catch's implementation compiles std::regex; under the sanitizers (build-asan) GCC 12 warns in
// libstdc++'s <regex>/<functional> (-Wmaybe-uninitialized on std::function inside the regex
// states). Third-party code: silenced at this include only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <catch2/catch.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
