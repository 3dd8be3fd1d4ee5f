// The editor's prompts: crash recovery, loading a plugin the user has not approved, unsaved
// changes, Open, Save as (with the question before a file is replaced) and Export. Enter takes
// the default button and Escape cancels (EditorHost::popup_enter, popup_escape).
#include <algorithm>
#include <filesystem>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/ui/editor_host.hpp"

namespace doodle::editor {

namespace fs = std::filesystem;

namespace {

// The Export prompt's body: format, file name, folder, frame rate and size (a render's), the file
// it writes, and why it cannot yet; Export (Enter) runs it, Cancel (Escape) does not.
void draw_export_dialog(EditorHost& app) {
  EditorUi& ui = app.ui;
  ExportSettings& settings = ui.export_settings;
  const float label_w = ImGui::GetFontSize() * 7, field_w = ImGui::GetFontSize() * 26;
  auto label = [&](const char* text) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(text);
    ImGui::SameLine(label_w);
    ImGui::SetNextItemWidth(field_w);
  };
  ImGui::TextDisabled("The animation as Play shows it (replay timing), from %s.", ui.document.display_name().c_str());
  label("Format");
  if (ImGui::BeginCombo("##format", export_format_info(settings.format).label)) {
    for (const ExportFormatInfo& info : export_formats()) {
      if (ImGui::Selectable(info.label, info.format == settings.format)) set_export_format(settings, info.format);
      note_widget(ui, std::string("export.format.") + info.id);
    }
    ImGui::EndCombo();
  }
  note_widget(ui, "export.format");
  label(settings.format == ExportFormat::png_frames ? "Folder name" : "File name");
  ImGui::InputText("##name", &settings.name);
  note_widget(ui, "export.name");
  label("In folder");
  ImGui::InputText("##folder", &settings.folder);
  note_widget(ui, "export.folder");
  ImGui::Dummy(ImVec2(label_w - ImGui::GetStyle().ItemSpacing.x, 0));
  ImGui::SameLine();
  std::error_code error;
  if (!ui.document.path().empty() && ImGui::SmallButton("the sketch's folder"))
    settings.folder = fs::absolute(ui.document.path(), error).parent_path().string();
  ImGui::SameLine();
  if (ImGui::SmallButton("Documents")) settings.folder = user_documents_folder();
  // A short number field, named for the tests as export.<id>, with a word after it.
  auto number = [&](const char* id, int& value, const char* after) {
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
    ImGui::InputInt((std::string("##") + id).c_str(), &value, 0);
    note_widget(ui, std::string("export.") + id);
    if (!after) return;
    ImGui::SameLine();
    ImGui::TextUnformatted(after);
  };
  label("Frame rate");
  number("fps", settings.fps, "frames a second");
  settings.fps = std::clamp(settings.fps, kExportMinFps, kExportMaxFps);
  bool video = export_format_info(settings.format).kind == ExportKind::video;
  ImGui::BeginDisabled(!video);
  label("Size");
  number("width", settings.width, "x");
  ImGui::SameLine();
  number("height", settings.height, nullptr);
  for (auto [w, h] : {std::pair{640, 360}, {1280, 720}, {1920, 1080}}) {
    ImGui::SameLine();
    std::string preset = std::to_string(h) + "p";
    if (ImGui::SmallButton(preset.c_str())) settings.width = w, settings.height = h;
  }
  ImGui::EndDisabled();
  if (!video) ImGui::TextDisabled("(glTF and BVH have no size: they hold the skeleton's motion)");

  ImGui::Separator();
  std::string problem = export_settings_problem(settings);
  std::string out = export_output_path(settings);
  ImGui::PushTextWrapPos(label_w + field_w);
  if (!problem.empty()) {
    ImGui::TextColored(ImVec4(0.8f, 0.15f, 0.1f, 1), "%s", problem.c_str());
  } else {
    ImGui::Text("Writes %s", out.c_str());
    if (fs::exists(out, error))
      ImGui::TextColored(ImVec4(0.75f, 0.45f, 0.0f, 1), "It replaces the %s there now (once the export is complete).",
                         fs::is_directory(out, error) ? "frames" : "file");
  }
  ImGui::PopTextWrapPos();
  ImGui::BeginDisabled(!problem.empty());
  if ((ImGui::Button("Export", ImVec2(110, 0)) || app.popup_enter) && problem.empty()) {
    start_export(ui);
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndDisabled();
  note_widget(ui, "export.export");
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(110, 0)) || app.popup_escape) ImGui::CloseCurrentPopup();
}

}  // namespace

void draw_prompts(EditorHost& app) {
  EditorUi& ui = app.ui;
  app.open_prompt.clear();
  Document& document = ui.document;
  ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  auto open_popup = [&](bool& request, const char* name) {
    if (request) {
      ImGui::OpenPopup(name);
      request = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  };

  open_popup(ui.request_recovery, "Recover unsaved work?");
  if (ImGui::BeginPopupModal("Recover unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Recover unsaved work?";
    if (ui.recovery) {
      ImGui::Text("doodle did not exit cleanly last time.");
      ImGui::Text("Work autosaved %.0f s ago%s%s can be restored.", ui.recovery->age_seconds,
                  ui.recovery->original_path.empty() ? "" : " from ", ui.recovery->original_path.c_str());
      ImGui::Text("%zu motion strokes, %zu character strokes.", ui.recovery->content.sketch.motion.size(),
                  ui.recovery->content.sketch.character.strokes.size());
    }
    if (ImGui::Button("Restore", ImVec2(120, 0)) || app.popup_enter) {
      // The work now lives in this editor, whose own autosave takes it over at the next frame.
      if (ui.recovery) {
        document.restore(ui.recovery->content, ui.recovery->original_path);
        ui.fit_pending = true;
        discard_recovery(*ui.recovery);
      }
      ui.recovery.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(120, 0))) {
      if (ui.recovery) discard_recovery(*ui.recovery);
      document.log.info("discarded the autosaved session");
      ui.recovery.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  // A vocabulary from the user's folders names a plugin that did not come with doodle: a plugin
  // is a program, so nothing runs until the user says so (and the answer is remembered).
  std::vector<PluginRequest> waiting;
  if (const auto& vocabulary = document.scene().vocabulary)
    for (const auto& request : vocabulary->unapproved_plugins)
      if (std::find(ui.plugins_asked.begin(), ui.plugins_asked.end(), request.path) == ui.plugins_asked.end())
        waiting.push_back(request);
  if (!waiting.empty() && !ImGui::IsPopupOpen("Load a plugin?")) ImGui::OpenPopup("Load a plugin?");
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Load a plugin?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Load a plugin?";
    ImGui::Text("The vocabulary '%s' wants to load plugins that did not come with doodle:",
                document.scene().vocabulary ? document.scene().vocabulary->name.c_str() : "");
    for (const auto& request : waiting) ImGui::BulletText("%s  (%s)", request.plugin.c_str(), request.path.c_str());
    ImGui::TextWrapped(
        "A plugin is a program that runs with your rights. Load it only if you trust where it came from.");
    auto answered = [&] {
      for (const auto& request : waiting) ui.plugins_asked.push_back(request.path);
      ImGui::CloseCurrentPopup();
    };
    if (ImGui::Button("Trust and load", ImVec2(150, 0))) {
      for (const auto& request : waiting)
        if (auto approved = approve_plugin(request.path); !approved)
          document.log.error("plugin approval: " + approved.error().text());
        else
          document.log.info("approved plugin " + request.plugin + " (" + request.path + ")");
      answered();
      // The plugin's trial run refuses one that crashes at once; one that crashes later still
      // costs no drawing: the work is on disk before its code runs here.
      ui.autosaver->save_now(document);
      document.reload_vocabularies();
    }
    ImGui::SameLine();
    if (ImGui::Button("Don't load", ImVec2(150, 0)) || app.popup_escape) {
      for (const auto& request : waiting) document.log.info("plugin " + request.plugin + " not loaded");
      answered();
    }
    ImGui::EndPopup();
  }

  open_popup(ui.request_confirm, "Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Unsaved changes";
    ImGui::Text("Save the changes to %s first?", document.display_name().c_str());
    if (ImGui::Button("Save", ImVec2(110, 0)) || app.popup_enter) {
      ImGui::CloseCurrentPopup();
      if (!document.path().empty() && document.save()) {
        remember_recent(ui, document.path());
        continue_pending(app);
      } else {
        start_save_dialog(ui);  // continues the pending action once saved
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(110, 0))) {
      ImGui::CloseCurrentPopup();
      continue_pending(app);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(110, 0)) || app.popup_escape) {
      ui.pending = PendingAction::none;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  open_popup(ui.request_open_dialog, "Open sketch");
  if (ImGui::BeginPopupModal("Open sketch", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Open sketch";
    FileDialogChoice choice = draw_file_dialog(ui, false, app.popup_enter, app.popup_escape);
    if (choice.cancelled || (!choice.path.empty() && open_file(ui, choice.path))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  open_popup(ui.request_save_dialog, "Save sketch as");
  // Kept in the middle as its size changes (the replace question is smaller than the browser).
  ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Save sketch as", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Save sketch as";
    auto save_and_continue = [&](const std::string& path) {
      if (!save_file_as(ui, path)) return;
      ImGui::CloseCurrentPopup();
      if (ui.pending != PendingAction::none) continue_pending(app);
    };
    if (!ui.confirm_replace.empty()) {
      app.open_prompt = "Replace";
      ImGui::Text("%s already exists.", fs::path(ui.confirm_replace).filename().string().c_str());
      ImGui::TextDisabled("%s", fs::path(ui.confirm_replace).parent_path().string().c_str());
      ImGui::Text("Replace it with this sketch?");
      if (ImGui::Button("Replace", ImVec2(110, 0)) || app.popup_enter) {
        std::string path = ui.confirm_replace;
        ui.confirm_replace.clear();
        save_and_continue(path);
      }
      ImGui::SameLine();
      if (ImGui::Button("Back", ImVec2(110, 0)) || app.popup_escape) ui.confirm_replace.clear();
    } else {
      FileDialogChoice choice = draw_file_dialog(ui, true, app.popup_enter, app.popup_escape);
      std::error_code error;
      if (choice.cancelled) {
        ui.pending = PendingAction::none;
        ImGui::CloseCurrentPopup();
      } else if (!choice.path.empty()) {
        bool other_file = fs::absolute(choice.path, error) != fs::absolute(document.path(), error);
        if (fs::exists(choice.path, error) && (document.path().empty() || other_file))
          ui.confirm_replace = choice.path;
        else
          save_and_continue(choice.path);
      }
    }
    ImGui::EndPopup();
  }

  open_popup(ui.request_vocabulary_switch, "Switch vocabulary?");
  if (ImGui::BeginPopupModal("Switch vocabulary?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Switch vocabulary?";
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32);
    ImGui::TextUnformatted(ui.switch_warning.c_str());
    ImGui::PopTextWrapPos();
    std::string preset = ui.switch_vocabulary;
    if (auto next = document.library().get(ui.switch_vocabulary)) preset = next.value()->character_preset;
    std::string use_preset = "Switch and use the " + preset + " preset";
    if (ImGui::Button(use_preset.c_str()) || app.popup_enter) {
      document.apply(edit::SetVocabulary{ui.switch_vocabulary, "", true});
      ImGui::CloseCurrentPopup();
    }
    note_widget(ui, "switch.use_preset");
    ImGui::SameLine();
    if (ImGui::Button("Switch, keep my strokes")) {
      document.apply(edit::SetVocabulary{ui.switch_vocabulary, ""});
      ImGui::CloseCurrentPopup();
    }
    note_widget(ui, "switch.keep_strokes");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || app.popup_escape) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  open_popup(ui.request_export_dialog, "Export");
  if (ImGui::BeginPopupModal("Export", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_prompt = "Export";
    draw_export_dialog(app);
    ImGui::EndPopup();
  }
}

}  // namespace doodle::editor
