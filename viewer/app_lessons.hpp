// Lessons as app actions (docs/lessons.md): opening a step puts the app into its state
// through the App's public actions (the step's instance, k and flags solve as a shareable
// link does; when the run is there its node, time, search, pop, panel and highlights are
// applied), questions are answered by a choice or by clicking the agent / cell / CT node,
// progress goes to the settings store ("lessons"). The panel is views/lessons_view.cpp.
#pragma once

#include "platform/host.hpp"

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace weecbs::viewer {

class App;
struct Options;

// Loads the course; --lesson ID / --lesson-step N open a step (false with the app's error
// set when the lesson or step does not exist).
bool lessons_init(App& app, const Options& options, const platform::Host& host);
// Opens step `step` (0-based) of lesson `lesson` (an index into the course).
bool open_lesson_step(App& app, int lesson, int step);
bool open_lesson_step(App& app, const std::string& id, int step);
// Each frame, before the other panels: finishes a step whose run arrived, tells clicks that
// answer a question, Page Up / Page Down, and draws the panel when it is shown (docked top
// left over the Inspector's place while a step is open, beside the Open panel at the start).
void lessons_frame(App& app);
// The Inspector and Stats make room under the docked panel.
bool lessons_docked(const App& app);
float lessons_share();  // the docked panel's share of the left column's height
// "#lesson=ID&step=N" (N 1-based): is `text` a lesson link, and open it.
bool is_lesson_link(const std::string& text);
bool open_lesson_link(App& app, const std::string& text);
std::string lesson_link_of(const App& app);  // "" when no step is open
// The page's "lesson ..." commands: "next", "back", "answer N", "open ID N", "course".
bool lesson_command(App& app, const std::string& arg);
// "lesson" for state_json(): null, or {id, title, step (1-based), steps, pending, question{...}, error, progress}.
nlohmann::ordered_json lessons_state(const App& app);

}  // namespace weecbs::viewer
