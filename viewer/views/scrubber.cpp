#include "views/scrubber.hpp"

#include "views/probe.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace weecbs::viewer {

void advance_playback(Run& run, double dt) {
  Playback& p = run.playback;
  if (!p.playing) return;
  const double end = run.node_detail().makespan;
  double& t = run.cursor.t;
  t += dt * p.speed;
  if (t >= end) {
    if (p.loop && end > 0)
      t = std::fmod(t, end);
    else
      t = end, p.playing = false;
  }
}

void step_time(Run& run, int steps) {
  run.playback.playing = false;
  const double end = run.node_detail().makespan;
  double t = steps > 0 ? std::floor(run.cursor.t + 1e-9) : std::ceil(run.cursor.t - 1e-9);
  run.cursor.t = std::clamp(t + steps, 0.0, end);
}

void draw_scrubber(Run& run) {
  const double end = run.node_detail().makespan;
  Playback& p = run.playback;
  if (ImGui::Button("|<")) run.cursor.t = 0, p.playing = false;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("first step (Home on the map)");
  ImGui::SameLine();
  if (ImGui::Button("<")) step_time(run, -1);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("step back (, key)");
  ImGui::SameLine();
  if (ImGui::Button(p.playing ? "Pause" : "Play", ImVec2(ImGui::GetFontSize() * 3.5f, 0))) {
    if (!p.playing && run.cursor.t >= end) run.cursor.t = 0;
    p.playing = !p.playing;
  }
  probe("play");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("play / pause (space)");
  ImGui::SameLine();
  if (ImGui::Button(">")) step_time(run, +1);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("step forward (. key)");
  ImGui::SameLine();
  if (ImGui::Button(">|")) run.cursor.t = end, p.playing = false;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5);
  float speed = static_cast<float>(p.speed);
  if (ImGui::DragFloat("##speed", &speed, 0.05f, 0.1f, 50.0f, "%.1f steps/s", ImGuiSliderFlags_Logarithmic))
    p.speed = speed;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("playback speed (drag)");
  ImGui::SameLine();
  ImGui::Checkbox("loop", &p.loop);
  ImGui::SameLine();
  float t = static_cast<float>(run.cursor.t);
  ImGui::SetNextItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x));
  char label[64];
  std::snprintf(label, sizeof label, "t = %.2f / %d", run.cursor.t, static_cast<int>(end));
  if (ImGui::SliderFloat("##t", &t, 0.0f, static_cast<float>(std::max(end, 1e-3)), label)) {
    run.cursor.t = std::clamp(static_cast<double>(t), 0.0, end);
    p.playing = false;
  }
  probe("time_slider");
}

}  // namespace weecbs::viewer
