#pragma once
// Errors for bad user input: they name the file, line and column so users can fix the file.
#include <stdexcept>
#include <string>

namespace weecbs {

struct InputError : std::runtime_error {
  std::string file;
  int line = 0;    // 1-based; 0 when the error is about the whole file
  int column = 0;  // 1-based; 0 when unknown

  InputError(std::string file_, int line_, int column_, const std::string& what)
      : std::runtime_error(format(file_, line_, column_, what)), file(std::move(file_)), line(line_), column(column_) {}

  static std::string format(const std::string& f, int l, int c, const std::string& what) {
    std::string s = f.empty() ? std::string("<input>") : f;
    if (l > 0) s.append(":").append(std::to_string(l));
    if (l > 0 && c > 0) s.append(":").append(std::to_string(c));
    return s.append(": ").append(what);
  }
};

// Bad options (flags, weights) that are not tied to a file.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace weecbs
