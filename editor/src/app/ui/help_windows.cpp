// Help, drawn in the app: the getting-started guide (sketch a character, draw a doodle, tune a
// gesture; the first run opens it, and the editor's settings remember that it was shown), the
// keyboard shortcuts and where the documentation is. The Help menu and F1 open them.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include <doodle/vocabulary.hpp>

#include "app/ui/editor_host.hpp"

namespace doodle::editor {

namespace fs = std::filesystem;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// The pictures of the guide, in a box `size` pixels at `origin`, with y up from `ground`.
struct Sketchpad {
  ImDrawList* draw;
  ImVec2 origin, size;
  float ground;  // pixels above the box's bottom
  float scale;   // pixels per metre
  ImVec2 at(float x, float y) const { return ImVec2(origin.x + x * scale, origin.y + size.y - ground - y * scale); }
  void ellipse(float ax, float ay, float bx, float by, float half_width, ImU32 color) const {
    ImVec2 a = at(ax, ay), b = at(bx, by);
    float cx = (a.x + b.x) / 2, cy = (a.y + b.y) / 2, length = std::hypot(b.x - a.x, b.y - a.y) / 2;
    float ux = (b.x - a.x) / (2 * length), uy = (b.y - a.y) / (2 * length), w = half_width * scale;
    ImVec2 points[24];
    for (int k = 0; k < 24; ++k) {
      float t = 2 * kPi * k / 24, along = length * 1.08f * std::cos(t), across = w * std::sin(t);
      points[k] = ImVec2(cx + ux * along - uy * across, cy + uy * along + ux * across);
    }
    draw->AddPolyline(points, 24, color, ImDrawFlags_Closed, 2.0f);
  }
  void arc(float x0, float x1, float height, ImU32 color, float loop = 0) const {
    ImVec2 points[64];
    int n = 0;
    for (int i = 0; i <= 40; ++i) {
      float u = i / 40.0f;
      points[n++] = at(x0 + (x1 - x0) * u, height * std::sin(kPi * u));
      if (loop > 0 && i == 20) {  // a loop at the top: a flip
        ImVec2 top = points[n - 1];
        for (int k = 1; k < 20; ++k) {
          float phi = -2 * kPi * k / 20;
          points[n++] = ImVec2(top.x + loop * scale * std::sin(phi), top.y + loop * scale * (1 - std::cos(phi)));
        }
      }
    }
    draw->AddPolyline(points, n, color, 0, 2.5f);
  }
  void text(float x, float y, ImU32 color, const char* label) const { draw->AddText(at(x, y), color, label); }
  void ground_line() const {
    draw->AddLine(ImVec2(origin.x, origin.y + size.y - ground), ImVec2(origin.x + size.x, origin.y + size.y - ground),
                  IM_COL32(90, 90, 100, 255), 2.0f);
  }
};

const ImU32 kInk = IM_COL32(40, 40, 50, 255), kBlue = IM_COL32(59, 125, 216, 255), kRed = IM_COL32(190, 50, 40, 255);

// The 7 links of a side-view human with their numbers: what step 1 asks the user to draw.
void draw_human(const Sketchpad& pad, float x, bool numbers) {
  struct Link {
    float ax, ay, bx, by, w;
  };
  const Link links[] = {{x, 1.46f, x, 1.75f, 0.11f},          {x, 0.9f, x, 1.45f, 0.14f},
                        {x, 1.38f, x + 0.16f, 1.12f, 0.045f}, {x + 0.16f, 1.12f, x + 0.36f, 0.98f, 0.04f},
                        {x, 0.9f, x + 0.06f, 0.5f, 0.065f},   {x + 0.06f, 0.5f, x, 0.09f, 0.055f},
                        {x, 0.09f, x + 0.24f, 0.04f, 0.04f}};
  char label[4];
  for (int i = 0; i < 7; ++i) {
    const Link& l = links[i];
    pad.ellipse(l.ax, l.ay, l.bx, l.by, l.w, kInk);
    if (numbers) {
      std::snprintf(label, sizeof label, "%d", i + 1);
      pad.text((l.ax + l.bx) / 2 + 0.12f, (l.ay + l.by) / 2 + 0.05f, kBlue, label);
    }
  }
}

void guide_picture(int page, ImVec2 size) {
  ImVec2 origin = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(250, 250, 247, 255), 4);
  Sketchpad pad{draw, origin, size, 18, size.y / 2.1f};
  pad.ground_line();
  if (page == 0) {
    draw_human(pad, 0.5f, true);
    pad.text(1.2f, 1.55f, kInk, "head, torso, upper arm, lower arm,");
    pad.text(1.2f, 1.35f, kInk, "upper leg, lower leg, foot:");
    pad.text(1.2f, 1.15f, kInk, "one stroke each, any order");
    pad.ellipse(0.54f, 1.64f, 0.57f, 1.64f, 0.02f, kRed);  // an eye: an annotation
    pad.text(1.2f, 0.8f, kRed, "more strokes (an eye, a hat)");
    pad.text(1.2f, 0.6f, kRed, "stick to the nearest part");
  } else if (page == 1) {
    draw_human(pad, 0.3f, false);
    pad.arc(0.3f, 0.9f, 0.2f, kBlue);
    pad.arc(0.9f, 1.5f, 0.2f, kBlue);
    pad.text(0.55f, 0.45f, kBlue, "walk");
    pad.arc(1.5f, 2.6f, 0.9f, IM_COL32(58, 166, 107, 255));
    pad.text(1.85f, 1.15f, IM_COL32(58, 166, 107, 255), "jump");
    pad.arc(2.6f, 3.7f, 1.0f, IM_COL32(155, 89, 182, 255), 0.18f);
    pad.text(2.75f, 1.55f, IM_COL32(155, 89, 182, 255), "front flip");
    // The dashed jump line: arcs above it jump.
    for (float x = 0; x < size.x; x += 14)
      draw->AddLine(ImVec2(origin.x + x, pad.at(0, 0.4f).y), ImVec2(origin.x + x + 7, pad.at(0, 0.4f).y),
                    IM_COL32(150, 150, 160, 255), 1.0f);
  } else {
    pad.arc(0.4f, 1.6f, 0.3f, kBlue);
    ImVec2 apex = pad.at(0.7f, 0.3f * std::sin(kPi * 0.25f));
    draw->AddCircleFilled(apex, 5, kRed);
    pad.text(0.55f, 0.45f, kRed, "apex early: tiptoe");
    pad.text(0.4f, 1.6f, kInk, "Inspector: why this gesture");
    pad.text(0.4f, 1.4f, kInk, "tiptoe_alpha  [====|-----]  0.35");
    pad.text(0.4f, 1.2f, kInk, "h_walk        [=====|----]  0.40");
    pad.text(2.2f, 0.9f, kInk, "drag a slider:");
    pad.text(2.2f, 0.7f, kInk, "the doodle is read again");
  }
  ImGui::Dummy(size);
}

const char* const kGuideTitles[] = {"1. Sketch a character", "2. Draw a doodle", "3. Tune a gesture"};
const char* const kGuideTexts[] = {
    "A character starts ready: the preset human stands on the left, so you may go straight to step 2. To draw "
    "your own, press Ctrl+R (Redraw character) and draw its 7 body parts, each as one closed stroke, side by side "
    "as seen from the side. The counter on the canvas says how many are left; the skeleton appears with the "
    "last one, or a message names the stroke to redraw. Strokes drawn after that (eyes, a hat) are annotations "
    "that move with the nearest part.",
    "Press M (Motion mode) and draw from the character's feet to the right, as one pen stroke or several. Low "
    "arcs walk, arcs above the dashed jump line jump, a loop at the top flips, holding the pen still stands. The "
    "character moves while you draw; afterwards Space plays it again and F fits it all in view. The timeline "
    "below has a block for each gesture.",
    "Click a gesture's block on the timeline: the Inspector says how it was read and why (its token word, the "
    "motions that matched, its apex and alpha). Below it every threshold of the vocabulary is a slider: drag "
    "one and the whole doodle is read and animated again at once. Ctrl+Z undoes it; File > Export writes the "
    "animation as a video, GIF, glTF or BVH.",
};

struct Shortcut {
  const char* action;
  const char* keys;
};
const Shortcut kShortcuts[] = {
    {"Getting started (this guide)", "F1"},
    {"New / Open / Save / Save as", "Ctrl+N / Ctrl+O / Ctrl+S / Ctrl+Shift+S"},
    {"Export (the last settings)", "Ctrl+E"},
    {"Undo / Redo", "Ctrl+Z / Ctrl+Shift+Z (or Ctrl+Y)"},
    {"Clear motion", "Ctrl+Backspace"},
    {"Redraw character", "Ctrl+R"},
    {"Character mode / Motion mode", "C / M"},
    {"Play-Pause / Replay / Loop", "Space / R / L"},
    {"Playback slower / faster / normal", "[ / ] / \\"},
    {"Soft brush smaller / larger (a gesture's handles showing)", "[ / ]"},
    {"Fit the doodle and character", "F"},
    {"Zoom in / out / default view", "+ / - / Home (or the wheel)"},
    {"Pan", "middle or right drag"},
    {"Gesture sheet", "G"},
    {"Onion skin", "O"},
    {"Quit", "Ctrl+Q"},
};

void draw_guide(EditorHost& app) {
  EditorUi& ui = app.ui;
  bool was_open = ui.show_guide;
  if (!ui.show_guide) return;
  ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(600, 0), ImGuiCond_Appearing);
  if (ImGui::Begin("Getting started###guide", &ui.show_guide,
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse)) {
    // A click turns the page from the next frame on, so that a frame's buttons are its page's.
    const int page = std::clamp(ui.guide_page, 0, 2);
    int turn_to = page;
    ImGui::TextDisabled("Step %d of 3", page + 1);
    ImGui::SameLine();
    ImGui::TextUnformatted(kGuideTitles[page]);
    guide_picture(page, ImVec2(ImGui::GetContentRegionAvail().x, 170));
    ImGui::TextWrapped("%s", kGuideTexts[page]);
    ImGui::Separator();
    ImGui::BeginDisabled(page == 0);
    if (ImGui::Button("Back", ImVec2(90, 0))) turn_to = page - 1;
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (page < 2) {
      if (ImGui::Button("Next", ImVec2(90, 0))) turn_to = page + 1;
      note_widget(ui, "guide.next");
      ImGui::SameLine();
    }
    if (ImGui::Button(page < 2 ? "Close" : "Start drawing", ImVec2(110, 0))) ui.show_guide = false;
    note_widget(ui, "guide.close");
    ImGui::SameLine();
    ImGui::TextDisabled("F1 opens it again; Help has the rest.");
    ui.guide_page = turn_to;
  }
  ImGui::End();
  // The first run's guide is shown once: closing it is remembered in the editor's settings.
  if (was_open && !ui.show_guide && !ui.settings.guide_seen) {
    ui.settings.guide_seen = true;
    save_settings(ui);
  }
}

void draw_shortcuts(EditorUi& ui) {
  if (!ui.show_shortcuts) return;
  ImGui::SetNextWindowSize(ImVec2(520, 0), ImGuiCond_Appearing);
  if (ImGui::Begin("Keyboard shortcuts", &ui.show_shortcuts, ImGuiWindowFlags_NoSavedSettings)) {
    if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
      for (const Shortcut& shortcut : kShortcuts) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(shortcut.action);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(shortcut.keys);
      }
      ImGui::EndTable();
    }
    ImGui::TextDisabled(
        "The menus show each item's shortcut beside it; the toolbar's buttons show theirs when hovered.");
  }
  ImGui::End();
}

void draw_documentation(EditorUi& ui) {
  if (!ui.show_documentation) return;
  ImGui::SetNextWindowSize(ImVec2(600, 0), ImGuiCond_Appearing);
  if (ImGui::Begin("Documentation", &ui.show_documentation, ImGuiWindowFlags_NoSavedSettings)) {
    std::string docs = bundled_data_dir("docs");
    if (docs.empty()) {
      ImGui::TextWrapped(
          "The documentation did not come with this build; it is in the docs/ folder of doodle's sources.");
    } else {
      ImGui::TextWrapped("The documentation is in %s (Markdown, readable in any text editor):", docs.c_str());
      const char* files[][2] = {{"user-guide.md", "drawing characters and doodles, the command line"},
                                {"editor.md", "this editor: modes, panels, files, export"},
                                {"vocabulary.md", "every gesture and how to draw it"},
                                {"plugins.md", "writing motion plugins"}};
      for (const auto& [file, what] : files) {
        std::string path = (fs::path(docs) / file).string();
        ImGui::BulletText("%s: %s", file, what);
        ImGui::SameLine();
        ImGui::TextDisabled("%s", path.c_str());
      }
    }
    ImGui::Spacing();
    ImGui::TextWrapped("In the app: Help > Getting started (F1), the gesture sheet (G), and the keyboard shortcuts.");
  }
  ImGui::End();
}

}  // namespace

void draw_help_windows(EditorHost& app) {
  draw_guide(app);
  draw_shortcuts(app.ui);
  draw_documentation(app.ui);
}

}  // namespace doodle::editor
