# The `weecbs` CLI built for the browser (main not run at load: the benchmark page writes the
# instance into the wasm FS and calls callMain), used by scripts/bench-web.sh --variants to
# time the solver's wasm under other compile flags (-O2 / -O3, wasm / JS / no exception
# catching) in Chromium against the native CLI. Not part of the page or of the tests.
cmake_minimum_required(VERSION 3.20)
project(weecbs_wasm_cli LANGUAGES C CXX)
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "configure with emcmake (scripts/bench-web.sh does)")
endif()
get_filename_component(WEECBS_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
list(APPEND CMAKE_MODULE_PATH "${WEECBS_ROOT}/cmake")
set(WEECBS_BUILD_VIEWER OFF CACHE BOOL "" FORCE)
set(WEECBS_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(WEECBS_BUILD_BENCH OFF CACHE BOOL "" FORCE)
include(WeecbsOptions)
add_subdirectory("${WEECBS_ROOT}/core" core)

add_executable(weecbs-cli "${WEECBS_ROOT}/core/cli/main.cpp")
target_link_libraries(weecbs-cli PRIVATE weecbs_cli_lib weecbs_flags)
set_target_properties(weecbs-cli PROPERTIES SUFFIX ".js")
target_link_options(weecbs-cli PRIVATE
  "SHELL:-s ENVIRONMENT=web" "SHELL:-s INVOKE_RUN=0" "SHELL:-s EXIT_RUNTIME=0" "SHELL:-s FORCE_FILESYSTEM=1"
  "SHELL:-s EXPORTED_RUNTIME_METHODS=callMain,FS" "SHELL:-s ALLOW_MEMORY_GROWTH=1"
  "SHELL:-s INITIAL_MEMORY=64MB" "SHELL:-s TOTAL_STACK=8MB")
set_property(TARGET weecbs-cli PROPERTY RULE_LAUNCH_LINK "${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs")
