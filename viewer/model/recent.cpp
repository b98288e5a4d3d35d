#include "model/recent.hpp"

#include <algorithm>
#include <sstream>

namespace weecbs::viewer {

void RecentFiles::add(const std::string& path) {
  if (path.empty()) return;
  remove(path);
  items.insert(items.begin(), path);
  if (items.size() > kMax) items.resize(kMax);
}

void RecentFiles::remove(const std::string& path) {
  items.erase(std::remove(items.begin(), items.end(), path), items.end());
}

std::string RecentFiles::text() const {
  std::string s;
  for (const std::string& p : items) s += p + "\n";
  return s;
}

void RecentFiles::parse(const std::string& text) {
  items.clear();
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line) && items.size() < kMax) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && std::find(items.begin(), items.end(), line) == items.end()) items.push_back(line);
  }
}

}  // namespace weecbs::viewer
