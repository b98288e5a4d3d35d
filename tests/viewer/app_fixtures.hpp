// Shared set-up of the viewer tests that drive the whole App headlessly: a host that keeps
// saved files and settings in memory and counts textures and screenshots, scripted options,
// and the centre of a named widget (views/probe.hpp) to click.
#pragma once

#include "options.hpp"
#include "platform/host.hpp"
#include "views/probe.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace fixtures {

struct TestHost {
  std::map<std::string, std::string> saved, settings;
  int textures = 0, screenshots = 0;
  weecbs::platform::Host host() {
    weecbs::platform::Host h;
    h.save_file = [this](const std::string& n, std::string_view b) {
      saved[n] = std::string(b);
      return true;
    };
    h.request_screenshot = [this](const std::string&) { ++screenshots; };
    h.create_texture = [this](int, int, const uint32_t*) {
      ++textures;
      return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(100 + textures));
    };
    h.destroy_texture = [this](ImTextureID) { --textures; };
    h.load_setting = [this](const std::string& k) { return settings[k]; };
    h.store_setting = [this](const std::string& k, const std::string& v) { settings[k] = v; };
    return h;
  }
};

// Options of a scripted run: jobs run to the end at once.
inline weecbs::viewer::Options scripted() {
  weecbs::viewer::Options o;
  o.frames = 1;
  return o;
}

// The centre of the widget a view registered under `name` in the last frame.
inline ImVec2 centre(const char* name) {
  const auto& p = weecbs::viewer::probes();
  const auto it = p.find(name);
  REQUIRE(it != p.end());
  return ImVec2((it->second.min.x + it->second.max.x) / 2, (it->second.min.y + it->second.max.y) / 2);
}

}  // namespace fixtures
