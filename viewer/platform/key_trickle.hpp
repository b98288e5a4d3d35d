// Key events at most one change per key per frame. Dear ImGui 1.86 (Debian's) keeps key
// *state*: its SDL2 backend sets io.KeysDown[key] on each event, so a key pressed and released
// between two frames (a quick tap during a slow frame, a loaded machine, a scripted press) ends
// the frame up and IsKeyPressed never sees it. The trickle hands a key's second change of a
// frame (and every later event of that key) to the next frame, in order, as ImGui 1.87's input
// queue does. Other events pass at once.
#pragma once

#include <SDL.h>

#include <bitset>
#include <vector>

namespace weecbs::platform {

class KeyTrickle {
 public:
  // Feeds this frame's events: first the ones held back last frame, then `poll`'s (an
  // SDL_PollEvent). `feed(e)` gets each event that belongs to this frame.
  template <class Poll, class Feed>
  void frame(Poll&& poll, Feed&& feed) {
    changed_.reset();
    held_.swap(next_);
    next_.clear();
    for (const SDL_Event& e : held_) pass(e, feed);
    held_.clear();
    SDL_Event e;
    while (poll(&e)) pass(e, feed);
  }

  size_t held() const { return next_.size(); }  // events waiting for the next frame

 private:
  template <class Feed>
  void pass(const SDL_Event& e, Feed& feed) {
    if (e.type == SDL_KEYDOWN || e.type == SDL_KEYUP) {
      const auto code = static_cast<size_t>(e.key.keysym.scancode);
      if (code < changed_.size()) {
        if (changed_.test(code)) {  // this key already changed this frame: keep the order
          next_.push_back(e);
          return;
        }
        // An auto-repeat (down while down) leaves the key's state as it is: not a change.
        if (!(e.type == SDL_KEYDOWN && e.key.repeat)) changed_.set(code);
      }
    }
    feed(e);
  }

  std::bitset<SDL_NUM_SCANCODES> changed_;
  std::vector<SDL_Event> held_, next_;
};

}  // namespace weecbs::platform
