// The gesture sheet: every motion of the current vocabulary with its summary and token
// expression, and a small drawing of how the core gestures are drawn.
#include <imgui.h>

#include <cmath>
#include <vector>

#include "app/ui/editor_ui.hpp"

namespace doodle::editor {

namespace {

// How a gesture is drawn, in a unit box (x right, y up; the ground is y = 0, the jump line 0.4).
std::vector<Vec2> example_path(const std::string& name) {
  std::vector<Vec2> path;
  auto arc = [&](double x0, double x1, double height, double apex_at, int n = 24) {
    for (int i = 0; i <= n; ++i) {
      double u = double(i) / n;
      // A skewed sine: the apex comes at apex_at of the way.
      double s = u < apex_at ? 0.5 * u / apex_at : 0.5 + 0.5 * (u - apex_at) / (1 - apex_at);
      path.push_back({x0 + (x1 - x0) * u, height * std::sin(kPi * s)});
    }
  };
  auto loop = [&](Vec2 centre, double radius, bool clockwise, int turns) {
    for (int i = 0; i <= 24 * turns; ++i) {
      double a = kPi / 2 + (clockwise ? -1 : 1) * 2 * kPi * i / 24.0;
      path.push_back({centre.x + radius * std::cos(a) * 0.6, centre.y - radius + radius * std::sin(a)});
    }
  };
  auto flip = [&](bool clockwise, int turns) {
    arc(0.05, 0.5, 0.8, 0.999, 16);
    loop({0.5, 0.8}, 0.14, clockwise, turns);
    size_t from = path.size();
    arc(0.5, 0.95, 0.8, 0.001, 16);
    path.erase(path.begin() + long(from));  // the apex point again
  };
  if (name == "walk") arc(0.1, 0.9, 0.25, 0.5);
  else if (name == "tiptoe") arc(0.1, 0.9, 0.25, 0.2);
  else if (name == "stomp_walk") arc(0.1, 0.9, 0.25, 0.8);
  else if (name == "moonwalk") arc(0.9, 0.1, 0.2, 0.5);
  else if (name == "stiff_walk") path = {{0.1, 0}, {0.5, 0.28}, {0.9, 0}};
  else if (name == "shuffle") path = {{0.25, 0}, {0.7, 0}};
  else if (name == "slide") path = {{0.02, 0}, {0.98, 0}};
  else if (name == "stomp_in_place") path = {{0.5, 0}, {0.5, 0.3}, {0.52, 0}};
  else if (name == "hop") arc(0.3, 0.7, 0.55, 0.5);
  else if (name == "jump") arc(0.05, 0.95, 0.8, 0.5);
  else if (name == "leap") arc(0.02, 0.98, 0.6, 0.5);
  else if (name == "tuck_jump") path = {{0.5, 0}, {0.5, 0.85}, {0.52, 0}};
  else if (name == "front_flip") flip(true, 1);
  else if (name == "back_flip") flip(false, 1);
  else if (name == "flip_twist") flip(true, 2);
  return path;
}

void draw_example(const std::string& name, ImVec2 size) {
  ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::Dummy(size);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(247, 244, 236, 255), 3);
  float ground = origin.y + size.y - 6, scale = size.y - 12;
  auto to_px = [&](Vec2 p) { return ImVec2(origin.x + float(p.x) * size.x, ground - float(p.y) * scale); };
  draw->AddLine(ImVec2(origin.x, ground), ImVec2(origin.x + size.x, ground), IM_COL32(58, 58, 64, 255), 1.5f);
  for (float x = 0; x < size.x; x += 10)
    draw->AddLine(ImVec2(origin.x + x, ground - 0.4f * scale), ImVec2(origin.x + x + 5, ground - 0.4f * scale),
                  IM_COL32(127, 179, 230, 255), 1.0f);
  std::vector<Vec2> path = example_path(name);
  if (path.empty()) {
    draw->AddText(ImVec2(origin.x + 6, origin.y + 6), IM_COL32(140, 140, 150, 255), "(see docs)");
    return;
  }
  if (name == "stand") return;
  std::vector<ImVec2> pixels;
  for (const auto& p : path) pixels.push_back(to_px(p));
  draw->AddPolyline(pixels.data(), int(pixels.size()), motion_color(name), 0, 2.5f);
  draw->AddCircleFilled(pixels.back(), 3.5f, motion_color(name));
}

}  // namespace

void draw_gesture_sheet(EditorUi& ui) {
  if (!ui.show_gesture_sheet) return;
  ImGui::SetNextWindowSize(ImVec2(620, 520), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImVec2(160, 90), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Gesture sheet", &ui.show_gesture_sheet)) {
    ImGui::End();
    return;
  }
  const SceneState& scene = ui.document.scene();
  if (!scene.vocabulary) {
    ImGui::TextUnformatted(scene.vocabulary_error.c_str());
    ImGui::End();
    return;
  }
  ImGui::TextWrapped("How to draw each motion of '%s'. The blue dashes are the jump line; the dot is where the pen ends."
                     " Hold the pen still (or lift it) for %.1f s to stand.",
                     scene.vocabulary->name.c_str(), scene.vocabulary->thresholds.stand_pause);
  if (ImGui::BeginTable("sheet", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("drawn as", ImGuiTableColumnFlags_WidthFixed, 130);
    ImGui::TableSetupColumn("motion", ImGuiTableColumnFlags_WidthFixed, 120);
    ImGui::TableSetupColumn("what it does");
    ImGui::TableHeadersRow();
    for (const auto& motion : scene.vocabulary->motions) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      draw_example(motion->name, ImVec2(120, 56));
      ImGui::TableNextColumn();
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(motion_color(motion->name)), "%s", motion->name.c_str());
      if (motion->has_backward) ImGui::TextDisabled("(+ backward)");
      ImGui::TextDisabled("%s", motion->plugin.c_str());
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", motion->summary.empty() ? "-" : motion->summary.c_str());
      ImGui::TextDisabled("tokens: %s", motion->expression.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace doodle::editor
