// The inspector: the selected gesture's token word, the expressions it matched and why it became
// what it became, its parameters and the pen speed over it (corners and pauses marked); then
// every threshold as a slider that re-runs recognition and synthesis at once.
#include <imgui.h>

#include <doodle/thresholds.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/model/ui_format.hpp"
#include "app/ui/editor_ui.hpp"

namespace doodle::editor {

namespace {

const RegisteredMotion* find_motion(const Vocabulary& vocabulary, const std::string& name) {
  for (const auto& motion : vocabulary.motions)
    if (motion->name == name) return motion.get();
  return nullptr;
}

// Pen speed (m/s) at each point of [first, last], averaged over a short window.
void pen_speeds(std::span<const TimedPoint> points, size_t first, size_t last, std::vector<float>& out) {
  out.clear();
  for (size_t i = first; i <= last; ++i) {
    size_t a = i > first + 2 ? i - 3 : first, b = std::min(last, i + 3);
    double dt = points[b].t - points[a].t;
    double distance = 0;
    for (size_t k = a; k < b; ++k) distance += glm::distance(points[k].position(), points[k + 1].position());
    out.push_back(dt > 1e-9 ? float(distance / dt) : 0.0f);
  }
}

// The soft brush's radius while the picked gesture's handles show: a press on its path away
// from the handles drags the points this far along the path each way.
void draw_brush_radius(EditorUi& ui) {
  float radius = float(ui.reshape.brush_radius_m);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 160);
  if (ImGui::SliderFloat("##brush", &radius, float(kBrushRadius.min_m), float(kBrushRadius.max_m), "",
                         ImGuiSliderFlags_Logarithmic))
    ui.reshape.brush_radius_m = clamped_brush_radius(radius);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A press on the gesture's path away from its handles moves the points this far along it\n"
                      "[ smaller, ] larger");
  note_widget(ui, "inspector.brush");
  ImGui::SameLine();
  ImGui::Text("Brush %s m", ui_number(ui.reshape.brush_radius_m).c_str());
}

void draw_selected_motion(EditorUi& ui) {
  Document& document = ui.document;
  const SceneState& scene = document.scene();
  const Recognition& recognition = scene.recognition;
  int index = document.selected_motion();
  if (index < 0 || index >= int(recognition.motions.size())) {
    ImGui::TextWrapped(recognition.motions.empty() ? "Draw a motion; then pick a gesture on the timeline or below."
                                                   : "Pick a gesture on the timeline or in the list below.");
    return;
  }
  const Motion& motion = recognition.motions[size_t(index)];
  const WordTrace* trace = size_t(index) < recognition.traces.size() ? &recognition.traces[size_t(index)] : nullptr;
  ImGui::Text("Gesture %d of %zu:", index + 1, recognition.motions.size());
  ImGui::SameLine();
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(motion_color(motion.type)), "%s", motion_name(motion).c_str());
  std::string word = trace ? trace->word : "";
  if (word.empty())
    for (size_t i = motion.first_token; i <= motion.last_token && i < recognition.tokens.size(); ++i)
      word.push_back(recognition.tokens[i].symbol);
  ImGui::Text("tokens: %s", motion.type == "stand" ? "(pen at rest)" : word.c_str());
  if (!shown_handles(ui).empty()) draw_brush_radius(ui);
  if (trace) {
    if (trace->matched.empty()) ImGui::TextDisabled("matched no expression");
    for (const auto& name : trace->matched) {
      const RegisteredMotion* registered = scene.vocabulary ? find_motion(*scene.vocabulary, name) : nullptr;
      bool chosen = name == trace->chosen;
      ImGui::BulletText("%s%s  %s", name.c_str(), chosen ? " (chosen)" : "", registered ? registered->expression.c_str() : "");
    }
    ImGui::TextWrapped("why: %s", trace->reason.empty() ? "-" : readable_reason(trace->reason).c_str());
    // How close the next reading came, and the threshold to move to get it.
    ImGui::Text("confidence: %s%s%s", ui_number(motion.confidence).c_str(), trace->deciding.empty() ? "" : "  (margin to ",
                trace->deciding.empty() ? "" : (trace->deciding + ")").c_str());
    ImGui::Text("runner-up: %s", motion.runner_up.empty() ? "none" : motion.runner_up.c_str());
  }
  if (ImGui::BeginTable("parameters", 2, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) {
    auto row = [](const char* name, const std::string& value) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(value.c_str());
    };
    auto n = ui_number;
    row("time", n(motion.t0) + " - " + ui_seconds(motion.t1) + " (" + ui_seconds(motion.duration()) + ")");
    row("from / to", "x " + n(motion.start.x) + " -> " + n(motion.end.x) + " m");
    row("height", n(motion.height) + " m (jump line " + n(scene.thresholds.h_walk) + ")");
    // The alpha the why line gives (identification's, along x), not a second one.
    row("apex", "(" + n(motion.apex.x) + ", " + n(motion.apex.y) + ") at " + ui_seconds(motion.t_apex) + ", alpha " +
                    n(shown_alpha(motion, trace)));
    if (motion.rotations) row("rotations", std::to_string(motion.rotations));
    if (motion.twists) row("twists", std::to_string(motion.twists));
    row("feet", motion.feet_together ? "together" : "apart");
    row("plugin / program", motion.plugin + " / " + motion.program);
    ImGui::EndTable();
  }
  // Pen speed over the word, corners and pauses marked.
  const auto& points = scene.motion.points;
  if (motion.type != "stand" && motion.first_token < recognition.tokens.size() && !points.empty()) {
    size_t last_token = std::min(motion.last_token, recognition.tokens.size() - 1);
    size_t first = recognition.tokens[motion.first_token].first;
    size_t last = std::min(recognition.tokens[last_token].last, points.size() - 1);
    if (last > first) {
      static std::vector<float> speeds;
      pen_speeds(points, first, last, speeds);
      float top = *std::max_element(speeds.begin(), speeds.end());
      ImGui::TextUnformatted("pen speed (m/s):  ^ corner  | pause");
      ImGui::PlotLines("##speed", speeds.data(), int(speeds.size()), 0, nullptr, 0.0f, top * 1.1f + 1e-3f,
                       ImVec2(ImGui::GetContentRegionAvail().x, 70));
      ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
      ImDrawList* draw = ImGui::GetWindowDrawList();
      auto x_of = [&](size_t i) { return min.x + float(double(i - first) / double(last - first)) * (max.x - min.x); };
      double pause_min = scene.thresholds.tokenizer.pause_min_time;
      for (size_t k = motion.first_token; k <= last_token; ++k) {
        const Token& token = recognition.tokens[k];
        if (token.last < first || token.last > last) continue;
        float x = x_of(token.last);
        draw->AddLine(ImVec2(x, min.y), ImVec2(x, max.y), IM_COL32(150, 150, 160, 120));
        if (token.corner_after)
          draw->AddTriangleFilled(ImVec2(x, max.y - 10), ImVec2(x - 5, max.y), ImVec2(x + 5, max.y), IM_COL32(232, 136, 58, 255));
        if (token.pause_after >= pause_min)
          draw->AddRectFilled(ImVec2(x - 2, min.y), ImVec2(x + 2, max.y), IM_COL32(59, 125, 216, 200));
      }
    }
  }
}

void draw_motion_list(EditorUi& ui) {
  Document& document = ui.document;
  const auto& motions = document.scene().recognition.motions;
  if (motions.empty()) return;
  if (ImGui::BeginListBox("##gestures", ImVec2(-1, std::min(6.0f, float(motions.size())) * ImGui::GetTextLineHeightWithSpacing() + 6))) {
    for (size_t i = 0; i < motions.size(); ++i) {
      std::string label = std::to_string(i + 1) + ". " + motion_name(motions[i]) + "  " +
                          ui_seconds(motions[i].duration()) + "##m" + std::to_string(i);
      if (ImGui::Selectable(label.c_str(), int(i) == document.selected_motion())) {
        document.select_motion(int(i));
        ui.handles_for = int(i);  // its handles on the canvas
      }
    }
    ImGui::EndListBox();
  }
}

void draw_thresholds(EditorUi& ui) {
  Document& document = ui.document;
  const SceneState& scene = document.scene();
  if (!scene.vocabulary) return;
  ImGui::TextDisabled("last run: recognition %.1f ms, synthesis %.1f ms", scene.recognition_ms, scene.synthesis_ms);
  if (ImGui::Button("Reset all")) document.apply(edit::ResetThresholds{});
  ImGui::SameLine();
  if (ImGui::Button("Save thresholds to vocabulary")) document.save_thresholds_to_vocabulary();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Writes the changed thresholds into %s/vocabulary.json", scene.vocabulary->path.c_str());
  for (const auto& info : threshold_table()) {
    ImGui::PushID(info.name.c_str());
    bool overridden = document.content().thresholds.count(info.name) != 0;
    float value = float(info.get(*scene.vocabulary));
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 160);
    if (overridden) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.95f, 0.85f, 0.55f, 1));
    bool changed = ImGui::SliderFloat("##value", &value, float(info.min), float(info.max), "%.3f");
    bool started = ImGui::IsItemActivated();
    if (overridden) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n%s (range %.3g .. %.3g)", info.name.c_str(), info.doc.c_str(), info.min, info.max);
    if (changed) document.apply(edit::SetThreshold{info.name, double(value)}, !started);
    ImGui::SameLine();
    ImGui::TextUnformatted(info.name.c_str());
    ImGui::PopID();
  }
}

}  // namespace

void draw_inspector_panel(EditorUi& ui) {
  if (ImGui::CollapsingHeader("Gesture", ImGuiTreeNodeFlags_DefaultOpen)) {
    draw_selected_motion(ui);
    draw_motion_list(ui);
  }
  if (ImGui::CollapsingHeader("Thresholds", ImGuiTreeNodeFlags_DefaultOpen)) draw_thresholds(ui);
}

}  // namespace doodle::editor
