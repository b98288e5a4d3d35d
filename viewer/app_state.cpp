// state_json(): the app's state as JSON for window.weecbsState() (browser tests) and for
// debugging. Only plain reads; safe between frames.
#include "app.hpp"
#include "app_lessons.hpp"

#include "json_text.hpp"
#include "views/probe.hpp"

namespace weecbs::viewer {

std::string App::state_json() const {
  JsonObject o;
  o.num("frame", static_cast<double>(state_.frame));
  o.str("status", state_.status);
  o.str("error", state_.error);
  const Run* run = active_run();
  if (run && run->cursor.node >= 0)
    o.num("selected_node", run->cursor.node);
  else if (state_.pending_node)
    o.num("selected_node", static_cast<double>(*state_.pending_node));
  else
    o.raw("selected_node", "null");
  o.num("time", run ? run->cursor.t : state_.pending_time.value_or(0.0));
  o.raw("solving", state_.job ? "true" : "false");
  if (state_.job) {
    const JobProgress p = state_.job->progress();
    JsonObject j;
    j.str("title", state_.job->title());
    j.str("phase", p.phase);
    j.num("elapsed", p.elapsed);
    j.num("hl_generated", static_cast<double>(p.stats.hl_generated));
    j.num("ll_calls", static_cast<double>(p.stats.ll_calls));
    o.raw("job", j.text());
  }
  o.num("runs", static_cast<double>(state_.runs.size()));
  o.num("active", state_.active);
  if (run) {
    const TraceData& d = *run->data;
    JsonObject r;
    r.str("label", run->label);
    r.str("origin", run->origin == RunOrigin::Solve ? "solve" : "trace");
    r.str("source", run->source_path);
    r.str("result", d.finished ? to_string(d.result.status) : "unfinished");
    r.num("cost", static_cast<double>(d.result.stats.cost));
    r.num("lb", static_cast<double>(d.result.stats.lb));
    r.num("agents", d.agents());
    r.num("nodes", run->nodes());
    r.num("expansions", static_cast<double>(d.expansions.size()));
    r.num("solution_node", d.solution_node);
    r.num("selected_node", run->cursor.node);
    r.num("time", run->cursor.t);
    r.num("agent", run->cursor.agent);
    r.num("search", run->cursor.search);
    r.num("pop", static_cast<double>(run->cursor.pop));
    r.raw("playing", run->playback.playing ? "true" : "false");
    r.num("makespan", run->detail.makespan);
    r.num("conflicts", static_cast<double>(run->detail.conflicts.size()));
    r.num("visible_nodes", run->layout.visible_count);
    r.raw("has_trace_json", run->trace_json.empty() ? "false" : "true");
    o.raw("run", r.text());
  } else {
    o.raw("run", "null");
  }
  std::string bundled = "[";
  for (size_t i = 0; i < state_.bundled.size(); ++i) {
    if (i) bundled += ',';
    bundled += json_quote(state_.bundled[i].name);
  }
  o.raw("bundled", bundled + "]");
  std::string recent = "[";
  for (size_t i = 0; i < state_.recent.items.size(); ++i) {
    if (i) recent += ',';
    recent += json_quote(state_.recent.items[i]);
  }
  o.raw("recent", recent + "]");
  std::string analysis;
  analysis_state_json(analysis);
  o.raw("analysis", analysis);
  o.raw("lesson", lessons_state_json(*this));
  JsonObject ui;
  for (const auto& [name, rect] : probes()) {
    JsonObject b;
    b.num("x", rect.min.x);
    b.num("y", rect.min.y);
    b.num("w", rect.max.x - rect.min.x);
    b.num("h", rect.max.y - rect.min.y);
    ui.raw(name, b.text());
  }
  o.raw("ui", ui.text());
  if (ImGui::GetCurrentContext()) {  // may run between frames: only read the IO
    const ImGuiIO& io = ImGui::GetIO();
    JsonObject display;
    display.num("w", io.DisplaySize.x);
    display.num("h", io.DisplaySize.y);
    display.num("fb_scale", io.DisplayFramebufferScale.x);
    o.raw("display", display.text());
  }
  return o.text();
}

}  // namespace weecbs::viewer
