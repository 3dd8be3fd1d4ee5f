// The keyboard shortcuts, from the frame's key presses in the order ImGui sees them; while a
// prompt is open only Enter and Escape count (its default button, Cancel).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/ui/editor_host.hpp"

namespace doodle::editor {

void handle_shortcuts(EditorHost& app) {
  EditorUi& ui = app.ui;
  Document& document = ui.document;
  ImGuiIO& io = ImGui::GetIO();
  bool popup = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  // ImGui sets WantTextInput from the last frame's widgets: right after a prompt closed it still
  // names the prompt's field, which is gone.
  bool typing = io.WantTextInput && !(app.popup_last_frame && !popup);
  app.popup_last_frame = popup;
  for (const KeyPress& k : app.imgui_state.presses) {
    bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0, shift = (k.mods & GLFW_MOD_SHIFT) != 0;
    if (popup && (k.key == GLFW_KEY_ENTER || k.key == GLFW_KEY_KP_ENTER)) app.popup_enter = true;
    if (popup && k.key == GLFW_KEY_ESCAPE) app.popup_escape = true;
    if (popup || typing) continue;
    if (ctrl) {
      switch (k.key) {
        case GLFW_KEY_N: guarded(app, PendingAction::new_document); break;
        case GLFW_KEY_O: guarded(app, PendingAction::open); break;
        case GLFW_KEY_S:
          if (shift)
            start_save_dialog(ui);
          else
            save_or_ask(app);
          break;
        case GLFW_KEY_Z: shift ? redo(ui) : undo(ui); break;
        case GLFW_KEY_Y: redo(ui); break;
        case GLFW_KEY_BACKSPACE: document.apply(edit::ClearMotion{}); break;
        case GLFW_KEY_Q: request_quit(app); break;
        case GLFW_KEY_R: document.apply(edit::RedrawCharacter{}); break;
        case GLFW_KEY_E: request_export(ui, std::nullopt); break;
        default: break;
      }
      continue;
    }
    switch (k.key) {
      case GLFW_KEY_SPACE: document.toggle_play(); break;
      case GLFW_KEY_R: document.replay(); break;
      case GLFW_KEY_L: document.playback.loop = !document.playback.loop; break;
      case GLFW_KEY_C: document.set_mode(EditMode::character); break;
      case GLFW_KEY_M: document.set_mode(EditMode::motion); break;
      case GLFW_KEY_G: ui.show_gesture_sheet = !ui.show_gesture_sheet; break;
      case GLFW_KEY_O: ui.show_onion_skin = !ui.show_onion_skin; break;
      case GLFW_KEY_HOME: place_camera(ui); break;
      case GLFW_KEY_F: fit_to_view(ui); break;
      case GLFW_KEY_F1:
        ui.show_guide = !ui.show_guide;
        ui.guide_page = 0;
        break;
      // While a gesture's handles show, [ and ] size the soft brush, as in painting tools.
      case GLFW_KEY_LEFT_BRACKET:
      case GLFW_KEY_RIGHT_BRACKET:
        if (!shown_handles(ui).empty())
          ui.reshape.brush_radius_m =
              stepped_brush_radius(ui.reshape.brush_radius_m, k.key == GLFW_KEY_RIGHT_BRACKET ? 1 : -1);
        else if (k.key == GLFW_KEY_RIGHT_BRACKET)
          document.playback.faster();
        else
          document.playback.slower();
        break;
      case GLFW_KEY_BACKSLASH: document.playback.speed = 1.0; break;
      case GLFW_KEY_EQUAL:
      case GLFW_KEY_KP_ADD: zoom_canvas(ui, 1.25); break;
      case GLFW_KEY_MINUS:
      case GLFW_KEY_KP_SUBTRACT: zoom_canvas(ui, 1 / 1.25); break;
      default: break;
    }
  }
}

}  // namespace doodle::editor
