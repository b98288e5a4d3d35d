#pragma once
// Line reader shared by the map, scen and paths parsers: strips CR (Windows files),
// counts lines, and refuses binary content and absurdly long lines with a clear message.
#include <istream>
#include <string>

#include "weecbs/error.hpp"

namespace weecbs {

class TextLines {
 public:
  TextLines(std::istream& in, std::string file) : in_(in), file_(std::move(file)) {}

  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() > kMaxLine)
      throw InputError(file_, number_, 0, "line is longer than " + std::to_string(kMaxLine) + " characters");
    for (size_t i = 0; i < line.size(); ++i) {
      unsigned char ch = static_cast<unsigned char>(line[i]);
      if (ch == 0 || (ch < 32 && ch != '\t'))
        throw InputError(file_, number_, static_cast<int>(i) + 1,
                         "binary or control character " + describe(line[i]) + " (is this a text file?)");
    }
    return true;
  }
  int number() const { return number_; }
  const std::string& file() const { return file_; }

  static std::string describe(char ch) {
    unsigned char u = static_cast<unsigned char>(ch);
    if (u >= 33 && u < 127) return std::string("'") + ch + "'";
    const char* hex = "0123456789abcdef";
    return std::string("0x") + hex[u >> 4] + hex[u & 15];
  }
  static std::string shorten(const std::string& s) { return s.size() > 40 ? s.substr(0, 40) + "..." : s; }

 private:
  static constexpr size_t kMaxLine = 1 << 16;
  std::istream& in_;
  std::string file_;
  int number_ = 0;
};

}  // namespace weecbs
