// The timeline: one block per recognized motion with its duration, the playhead, scrubbing,
// play/pause, replay, loop and playback speed. Clicking a block selects its gesture; dragging a
// block's edge stretches its timing (doodle_reshape.hpp), one undo step per drag.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/model/ui_format.hpp"
#include "app/ui/editor_ui.hpp"

namespace doodle::editor {

namespace {

constexpr float kEdgeGrabPx = 5;  // a press this close to a block's edge stretches it instead of scrubbing

}  // namespace

void draw_timeline_panel(EditorUi& ui, const Rect& area) {
  Document& document = ui.document;
  Playback& playback = document.playback;
  const double duration = document.current_duration();
  ImGui::SetNextWindowPos(ImVec2(area.x, area.y));
  ImGui::SetNextWindowSize(ImVec2(area.w, area.h));
  ImGui::Begin("Timeline", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                        ImGuiWindowFlags_NoBringToFrontOnFocus);
  if (ImGui::Button(playback.playing ? "Pause" : "Play")) document.toggle_play();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Space");
  ImGui::SameLine();
  if (ImGui::Button("Replay")) document.replay();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("R: from the start");
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &playback.loop);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("L");
  ImGui::SameLine();
  // The speed's value beside its slider, not inside it, where the handle covered it.
  ImGui::SetNextItemWidth(110);
  float speed = float(playback.speed);
  if (ImGui::SliderFloat("##speed", &speed, 0.1f, 4.0f, "", ImGuiSliderFlags_Logarithmic)) playback.speed = speed;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("[ slower, ] faster, \\ normal (with a gesture's handles showing, [ and ] size the brush)");
  ImGui::SameLine();
  ImGui::Text("speed %sx", ui_number(playback.speed).c_str());
  ImGui::SameLine();
  ImGui::TextUnformatted(clock_text(playback.time, duration).c_str());
  if (document.playing_live() || document.drawing()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.2f, 0.55f, 0.3f, 1), "live");
  }

  // The track: a ruler to scrub, then the motion blocks.
  // While drawing (and while the live animation plays out) the blocks are the live motions.
  const SceneState& scene = document.scene();
  const bool live = (document.drawing() || document.playing_live()) && document.live().target() == DrawTarget::motion;
  const Recognition& recognition = live ? document.live().recognition() : scene.recognition;
  const auto& motions = recognition.motions;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  ImVec2 origin = ImGui::GetCursorScreenPos();
  float width = std::max(50.0f, ImGui::GetContentRegionAvail().x);
  float ruler_h = 18, block_h = 34;
  float height = ruler_h + block_h + 6;
  ImGui::InvisibleButton("##track", ImVec2(width, height));
  bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  const Animation* animation = document.current_animation();
  double start_time = animation ? animation->start_time() : (motions.empty() ? 0 : motions[0].t0);
  double span = std::max(duration, 0.5);
  if (!motions.empty()) span = std::max(span, motions.back().t1 - start_time);
  auto x_of = [&](double t) { return origin.x + float(t / span) * width; };
  auto t_of = [&](float x) { return std::clamp(double(x - origin.x) / width * span, 0.0, duration); };

  draw->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), IM_COL32(250, 248, 242, 255), 3);
  // Ticks a readable distance apart, however long the doodle (a fixed step hung the editor on a
  // doodle of days: millions of labels a frame).
  const double max_ticks = std::max(1.0, double(width) / 45.0);
  double tick = 3600.0;
  for (double step : {0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 60.0, 120.0, 300.0, 600.0, 1800.0, 3600.0}) {
    if (span / step <= max_ticks) {
      tick = step;
      break;
    }
  }
  for (double t = 0; t <= span + 1e-9 && span / tick <= 2000; t += tick) {
    float x = x_of(t);
    draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + 6), IM_COL32(120, 120, 130, 255));
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", t);
    draw->AddText(ImVec2(x + 2, origin.y + 2), IM_COL32(120, 120, 130, 255), label);
  }
  int clicked_block = -1;
  ImVec2 mouse = ImGui::GetIO().MousePos;
  // A press on a block's edge: which block and edge, for the stretch below.
  int edge_block = -1;
  BlockEdge edge = BlockEdge::end;
  float edge_distance = kEdgeGrabPx;
  for (size_t i = 0; i < motions.size(); ++i) {
    const Motion& m = motions[i];
    float x0 = x_of(m.t0 - start_time), x1 = std::max(x_of(m.t1 - start_time), x0 + 3);
    if (!std::isfinite(x0) || !std::isfinite(x1)) continue;
    ImVec2 a(x0, origin.y + ruler_h), b(x1 - 1, origin.y + ruler_h + block_h);
    bool selected = int(i) == document.selected_motion();
    // Narrow blocks (hundreds of steps) are drawn square: ImGui 1.86 divides by zero rounding
    // corners of a block a few pixels wide.
    float rounding = b.x - a.x >= 12 ? 4.0f : 0.0f;
    draw->AddRectFilled(a, b, motion_color(m.type, selected ? 1.0f : 0.55f), rounding);
    if (selected) draw->AddRect(a, b, IM_COL32(30, 30, 30, 255), rounding, 0, 2);
    std::string name = motion_name(m), seconds = ui_seconds(m.duration());
    draw->PushClipRect(a, b, true);
    draw->AddText(ImVec2(a.x + 4, a.y + 2), IM_COL32(20, 20, 25, 255), name.c_str());
    draw->AddText(ImVec2(a.x + 4, a.y + 17), IM_COL32(40, 40, 50, 255), seconds.c_str());
    draw->PopClipRect();
    if (!live && i < kNamedGestureWidgets) ui.widgets["timeline.block." + std::to_string(i)] = {a.x, a.y, b.x - a.x, b.y - a.y};
    bool over_row = mouse.y >= a.y && mouse.y < b.y;
    // The nearest edge, on its block's side: where two blocks meet, the pointer just inside one
    // takes that one's edge.
    if (hovered && over_row && !live && b.x - a.x > 3 * kEdgeGrabPx) {
      if (mouse.x >= a.x - 1 && std::abs(mouse.x - a.x) <= edge_distance)
        edge_block = int(i), edge = BlockEdge::start, edge_distance = std::abs(mouse.x - a.x);
      if (mouse.x <= b.x + 1 && std::abs(mouse.x - b.x) <= edge_distance)
        edge_block = int(i), edge = BlockEdge::end, edge_distance = std::abs(mouse.x - b.x);
    }
    if (hovered && mouse.x >= a.x && mouse.x < b.x && over_row) {
      clicked_block = int(i);
      std::string reason = i < recognition.traces.size() ? "\n" + readable_reason(recognition.traces[i].reason) : "";
      ImGui::SetTooltip("%s  %s - %s (%s)\nheight %s m%s\ndrag an edge to stretch its timing", name.c_str(),
                        ui_number(m.t0).c_str(), ui_seconds(m.t1).c_str(), seconds.c_str(), ui_number(m.height).c_str(),
                        reason.c_str());
    }
  }
  if (edge_block >= 0) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
  if (ImGui::IsItemActivated() && edge_block >= 0) {
    // The time scale is held for the drag: the blocks change length under the pointer.
    ui.stretch.begin(document, edge_block, edge, ui.reshape);
    ui.stretch_start_time = start_time, ui.stretch_span = span;
    ui.stretch_origin_x = origin.x, ui.stretch_width = width;
    document.select_motion(edge_block);
    ui.handles_for = edge_block;
  } else if (ImGui::IsItemClicked()) {
    if (clicked_block >= 0 && !live) {
      document.select_motion(clicked_block);
      ui.handles_for = clicked_block;
      document.seek(motions[size_t(clicked_block)].t0 - start_time);
      ui.right_tab_request = 0;
    }
  }
  if (ui.stretch.active()) {
    ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    double time = ui.stretch_start_time + double(mouse.x - ui.stretch_origin_x) / ui.stretch_width * ui.stretch_span;
    ui.stretch.move(document, time);
    if (!active) ui.stretch.end();
  } else if (active && (mouse.y < origin.y + ruler_h || ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f))) {
    // Scrubbing: drag anywhere on the ruler, or drag on the blocks after the click.
    document.seek(t_of(mouse.x));
  }
  float px = x_of(playback.time);
  draw->AddLine(ImVec2(px, origin.y), ImVec2(px, origin.y + height), IM_COL32(200, 40, 40, 255), 2);
  draw->AddTriangleFilled(ImVec2(px - 5, origin.y), ImVec2(px + 5, origin.y), ImVec2(px, origin.y + 7),
                          IM_COL32(200, 40, 40, 255));
  if (motions.empty()) ImGui::TextDisabled("No motion yet: draw one on the canvas.");
  else ImGui::TextDisabled("%zu motions; click a block to inspect it and its name on the canvas to reshape it, drag to scrub or a block's edge to stretch it.", motions.size());
  ImGui::End();
}

}  // namespace doodle::editor
