// The right column: the inspector, character, vocabulary and log panels as tabs; character mode
// brings the character panel forward.
#include <imgui.h>

#include "app/ui/editor_host.hpp"

namespace doodle::editor {

void draw_right_column(EditorHost& app, const Rect& area) {
  EditorUi& ui = app.ui;
  begin_fixed_window("##panels", area);
  int mode = int(ui.document.mode());
  if (mode != app.last_right_tab_mode) {  // character mode brings the character panel forward
    if (app.last_right_tab_mode >= 0) ui.right_tab_request = ui.document.mode() == EditMode::character ? 1 : 0;
    app.last_right_tab_mode = mode;
  }
  if (ImGui::BeginTabBar("tabs")) {
    const char* names[] = {"Inspector", "Character", "Vocabulary", "Log"};
    void (*panels[])(EditorUi&) = {draw_inspector_panel, draw_character_panel, draw_vocabulary_panel, draw_log_panel};
    for (int i = 0; i < 4; ++i) {
      ImGuiTabItemFlags flags = ui.right_tab_request == i ? ImGuiTabItemFlags_SetSelected : 0;
      if (ImGui::BeginTabItem(names[i], nullptr, flags)) {
        app.visible_tab = names[i];
        ImGui::BeginChild("panel");
        panels[i](ui);
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
    }
    ui.right_tab_request = -1;
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace doodle::editor
