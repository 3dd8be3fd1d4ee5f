// The log panel: what loaded, what failed and why, and the editor's own performance figures.
#include <imgui.h>

#include "app/ui/editor_ui.hpp"

namespace doodle::editor {

void section_heading(const char* text) {
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextDisabled("%s", text);
}

void draw_log_panel(EditorUi& ui) {
  EventLog& log = ui.document.log;
  const PerformanceStats& stats = ui.stats;
  ImGui::Text("frames %llu; frame ms median %.1f, p95 %.1f, worst %.1f", (unsigned long long)stats.frames,
              percentile(stats.frame_ms, 0.5), percentile(stats.frame_ms, 0.95), percentile(stats.frame_ms, 1.0));
  ImGui::Text("pointer -> screen ms median %.1f, worst %.1f", percentile(stats.latency_ms, 0.5),
              percentile(stats.latency_ms, 1.0));
  if (ImGui::Button("Clear log")) log.clear();
  ImGui::SameLine();
  ImGui::TextDisabled("%zu messages", log.entries().size());
  ImGui::BeginChild("log", ImVec2(0, 0), true);
  for (const auto& entry : log.entries()) {
    ImVec4 color = entry.level == LogLevel::error     ? ImVec4(0.8f, 0.15f, 0.1f, 1)
                   : entry.level == LogLevel::warning ? ImVec4(0.75f, 0.45f, 0.0f, 1)
                                                      : ImVec4(0.2f, 0.2f, 0.25f, 1);
    ImGui::TextColored(ImVec4(0.5f, 0.5f, 0.55f, 1), "%7.1f", entry.time);
    ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, color);
    ImGui::TextWrapped("%s", entry.text.c_str());
    ImGui::PopStyleColor();
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 4) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
}

}  // namespace doodle::editor
