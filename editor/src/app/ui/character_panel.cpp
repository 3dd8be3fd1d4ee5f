// The character panel: the inference stages (principal axes, boxes, joints, skeleton) as canvas
// overlays, the label of each link, the joints found, and the buttons to redraw.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/ui/editor_ui.hpp"

namespace doodle::editor {

namespace {

// Each annotation of a sketched character: "follows with a lag" and, when it does, its spring's
// stiffness and damping (one undo step per drag, as the threshold sliders).
void draw_following_annotations(Document& document) {
  const CharacterStages& character = document.scene().character;
  const size_t links = size_t(std::max(0, character.links_needed));
  if (character.from_preset || character.strokes.size() <= links) return;
  section_heading("annotations that follow (hair, a tail)");
  const std::vector<StrokeFollow>& follow = document.content().sketch.character.follow;
  char label[48];
  for (size_t i = links; i < character.strokes.size(); ++i) {
    auto it = std::find_if(follow.begin(), follow.end(), [&](const StrokeFollow& one) { return one.stroke == i; });
    edit::SetAnnotationFollow command{i, it != follow.end()};
    if (it != follow.end()) {
      command.stiffness = it->stiffness;
      command.damping = it->damping;
    }
    ImGui::PushID(int(i));
    std::snprintf(label, sizeof label, "stroke %zu follows with a lag", i + 1);
    bool follows = command.follows;
    if (ImGui::Checkbox(label, &follows)) {
      command.follows = follows;
      document.apply(command);
    } else if (follows) {
      float stiffness = float(command.stiffness), damping = float(command.damping);
      ImGui::Indent();
      bool changed = ImGui::SliderFloat("stiffness", &stiffness, float(kFollowStiffnessRange.min),
                                        float(kFollowStiffnessRange.max), "%.1f 1/s^2", ImGuiSliderFlags_Logarithmic);
      bool started = ImGui::IsItemActivated();
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("How hard it is pulled back to its drawn pose");
      changed |= ImGui::SliderFloat("damping", &damping, float(kFollowDampingRange.min), float(kFollowDampingRange.max),
                                    "%.2f 1/s", ImGuiSliderFlags_Logarithmic);
      started |= ImGui::IsItemActivated();
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("How quickly its swing dies out");
      ImGui::Unindent();
      if (changed) {
        command.stiffness = stiffness;
        command.damping = damping;
        document.apply(command, !started);
      }
    }
    ImGui::PopID();
  }
}

}  // namespace

void draw_character_panel(EditorUi& ui) {
  Document& document = ui.document;
  const CharacterStages& character = document.scene().character;
  ImGui::TextWrapped("%s", character.status.c_str());
  ImGui::Text("%s, %s: %d of %d links", to_string(character.kind),
              character.from_preset ? ("preset '" + character.preset + "'").c_str() : "sketched", character.links_drawn(),
              character.links_needed);
  if (ImGui::Button("Redraw character")) document.apply(edit::RedrawCharacter{});
  ImGui::SameLine();
  if (ImGui::Button("Use preset")) {
    document.apply(edit::UsePresetCharacter{""});
    document.set_mode(EditMode::motion);
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(character.from_preset || character.strokes.empty());
  if (ImGui::Button("Remove last stroke")) document.apply(edit::RemoveLastCharacterStroke{});
  ImGui::EndDisabled();
  // The strokes a failure names, each offered to be drawn again in its place.
  char label[48];
  for (int culprit : character.culprits) {
    if (character.from_preset || culprit < 0 || size_t(culprit) >= character.strokes.size()) continue;
    std::snprintf(label, sizeof label, "Redraw stroke %d", culprit + 1);
    if (ImGui::Button(label)) document.redraw_character_stroke(culprit);
    ImGui::SameLine();
  }
  if (!character.culprits.empty()) ImGui::NewLine();
  if (int redraw = document.stroke_to_redraw(); redraw >= 0) {
    ImGui::TextColored(ImVec4(0.6f, 0.4f, 0.0f, 1), "Draw stroke %d again on the canvas.", redraw + 1);
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel")) document.redraw_character_stroke(-1);
  }

  section_heading("Inference steps (shown in character mode)");
  ImGui::Checkbox("1. principal axes", &ui.show_axes);
  ImGui::SameLine();
  ImGui::Checkbox("oriented boxes", &ui.show_boxes);
  ImGui::Checkbox("2. joints", &ui.show_joints);
  ImGui::SameLine();
  ImGui::Checkbox("4. skeleton", &ui.show_character_skeleton);
  ImGui::Checkbox("skeleton while animating", &ui.show_skeleton);
  if (document.mode() != EditMode::character && ImGui::Button("Show the steps on the canvas (character mode)"))
    document.set_mode(EditMode::character);

  section_heading("3. labels");
  if (ImGui::BeginTable("links", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("stroke");
    ImGui::TableSetupColumn("label");
    ImGui::TableSetupColumn("length");
    ImGui::TableSetupColumn("");
    ImGui::TableHeadersRow();
    for (size_t i = 0; i < character.strokes.size(); ++i) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      bool culprit = std::find(character.culprits.begin(), character.culprits.end(), int(i)) != character.culprits.end();
      if (culprit) ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "%zu (!)", i + 1);
      else ImGui::Text("%zu", i + 1);
      ImGui::TableNextColumn();
      bool link = int(i) < character.links_needed;
      if (!link) {
        const char* bound = "?";
        if (character.skeleton) {
          size_t a = i - size_t(character.links_needed);
          const auto& links = character.skeleton->annotation_links;
          if (a < links.size() && links[a] >= 0 && size_t(links[a]) < character.skeleton->link_labels.size())
            bound = to_string(character.skeleton->link_labels[size_t(links[a])]);
        }
        ImGui::Text("annotation on %s", bound);
      } else if (i < character.labels.size()) {
        ImGui::TextUnformatted(to_string(character.labels[i]));
      } else {
        ImGui::TextDisabled(character.failed ? "not identified" : "-");
      }
      ImGui::TableNextColumn();
      if (link && i < character.axes.size()) ImGui::Text("%.2f m", character.axes[i].length());
      ImGui::TableNextColumn();
      if (!character.from_preset) {
        ImGui::PushID(int(i));
        if (ImGui::SmallButton("redraw")) document.redraw_character_stroke(int(i));
        ImGui::PopID();
      }
    }
    ImGui::EndTable();
  }
  draw_following_annotations(document);
  section_heading("joints");
  for (const auto& joint : character.joints)
    ImGui::BulletText("links %d-%d at (%.2f, %.2f)", joint.link_a + 1, joint.link_b + 1, joint.position.x, joint.position.y);
  if (character.skeleton) {
    const Skeleton& s = *character.skeleton;
    ImGui::Text("hip height %.2f m, leg %.2f m, height %.2f m, %zu bones", s.hip_height, s.leg_length, s.height, s.bones.size());
  }
  ImGui::TextDisabled("inference took %.1f ms", document.scene().character_ms);
}

}  // namespace doodle::editor
