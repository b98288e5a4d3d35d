#include "files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "weecbs/atomic_file.hpp"

#ifdef __EMSCRIPTEN__
#include <emscripten.h>
#else
#include <unistd.h>
#endif

namespace weecbs::platform {

bool write_file_atomic(const std::string& path, std::string_view bytes, std::string* error) {
  auto fail = [&](const char* what) {
    if (error) *error = std::string(what) + " " + path + ": " + std::strerror(errno);
    return false;
  };
  const std::string tmp = atomic_temp_path(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return fail("cannot create");
  const bool wrote = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const bool closed = std::fclose(f) == 0;
  if (!wrote || !closed) {
    discard_atomic(tmp, path);
    return fail("cannot write");
  }
  if (!commit_atomic(tmp, path)) return fail("cannot rename onto");
  return true;
}

#ifdef __EMSCRIPTEN__
// web/weecbs.js defines Module.weecbsDownload(name, bytes): a Blob over this HEAPU8 view.
// JavaScript below: clang-format would break it (=== and regex literals).
// clang-format off
EM_JS(int, weecbs_js_download, (const char* name, const char* data, int len), {
  if (!Module.weecbsDownload) return 0;
  Module.weecbsDownload(UTF8ToString(name), HEAPU8.subarray(data, data + len));
  return 1;
});
// clang-format on
#endif

bool save_file(const std::string& name, std::string_view bytes) {
#ifdef __EMSCRIPTEN__
  return weecbs_js_download(name.c_str(), bytes.data(), static_cast<int>(bytes.size())) != 0;
#else
  std::string error;
  if (!write_file_atomic(name, bytes, &error)) {
    std::fprintf(stderr, "weecbs-viewer: %s\n", error.c_str());
    return false;
  }
  std::fprintf(stderr, "weecbs-viewer: wrote %s\n", name.c_str());
  return true;
#endif
}

}  // namespace weecbs::platform
