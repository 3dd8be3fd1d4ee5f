// The gesture sheet: every motion of the current vocabulary with its summary and token
// expression, and the vocabulary's example drawing of it (gestures.json).
#include <imgui.h>

#include <algorithm>
#include <map>
#include <vector>

#include <doodle/render.hpp>

#include "app/ui/editor_ui.hpp"

namespace doodle::editor {

namespace {

constexpr int kPictureWidth = 180, kPictureHeight = 100;

ImU32 to_imgui(Rgba c) {
  return IM_COL32(int(c.r * 255), int(c.g * 255), int(c.b * 255), int(c.a * 255));
}

// The vocabulary's example drawings (gestures.json), recognized and laid out once per vocabulary:
// the same pictures as docs/vocabulary.md and `doodle vocab sheet`.
const std::map<std::string, GesturePicture>& pictures_of(const Vocabulary& vocabulary) {
  static const Vocabulary* cached_for = nullptr;
  static std::map<std::string, GesturePicture> pictures;
  if (cached_for != &vocabulary) {
    pictures.clear();
    for (const GestureExample& example : vocabulary.gesture_examples)
      pictures[example.motion] = picture_of_gesture(example, vocabulary, kPictureWidth, kPictureHeight);
    cached_for = &vocabulary;
  }
  return pictures;
}

void draw_picture(const GesturePicture* picture) {
  ImVec2 origin = ImGui::GetCursorScreenPos();
  ImVec2 size(kPictureWidth, kPictureHeight);
  ImGui::Dummy(size);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  if (!picture) {
    draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(247, 244, 236, 255), 3);
    draw->AddText(ImVec2(origin.x + 6, origin.y + 6), IM_COL32(140, 140, 150, 255), "(no example drawing)");
    return;
  }
  const DrawList& list = picture->list;
  draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), to_imgui(list.background), 3);
  auto to_px = [&](Vec2 world) {
    Vec2 p = picture->camera.world_to_pixel(world, kPictureWidth, kPictureHeight);
    return ImVec2(origin.x + float(p.x), origin.y + float(p.y));
  };
  draw->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
  std::vector<ImVec2> pixels;
  for (const DrawFill& fill : list.fills) {
    pixels.clear();
    for (Vec2 p : list.fill_points(fill)) pixels.push_back(to_px(p));
    draw->AddConvexPolyFilled(pixels.data(), int(pixels.size()), to_imgui(fill.color));
  }
  const float scale = 0.45f;  // the scene's widths are for 720 px of height
  for (const DrawPath& path : list.paths) {
    pixels.clear();
    for (Vec2 p : list.path_points(path)) pixels.push_back(to_px(p));
    if (pixels.size() == 1) draw->AddCircleFilled(pixels[0], path.width * scale, to_imgui(path.color));
    else draw->AddPolyline(pixels.data(), int(pixels.size()), to_imgui(path.color), 0, std::max(1.0f, path.width * scale));
  }
  for (const SvgText& label : picture->labels) {
    if (label.text.size() == 1) continue;  // token letters: too small here
    ImVec2 at = to_px(label.at);
    ImVec2 text = ImGui::CalcTextSize(label.text.c_str());
    draw->AddText(ImVec2(at.x - text.x / 2, at.y - text.y), to_imgui(label.color), label.text.c_str());
  }
  draw->PopClipRect();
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
  ImGui::TextWrapped("How to draw each motion of '%s': the vocabulary's example drawings, coloured by token. The blue"
                     " dashes are the jump line."
                     " Hold the pen still (or lift it) for %.1f s to stand.",
                     scene.vocabulary->name.c_str(), scene.vocabulary->thresholds.stand_pause);
  const auto& pictures = pictures_of(*scene.vocabulary);
  if (ImGui::BeginTable("sheet", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("drawn as", ImGuiTableColumnFlags_WidthFixed, float(kPictureWidth) + 10);
    ImGui::TableSetupColumn("motion", ImGuiTableColumnFlags_WidthFixed, 120);
    ImGui::TableSetupColumn("what it does");
    ImGui::TableHeadersRow();
    for (const auto& motion : scene.vocabulary->motions) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      auto picture = pictures.find(motion->name);
      draw_picture(picture == pictures.end() ? nullptr : &picture->second);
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
