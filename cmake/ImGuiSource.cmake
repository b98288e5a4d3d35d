# Dear ImGui 1.86 built from Debian's source package (scripts/fetch-imgui-source.sh), one tree
# for native and wasm so both behave the same. Defines the static library `weecbs_imgui`:
# core + demo + SDL2 and OpenGL3 backends, with 32-bit indices (ImDrawIdx = unsigned int) so a
# draw list over 65,535 vertices works on WebGL too.
include_guard(GLOBAL)

if(DEFINED ENV{WEECBS_CACHE})
  set(_weecbs_cache "$ENV{WEECBS_CACHE}")
else()
  set(_weecbs_cache "$ENV{HOME}/.cache/weecbs")
endif()

# Default: the path the fetch script recorded, else any imgui-* tree in the cache.
set(_imgui_default "")
if(EXISTS "${_weecbs_cache}/src/imgui.path")
  file(STRINGS "${_weecbs_cache}/src/imgui.path" _imgui_default LIMIT_COUNT 1)
endif()
if(NOT _imgui_default OR NOT EXISTS "${_imgui_default}/imgui.cpp")
  file(GLOB _imgui_trees LIST_DIRECTORIES true "${_weecbs_cache}/src/imgui-*")
  list(SORT _imgui_trees)
  list(POP_BACK _imgui_trees _imgui_default)
endif()
set(WEECBS_IMGUI_DIR "${_imgui_default}" CACHE PATH
    "Dear ImGui 1.86 source tree (from scripts/fetch-imgui-source.sh)")
# A configure that ran before the fetch cached a bad path: take the fetched tree once it exists.
if(NOT EXISTS "${WEECBS_IMGUI_DIR}/imgui.cpp" AND EXISTS "${_imgui_default}/imgui.cpp")
  set(WEECBS_IMGUI_DIR "${_imgui_default}" CACHE PATH
      "Dear ImGui 1.86 source tree (from scripts/fetch-imgui-source.sh)" FORCE)
endif()

set(_imgui_sources
  imgui.cpp imgui_draw.cpp imgui_tables.cpp imgui_widgets.cpp
  backends/imgui_impl_sdl.cpp backends/imgui_impl_opengl3.cpp)
foreach(_f IN LISTS _imgui_sources)
  if(NOT WEECBS_IMGUI_DIR OR NOT EXISTS "${WEECBS_IMGUI_DIR}/${_f}")
    message(FATAL_ERROR
      "Dear ImGui source not found (WEECBS_IMGUI_DIR='${WEECBS_IMGUI_DIR}', missing ${_f}).\n"
      "Run scripts/setup.sh (or scripts/fetch-imgui-source.sh), or pass -DWEECBS_IMGUI_DIR=<tree>.")
  endif()
endforeach()
list(TRANSFORM _imgui_sources PREPEND "${WEECBS_IMGUI_DIR}/")

include(SDL2Target)

add_library(weecbs_imgui STATIC ${_imgui_sources})
# SYSTEM: ImGui's own warnings are not ours to fix.
target_include_directories(weecbs_imgui SYSTEM PUBLIC
  "${WEECBS_IMGUI_DIR}" "${WEECBS_IMGUI_DIR}/backends")
# PUBLIC: every user must agree on the index type, or struct layouts differ.
target_compile_definitions(weecbs_imgui PUBLIC "ImDrawIdx=unsigned int")
if(EMSCRIPTEN)
  # WebGL2 == GLES 3.0 ("#version 300 es"); the backend would pick ES2/WebGL1 by default.
  target_compile_definitions(weecbs_imgui PUBLIC IMGUI_IMPL_OPENGL_ES3)
else()
  # The backend's bundled gl3w loader dlopens libGL; no GL link needed at build time.
  target_link_libraries(weecbs_imgui PUBLIC ${CMAKE_DL_LIBS})
endif()
target_link_libraries(weecbs_imgui PUBLIC weecbs_sdl2)
set_target_properties(weecbs_imgui PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Third-party code: its warnings (e.g. C++20 enum arithmetic) are noise in our build logs.
target_compile_options(weecbs_imgui PRIVATE -w)
