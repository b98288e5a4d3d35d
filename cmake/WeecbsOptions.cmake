# Build options and compiler settings shared by every target.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WEECBS_BUILD_VIEWER "Build the ImGui viewer" ON)
option(WEECBS_BUILD_TESTS "Build the tests" ON)
option(WEECBS_BUILD_BENCH "Build the benchmarks" ON)
option(WEECBS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WEECBS_FUZZ "Build the libFuzzer targets tests/fuzz (clang only; implies WEECBS_SANITIZE)" OFF)
option(WEECBS_NO_HOOKS "Compile the solver without observer hooks (cost measurements only)" OFF)
# The MovingAI benchmark (maps/, scen-random/, scen-even/) is read in place, never copied:
# -DWEECBS_BENCH_DIR, else $WEECBS_BENCH_DIR, else ../shared/mapf-bench next to the checkout.
set(_bench_default "")
foreach(_cand "$ENV{WEECBS_BENCH_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/../shared/mapf-bench" "/work/shared/mapf-bench")
  if(_cand AND EXISTS "${_cand}/maps" AND _bench_default STREQUAL "")
    get_filename_component(_bench_default "${_cand}" ABSOLUTE)
  endif()
endforeach()
set(WEECBS_BENCH_DIR "${_bench_default}" CACHE PATH "MovingAI benchmark folder (maps/, scen-random/, scen-even/)")
if(NOT WEECBS_BENCH_DIR OR NOT EXISTS "${WEECBS_BENCH_DIR}/maps")
  message(WARNING "MovingAI benchmark data not found: tests that read it will fail. "
                  "Set -DWEECBS_BENCH_DIR=/path/to/mapf-bench (see README).")
endif()

# Warnings and optimisation for the project's own targets only.
add_library(weecbs_flags INTERFACE)
target_compile_options(weecbs_flags INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
  $<$<AND:$<CONFIG:Release>,$<CXX_COMPILER_ID:GNU,Clang>>:-O3>)
if(WEECBS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WEECBS_FUZZ needs clang with libFuzzer (Debian: clang-14 libclang-rt-14-dev): "
                        "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 (scripts/fuzz.sh does this)")
  endif()
  set(WEECBS_SANITIZE ON)  # the fuzzers run under ASan + UBSan; every project target gets coverage
  target_compile_options(weecbs_flags INTERFACE -fsanitize=fuzzer-no-link -g)
endif()
if(WEECBS_SANITIZE)
  target_compile_options(weecbs_flags INTERFACE -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(weecbs_flags INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()
if(WEECBS_NO_HOOKS)
  target_compile_definitions(weecbs_flags INTERFACE WEECBS_NO_HOOKS=1)
endif()
