#include "model/solver_flags.hpp"

#include <sstream>

namespace weecbs::viewer {

std::vector<std::string> split_flags(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) out.push_back(tok);
  return out;
}

}  // namespace weecbs::viewer
