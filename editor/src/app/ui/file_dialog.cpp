// The body of the Open and Save-as prompts: places (recent files, home, the examples), the folder's
// subfolders and sketch files, and the path field. The listing and the reading of the typed path
// are the model's (app/model/file_browser.hpp); this file only draws them and routes the clicks.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdlib>
#include <filesystem>

#include "app/ui/editor_ui.hpp"

namespace doodle::editor {

namespace fs = std::filesystem;

namespace {

constexpr float kPlacesWidth = 190, kListingWidth = 520, kListHeight = 280;

// A long folder is shown by its end ("...rs/me/sketches/walks"), so that the prompt keeps its width.
void folder_line(const std::string& folder, float width) {
  if (ImGui::CalcTextSize(folder.c_str()).x <= width) {
    ImGui::TextUnformatted(folder.c_str());
    return;
  }
  size_t start = 0;
  while (start < folder.size() && ImGui::CalcTextSize(("..." + folder.substr(start)).c_str()).x > width) ++start;
  ImGui::Text("...%s", folder.c_str() + start);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", folder.c_str());
}

}  // namespace

FileDialogChoice draw_file_dialog(EditorUi& ui, bool for_save, bool enter_pressed, bool escape_pressed) {
  FileBrowser& browser = ui.browser;
  FileDialogChoice choice;
  // Actions are taken after the lists are drawn: entering a folder replaces the listing.
  std::string enter_folder, pick_file;
  bool choose_picked = false;

  const float width = kPlacesWidth + kListingWidth + ImGui::GetStyle().ItemSpacing.x;
  // A double click is two presses on the same entry (FileBrowser::press, not ImGui's, which pairs
  // a press on a folder with one on the file that took its row); it chooses a file that the first
  // click had picked.
  const std::string selected = browser.selected_path();
  auto second_press = [&](const std::string& path) {
    return ImGui::IsItemClicked(ImGuiMouseButton_Left) &&
           browser.press(path, ImGui::GetTime(), ImGui::GetIO().MouseDoubleClickTime);
  };

  ImGui::TextDisabled("Folder");
  ImGui::SameLine();
  folder_line(browser.folder(), width - ImGui::GetCursorPosX() + ImGui::GetStyle().WindowPadding.x);

  // Places and recent files on the left.
  ImGui::BeginChild("##places", ImVec2(kPlacesWidth, kListHeight), true);
  ImGui::TextDisabled("Places");
  if (const char* home = std::getenv("HOME"); home && *home) {
    if (ImGui::Selectable("Home")) enter_folder = home;
  }
  if (ImGui::Selectable("Working folder")) enter_folder = fs::current_path().string();
  std::string examples = bundled_data_dir("examples");  // installed, or the source tree's
  if (!examples.empty() && ImGui::Selectable("Examples")) enter_folder = examples;
  if (!ui.recent_files.empty()) {
    ImGui::Spacing();
    ImGui::TextDisabled("Recent");
    for (const std::string& recent : ui.recent_files) {
      ImGui::PushID(recent.c_str());
      std::string name = fs::path(recent).filename().string();
      if (ImGui::Selectable(name.c_str(), recent == selected)) {
        pick_file = recent;
        enter_folder = fs::path(recent).parent_path().string();
      }
      if (second_press(recent) && recent == selected) choose_picked = true;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", recent.c_str());
      ImGui::PopID();
    }
  }
  ImGui::EndChild();
  ImGui::SameLine();

  // The folder: "..", subfolders, sketch files. A click enters a folder or picks a file; a
  // double-click on a file opens (or saves over) it at once.
  ImGui::BeginChild("##listing", ImVec2(kListingWidth, kListHeight), true);
  for (const FolderEntry& entry : browser.listing().entries) {
    ImGui::PushID(entry.path.c_str());
    bool is_file = entry.kind == FolderEntry::file;
    std::string label = entry.kind == FolderEntry::parent ? ".. (up one folder)"
                        : is_file                         ? entry.name
                                                          : entry.name + "/";
    if (!is_file) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.1f, 0.3f, 0.65f, 1));
    if (ImGui::Selectable(label.c_str(), is_file && entry.path == selected)) {
      if (is_file)
        pick_file = entry.path;
      else
        enter_folder = entry.path;
    }
    if (second_press(entry.path) && is_file && entry.path == selected) {
      pick_file = entry.path;
      choose_picked = true;
    }
    if (!is_file) ImGui::PopStyleColor();
    ImGui::PopID();
  }
  if (!browser.listing().error.empty()) {
    ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "%s", browser.listing().error.c_str());
  } else if (browser.listing().entries.size() <= 1) {
    ImGui::TextDisabled("(no folders or .json sketches here)");
  }
  ImGui::EndChild();

  ImGui::TextDisabled(for_save ? "Save as" : "File");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(width - ImGui::GetItemRectSize().x - ImGui::GetStyle().ItemSpacing.x);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  bool typed_enter = ImGui::InputText("##path", &browser.typed, ImGuiInputTextFlags_EnterReturnsTrue);
  if (ImGui::IsItemEdited()) browser.typed_changed();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Type a path (~ is home) or a folder and Enter to go there");

  bool accept = ImGui::Button(for_save ? "Save" : "Open", ImVec2(110, 0)) || typed_enter || enter_pressed;
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(110, 0)) || escape_pressed) choice.cancelled = true;
  ImGui::SameLine();
  if (ImGui::Button("Refresh", ImVec2(80, 0))) browser.refresh();

  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);  // long errors wrap, the prompt keeps its width
  if (!ui.document.last_error().empty())
    ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "%s", ui.document.last_error().c_str());
  ImGui::PopTextWrapPos();

  if (!enter_folder.empty()) browser.enter(enter_folder);
  if (!pick_file.empty()) browser.pick(pick_file);
  if ((choose_picked || accept) && !choice.cancelled) choice.path = browser.submit();
  return choice;
}

}  // namespace doodle::editor
