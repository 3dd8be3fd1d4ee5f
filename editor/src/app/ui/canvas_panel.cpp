// The canvas: the scene (ground, jump line, character, doodle coloured by token) drawn by the
// SDK's GlRenderer into the window's GL context, ImGui labels over it (gesture names, unknowns,
// token letters, hints), and the pointer input that draws, pans and zooms.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "app/model/label_layout.hpp"
#include "app/model/ui_format.hpp"
#include "app/ui/editor_ui.hpp"

namespace doodle::editor {

namespace {

ImU32 to_imgui(Rgba c, float alpha = 1.0f) {
  return IM_COL32(int(c.r * 255), int(c.g * 255), int(c.b * 255), int(c.a * alpha * 255));
}

Vec2 canvas_to_world(const EditorUi& ui, double window_x, double window_y) {
  return ui.camera.pixel_to_world({window_x - ui.canvas.x, window_y - ui.canvas.y}, int(ui.canvas.w), int(ui.canvas.h));
}

ImVec2 world_to_window(const EditorUi& ui, Vec2 world) {
  Vec2 p = ui.camera.world_to_pixel(world, int(ui.canvas.w), int(ui.canvas.h));
  return ImVec2(float(p.x + ui.canvas.x), float(p.y + ui.canvas.y));
}

// The doodle the canvas shows now: the live one while drawing (and while its animation plays
// out), else the document's.
struct ShownDoodle {
  std::span<const TimedPoint> points;
  std::span<const size_t> stroke_starts;
  std::span<const Token> tokens;
  std::span<const Motion> motions;
  bool live = false;
};

ShownDoodle shown_doodle(const Document& document) {
  const LiveDrawing& live = document.live();
  ShownDoodle shown;
  if ((document.drawing() || document.playing_live()) && live.target() == DrawTarget::motion && !live.points().empty()) {
    shown.points = live.points();
    shown.stroke_starts = live.stroke_starts();
    shown.tokens = live.tokens();
    shown.motions = live.recognition().motions;
    shown.live = true;
    return shown;
  }
  const SceneState& scene = document.scene();
  shown.points = scene.motion.points;
  shown.stroke_starts = scene.motion.stroke_starts;
  shown.tokens = scene.recognition.tokens;
  shown.motions = scene.recognition.motions;
  return shown;
}

// The points a motion was drawn with (its token span) as [first, end), or an empty range.
std::pair<size_t, size_t> motion_points(const Motion& motion, std::span<const Token> tokens, size_t point_count) {
  auto span = motion_point_span(motion, tokens, point_count);
  return span ? std::pair<size_t, size_t>{span->first, span->last + 1} : std::pair<size_t, size_t>{0, 0};
}

}  // namespace

std::vector<GestureHandle> shown_handles(const EditorUi& ui) {
  const Document& document = ui.document;
  if (document.mode() != EditMode::motion || document.drawing() || document.playing_live() ||
      ui.handles_for != document.selected_motion())
    return {};
  return gesture_handles(document.scene().recognition, document.scene().motion, document.selected_motion());
}

namespace {

// The point of the picked gesture's path nearest `at` within a handle's radius, where a press
// takes hold with the soft brush; none when the handles do not show or the press is off the path.
std::optional<GestureHandle> brush_point_under(const EditorUi& ui, Vec2 at) {
  const Document& document = ui.document;
  if (shown_handles(ui).empty()) return std::nullopt;
  const SceneState& scene = document.scene();
  auto span = motion_point_span(scene.recognition.motions[size_t(document.selected_motion())], scene.recognition.tokens,
                                scene.motion.points.size());
  if (!span) return std::nullopt;
  double radius = ui.reshape.handle_radius_px / ui.camera.pixels_per_metre;
  std::optional<GestureHandle> nearest;
  for (size_t i = span->first; i <= span->last; ++i) {
    GestureHandle point{HandleKind::point, i, scene.motion.points[i].position()};
    if (glm::distance(point.position, at) <= radius &&
        (!nearest || glm::distance(point.position, at) < glm::distance(nearest->position, at)))
      nearest = point;
  }
  return nearest;
}

Pose g_pose;  // reused so that an animating frame does not allocate
std::vector<Pose> g_ghosts;
std::vector<Vec2> g_scratch;
// The canvas's labels as laid out this frame (label_layout.hpp), reused frame to frame.
std::vector<LabelBox> g_labels, g_placed;
std::vector<bool> g_moved;
std::vector<ImVec2> g_label_anchors;
std::vector<std::string> g_label_texts;

void add_points_path(DrawList& out, std::span<const TimedPoint> points, size_t first, size_t end, Rgba color,
                     float width, DrawRole role, float dash = 0, float gap = 0) {
  g_scratch.clear();
  for (size_t i = first; i < end; ++i) g_scratch.push_back(points[i].position());
  int index = out.add_path(g_scratch, color, width, role);
  if (index >= 0 && dash > 0) {
    out.paths[size_t(index)].dash = dash;
    out.paths[size_t(index)].gap = gap;
  }
}

void add_polyline(DrawList& out, std::span<const Vec2> points, Rgba color, float width, DrawRole role) {
  out.add_path(points, color, width, role);
}

}  // namespace

void build_canvas_scene(EditorUi& ui, DrawList& out) {
  Document& document = ui.document;
  const SceneState& scene = document.scene();
  const SceneStyle style;
  SceneInput input;
  input.jump_line_height = scene.thresholds.h_walk;
  input.visible = ui.camera.visible(int(ui.canvas.w), int(ui.canvas.h));
  ui.onion_ghosts_shown = 0;

  if (document.mode() == EditMode::motion) {
    if (scene.character.skeleton && document.current_pose(g_pose)) {
      input.skeleton = &*scene.character.skeleton;
      input.pose = &g_pose;
    }
    input.show_skeleton = ui.show_skeleton;
    ShownDoodle shown = shown_doodle(document);
    input.doodle = shown.points;
    input.stroke_starts = shown.stroke_starts;
    input.tokens = shown.tokens;
    input.motions = shown.motions;
    const Animation* animation = document.current_animation();
    double duration = document.current_duration();
    // Onion skin: the ghosts `doodle render --onion` draws, spread over the whole animation, with
    // the current pose solid among them.
    if (ui.show_onion_skin && input.skeleton && animation) {
      sample_onion_ghosts([animation](double t, Pose& pose) { animation->sample_into(t, pose); }, animation->duration(),
                          ui.onion_ghosts, g_ghosts);
      input.ghosts = g_ghosts;
      ui.onion_ghosts_shown = int(g_ghosts.size());
    }
    bool playing = document.playback.playing || shown.live;
    if (document.drawing() || !animation ||
        (!playing && (document.playback.time <= 0 || document.playback.time >= duration - 1e-9)))
      input.played_until = std::numeric_limits<double>::infinity();
    else
      input.played_until = animation->start_time() + document.playback.time;
    build_scene(input, style, out);
    // A motion stroke drawn without a vocabulary (nothing recognizes it): the raw stroke.
    if (document.drawing() && shown.points.empty()) {
      const auto& stroke = document.live().stroke();
      add_points_path(out, stroke, 0, stroke.size(), style.doodle_neutral, style.doodle_width, DrawRole::doodle);
    }
    // Unknown gestures: a dashed red trace over their points.
    for (const Motion& motion : shown.motions) {
      if (motion.type != "unknown") continue;
      auto [first, end] = motion_points(motion, shown.tokens, shown.points.size());
      if (end > first) add_points_path(out, shown.points, first, end, rgb_hex(0xd62828), 6.0f, DrawRole::motion_marker, 8, 6);
    }
    // The selected gesture: a translucent highlight under the pen path.
    int selected = document.selected_motion();
    if (!shown.live && selected >= 0 && selected < int(shown.motions.size())) {
      auto [first, end] = motion_points(shown.motions[size_t(selected)], shown.tokens, shown.points.size());
      if (end > first) add_points_path(out, shown.points, first, end, rgb_hex(0xf2c14e, 0.45f), 14.0f, DrawRole::motion_marker);
    }
    return;
  }

  // Character mode: the strokes as drawn, and the inference stages over them.
  build_scene(input, style, out);
  const CharacterStages& character = scene.character;
  // Under the strokes: the ones a failure names, and the one about to be drawn again.
  for (int culprit : character.culprits)
    if (culprit >= 0 && size_t(culprit) < character.strokes.size())
      add_polyline(out, character.strokes[size_t(culprit)], rgb_hex(0xd62828, 0.35f), 16.0f, DrawRole::motion_marker);
  if (int redraw = document.stroke_to_redraw(); redraw >= 0 && size_t(redraw) < character.strokes.size())
    add_polyline(out, character.strokes[size_t(redraw)], rgb_hex(0xf2c14e, 0.6f), 16.0f, DrawRole::motion_marker);
  for (size_t i = 0; i < character.strokes.size(); ++i) {
    bool link = int(i) < character.links_needed;
    add_polyline(out, character.strokes[i], link ? style.ink : style.annotation_ink,
                 link ? style.character_width : style.annotation_width, link ? DrawRole::character : DrawRole::annotation);
  }
  if (ui.show_boxes) {
    for (const auto& axes : character.axes) {
      auto box = axes.box();
      Vec2 closed[5] = {box[0], box[1], box[2], box[3], box[0]};
      add_polyline(out, closed, rgb_hex(0x7fb3e6), 1.5f, DrawRole::skeleton_bone);
    }
  }
  if (ui.show_axes) {
    for (const auto& axes : character.axes) {
      Vec2 major[2] = {axes.major_end_a(), axes.major_end_b()};
      add_polyline(out, major, rgb_hex(0x3aa66b), 2.0f, DrawRole::skeleton_bone);
      Vec2 minor[2] = {axes.mean + axes.minor * axes.minor_min, axes.mean + axes.minor * axes.minor_max};
      add_polyline(out, minor, rgb_hex(0x3aa66b, 0.5f), 1.2f, DrawRole::skeleton_bone);
    }
  }
  if (ui.show_character_skeleton && character.skeleton) {
    const Skeleton& skeleton = *character.skeleton;
    Pose sketched;
    sketched.hip = skeleton.sketched_joints[size_t(JointId::hip)];
    for (const auto& bone : skeleton.bones) sketched.world_angles.push_back(bone.sketched_angle);
    for (const auto& frame : bone_frames(skeleton, sketched)) {
      Vec2 bone[2] = {frame.start, frame.end};
      add_polyline(out, bone, style.skeleton, style.skeleton_width * 1.5f, DrawRole::skeleton_bone);
    }
  }
  if (ui.show_joints) {
    for (const auto& joint : character.joints) {
      Vec2 dot[1] = {joint.position};
      add_polyline(out, dot, style.skeleton, style.skeleton_joint_size * 1.4f, DrawRole::skeleton_joint);
    }
  }
  if (document.drawing()) {
    const auto& stroke = document.live().stroke();
    add_points_path(out, stroke, 0, stroke.size(), style.ink, style.character_width, DrawRole::character);
  }
}

namespace {

// A line of the canvas's status, wrapped to the canvas's width; returns the height it took.
float add_wrapped_text(ImDrawList* draw, const EditorUi& ui, float y, ImU32 color, const char* text) {
  float wrap = std::max(50.0f, ui.canvas.w - 20);
  draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(ui.canvas.x + 10, y), color, text, nullptr, wrap);
  return ImGui::CalcTextSize(text, nullptr, false, wrap).y;
}

// Where the soft brush would take hold: with the pointer on the picked gesture's path away from
// its handles (or while the brush drags), the stretch of path it moves, as wide as its radius.
void draw_brush_reach(EditorUi& ui, ImDrawList* draw) {
  const MotionPoints& motion = ui.document.scene().motion;
  std::optional<GestureHandle> point;
  if (ui.handle_drag.active()) {
    if (ui.handle_drag.handle().kind == HandleKind::point) point = ui.handle_drag.handle();
  } else if (ImGuiIO& io = ImGui::GetIO(); ui.canvas.contains(io.MousePos.x, io.MousePos.y) && !io.WantCaptureMouse) {
    Vec2 at = canvas_to_world(ui, io.MousePos.x, io.MousePos.y);
    auto handles = shown_handles(ui);
    if (!handle_under(handles, at, ui.reshape.handle_radius_px / ui.camera.pixels_per_metre))
      point = brush_point_under(ui, at);
  }
  ui.brush_reach = 0;
  if (!point || point->point >= motion.points.size()) return;
  DragFalloff reach = brush_falloff(motion, point->point, ui.reshape.brush_radius_m);
  ui.brush_reach = int(reach.fixed_after - reach.fixed_before + 1);
  for (size_t i = reach.fixed_before; i < reach.fixed_after; ++i)
    draw->AddLine(world_to_window(ui, motion.points[i].position()), world_to_window(ui, motion.points[i + 1].position()),
                  IM_COL32(110, 70, 200, 130), 7.0f);
  draw->AddCircle(world_to_window(ui, point->position), float(ui.reshape.handle_radius_px) * 0.5f,
                  IM_COL32(40, 40, 50, 200), 0, 1.5f);
}

}  // namespace

void draw_canvas_overlay(EditorUi& ui) {
  Document& document = ui.document;
  const SceneState& scene = document.scene();
  const SceneStyle style;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  ImVec2 clip_min(ui.canvas.x, ui.canvas.y), clip_max(ui.canvas.x + ui.canvas.w, ui.canvas.y + ui.canvas.h);
  draw->PushClipRect(clip_min, clip_max, true);
  char text[160];

  if (document.mode() == EditMode::motion) {
    ShownDoodle shown = shown_doodle(document);
    if (ui.show_token_letters) {
      for (const Token& token : shown.tokens) {
        size_t middle = std::min((token.first + token.last) / 2, shown.points.size() ? shown.points.size() - 1 : 0);
        if (shown.points.empty()) break;
        ImVec2 p = world_to_window(ui, shown.points[middle].position());
        text[0] = token.symbol, text[1] = 0;
        draw->AddText(ImVec2(p.x + 5, p.y - 18), to_imgui(style.token_color(token.symbol)), text);
      }
    }
    if (ui.show_gesture_names) {
      // Laid out first (label_layout.hpp), so that close gestures' names never cover each other;
      // one moved off its apex gets a leader line to it.
      g_labels.clear();
      g_label_texts.resize(shown.motions.size());
      g_label_anchors.clear();
      for (size_t i = 0; i < shown.motions.size(); ++i) {
        const Motion& motion = shown.motions[i];
        Vec2 anchor = motion.type == "stand" ? Vec2{motion.start.x, 0.15} : motion.apex;
        ImVec2 p = world_to_window(ui, anchor);
        g_label_texts[i] = motion_name(motion);
        ImVec2 size = ImGui::CalcTextSize(g_label_texts[i].c_str());
        g_labels.push_back({p.x - size.x * 0.5f - 4, p.y - size.y - 24, size.x + 8, size.y + 4});
        g_label_anchors.push_back(p);
      }
      layout_labels(g_labels, 2, g_placed, g_moved);
      // Where each name is, for picking a gesture there (a click selects it and shows its handles).
      ui.gesture_labels.clear();
      for (size_t i = 0; i < shown.motions.size(); ++i) {
        const Motion& motion = shown.motions[i];
        const LabelBox& box = g_placed[i];
        ui.gesture_labels.push_back({box.x, box.y, box.w, box.h});
        if (!shown.live && i < kNamedGestureWidgets)
          ui.widgets["canvas.gesture." + std::to_string(i)] = ui.gesture_labels.back();
        bool selected = !shown.live && int(i) == document.selected_motion();
        ImU32 color = motion.type == "unknown" ? IM_COL32(214, 40, 40, 255) : motion_color(motion.type);
        if (g_moved[i])
          draw->AddLine(g_label_anchors[i], ImVec2(box.x + box.w * 0.5f, box.y + box.h), color, 1.0f);
        draw->AddRectFilled(ImVec2(box.x, box.y), ImVec2(box.x + box.w, box.y + box.h),
                            selected ? IM_COL32(242, 193, 78, 235) : IM_COL32(255, 255, 255, 215), 4.0f);
        draw->AddRect(ImVec2(box.x, box.y), ImVec2(box.x + box.w, box.y + box.h), color, 4.0f, 0, 1.5f);
        draw->AddText(ImVec2(box.x + 4, box.y + 2), color, g_label_texts[i].c_str());
      }
    }
    // The picked gesture's handles: drag one to reshape the gesture (the apex filled).
    float radius = float(ui.reshape.handle_radius_px);
    for (const GestureHandle& handle : shown_handles(ui)) {
      ImVec2 p = world_to_window(ui, handle.position);
      bool grabbed = ui.handle_drag.active() && ui.handle_drag.handle().kind == handle.kind;
      ImU32 fill = handle.kind == HandleKind::apex || grabbed ? IM_COL32(242, 193, 78, 255) : IM_COL32(255, 255, 255, 235);
      draw->AddCircleFilled(p, radius * 0.7f, fill);
      draw->AddCircle(p, radius * 0.7f, IM_COL32(40, 40, 50, 255), 0, 2.0f);
      ui.widgets[std::string("canvas.handle.") + to_string(handle.kind)] = {p.x - radius, p.y - radius, 2 * radius, 2 * radius};
    }
    draw_brush_reach(ui, draw);
    // Hints and status along the top of the canvas.
    const char* mode_text = document.drawing() ? "Motion: drawing..." : "Motion mode";
    draw->AddText(ImVec2(ui.canvas.x + 10, ui.canvas.y + 8), IM_COL32(40, 40, 50, 255), mode_text);
    // Without a character, draw_canvas_message says why, with the buttons that fix it.
    if (scene.character.skeleton && scene.motion.points.empty() && !document.drawing()) {
      const char* hint = "Draw a motion from the character's feet: low arcs walk, high arcs jump, a loop at the top flips,"
                         " holding the pen still stands.";
      ImVec2 size = ImGui::CalcTextSize(hint);
      draw->AddText(ImVec2(ui.canvas.x + (ui.canvas.w - size.x) * 0.5f, ui.canvas.y + 40), IM_COL32(60, 60, 70, 255), hint);
    }
  } else {
    const CharacterStages& character = scene.character;
    std::snprintf(text, sizeof text, "Character mode: %d of %d links drawn", character.links_drawn(), character.links_needed);
    draw->AddText(ImVec2(ui.canvas.x + 10, ui.canvas.y + 8), IM_COL32(40, 40, 50, 255), text);
    float y = ui.canvas.y + 28;
    if (!character.failed) y += add_wrapped_text(draw, ui, y, IM_COL32(40, 110, 60, 255), character.status.c_str());
    else y += ui.canvas_message_height;  // draw_canvas_message says it, with its buttons
    if (int redraw = document.stroke_to_redraw(); redraw >= 0) {
      std::snprintf(text, sizeof text, "Draw stroke %d again: it takes the place of the highlighted one.", redraw + 1);
      add_wrapped_text(draw, ui, y + 4, IM_COL32(150, 100, 0, 255), text);
    }
    // The strokes a failure names, named where they are.
    for (int culprit : character.culprits) {
      if (culprit < 0 || size_t(culprit) >= character.axes.size()) continue;
      ImVec2 p = world_to_window(ui, character.axes[size_t(culprit)].major_end_b());
      std::snprintf(text, sizeof text, "stroke %d", culprit + 1);
      ImVec2 size = ImGui::CalcTextSize(text);
      draw->AddRectFilled(ImVec2(p.x + 6, p.y - 2), ImVec2(p.x + size.x + 12, p.y + size.y + 2), IM_COL32(255, 235, 235, 230), 3);
      draw->AddRect(ImVec2(p.x + 6, p.y - 2), ImVec2(p.x + size.x + 12, p.y + size.y + 2), IM_COL32(214, 40, 40, 255), 3);
      draw->AddText(ImVec2(p.x + 9, p.y), IM_COL32(180, 30, 30, 255), text);
    }
    // Labels on the links once known: beside each link (right of its outline, so that what is
    // drawn on it stays visible), laid out so that none covers another, with a leader line to it.
    g_labels.clear();
    g_label_anchors.clear();
    for (size_t i = 0; i < character.labels.size() && i < character.axes.size(); ++i) {
      ImVec2 p = world_to_window(ui, character.axes[i].mean);
      float right = p.x;
      for (const Vec2& point : character.strokes[i]) right = std::max(right, world_to_window(ui, point).x);
      ImVec2 size = ImGui::CalcTextSize(to_string(character.labels[i]));
      g_labels.push_back({right + 8, p.y - size.y * 0.5f - 2, size.x + 6, size.y + 4});
      g_label_anchors.push_back(p);
    }
    layout_labels(g_labels, 2, g_placed, g_moved);
    for (size_t i = 0; i < g_placed.size(); ++i) {
      const LabelBox& box = g_placed[i];
      draw->AddLine(g_label_anchors[i], ImVec2(box.x, box.y + box.h * 0.5f), IM_COL32(150, 30, 30, 160), 1.0f);
      draw->AddRectFilled(ImVec2(box.x, box.y), ImVec2(box.x + box.w, box.y + box.h), IM_COL32(255, 255, 255, 215), 3);
      draw->AddText(ImVec2(box.x + 3, box.y + 2), IM_COL32(150, 30, 30, 255), to_string(character.labels[i]));
    }
    if (character.labels.empty()) {
      for (size_t i = 0; i < character.axes.size(); ++i) {
        ImVec2 p = world_to_window(ui, character.axes[i].mean);
        std::snprintf(text, sizeof text, "%zu", i + 1);
        draw->AddText(p, IM_COL32(60, 60, 120, 255), text);
      }
    }
  }
  draw->PopClipRect();
}

void draw_canvas_message(EditorUi& ui) {
  Document& document = ui.document;
  const CharacterStages& character = document.scene().character;
  bool motion = document.mode() == EditMode::motion;
  ui.canvas_message_height = 0;
  ui.canvas_message.clear();
  if (document.drawing() || (motion ? character.skeleton.has_value() : !character.failed)) return;
  // A window of its own over the canvas's top: the message wraps at the canvas's width, and the
  // fix is offered where the message is, not on another tab.
  ImGui::SetNextWindowPos(ImVec2(ui.canvas.x + 6, ui.canvas.y + 26));
  ImGui::SetNextWindowSize(ImVec2(std::max(120.0f, ui.canvas.w - 12), 0));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("##canvas_message", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.78f, 0.16f, 0.1f, 1));
  std::string text = (motion ? "No character yet: " : "") + character.status;
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
  note_widget(ui, "canvas.message");
  ui.canvas_message = text;
  const std::string& vocabulary = document.content().sketch.vocabulary;
  std::string preset = document.scene().vocabulary ? document.scene().vocabulary->character_preset : vocabulary;
  std::string use_preset = "Use the " + preset + " preset";
  if (ImGui::Button(use_preset.c_str())) document.apply(edit::UsePresetCharacter{""});
  note_widget(ui, "canvas.use_preset");
  ImGui::SameLine();
  if (ImGui::Button("Redraw character")) document.apply(edit::RedrawCharacter{});
  note_widget(ui, "canvas.redraw_character");
  if (character.culprits.size() == 1 && !character.from_preset) {
    ImGui::SameLine();
    std::string redraw = "Redraw stroke " + std::to_string(character.culprits[0] + 1);
    if (ImGui::Button(redraw.c_str())) document.redraw_character_stroke(character.culprits[0]);
  }
  if (motion) {
    ImGui::SameLine();
    if (ImGui::Button("Character mode (C)")) document.set_mode(EditMode::character);
  }
  ui.canvas_message_height = ImGui::GetWindowHeight() + 4;
  ImGui::End();
}

namespace {

// A press on the canvas that reshapes rather than draws: on a handle of the picked gesture, or
// (the soft brush) on its path; a press on a gesture's name picks that gesture. True when taken.
bool press_reshapes(EditorUi& ui, double x, double y) {
  Document& document = ui.document;
  if (document.mode() != EditMode::motion) return false;
  for (size_t i = 0; i < ui.gesture_labels.size(); ++i) {
    if (!ui.gesture_labels[i].contains(x, y)) continue;
    document.select_motion(int(i));
    ui.handles_for = document.selected_motion();
    ui.right_tab_request = 0;
    return true;
  }
  auto handles = shown_handles(ui);
  if (handles.empty()) return false;
  Vec2 at = canvas_to_world(ui, x, y);
  double radius = ui.reshape.handle_radius_px / ui.camera.pixels_per_metre;
  if (auto handle = handle_under(handles, at, radius)) {
    ui.handle_drag.begin(document, *handle, at, ui.reshape);
    return true;
  }
  auto nearest = brush_point_under(ui, at);
  if (!nearest) return false;
  ui.handle_drag.begin(document, *nearest, at, ui.reshape);
  return true;
}

}  // namespace

void process_canvas_input(EditorUi& ui) {
  Document& document = ui.document;
  ImGuiIO& io = ImGui::GetIO();
  bool over_ui = io.WantCaptureMouse && !ui.drawing && !ui.panning && !ui.handle_drag.active();
  bool modal = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  for (const PointerEvent& event : ui.events) {
    bool inside = ui.canvas.contains(event.x, event.y) && !over_ui && !modal;
    switch (event.kind) {
      case PointerEvent::press:
        if (event.button == 0 && inside && !ui.panning && !ui.drawing && !ui.handle_drag.active() &&
            press_reshapes(ui, event.x, event.y)) {
          break;
        } else if (event.button == 0 && inside && !ui.panning && !ui.drawing && !ui.handle_drag.active()) {
          ui.handles_for = -1;  // drawing on: the handles go
          // The live reading hands this stroke to the plugins: the last edit is in the crash
          // copy first (the autosave worker makes it within a frame, but the pen may be quicker).
          if (ui.autosaver) ui.autosaver->crash_copy_now(document);
          document.pen_down(canvas_to_world(ui, event.x, event.y), event.time);
          ui.drawing = true;
          ui.pending_latency_events.push_back(event.time);
        } else if ((event.button == 1 || event.button == 2) && inside && !ui.drawing) {
          ui.panning = true;
          ui.pan_last_x = event.x, ui.pan_last_y = event.y;
        }
        break;
      case PointerEvent::move:
        if (ui.handle_drag.active()) {
          ui.handle_drag.move(document, canvas_to_world(ui, event.x, event.y));
          ui.handles_for = document.selected_motion();
        } else if (ui.drawing) {
          document.pen_move(canvas_to_world(ui, event.x, event.y), event.time);
          ui.pending_latency_events.push_back(event.time);
        } else if (ui.panning) {
          double scale = ui.camera.pixels_per_metre;
          ui.camera.center.x -= (event.x - ui.pan_last_x) / scale;
          ui.camera.center.y += (event.y - ui.pan_last_y) / scale;
          ui.pan_last_x = event.x, ui.pan_last_y = event.y;
        }
        break;
      case PointerEvent::release:
        if (event.button == 0 && ui.handle_drag.active()) {
          ui.handle_drag.move(document, canvas_to_world(ui, event.x, event.y));
          ui.handle_drag.end();
          ui.handles_for = document.selected_motion();
        } else if (event.button == 0 && ui.drawing) {
          document.pen_move(canvas_to_world(ui, event.x, event.y), event.time);
          document.pen_up(event.time);
          ui.drawing = false;
        } else if (event.button == 1 || event.button == 2) {
          ui.panning = false;
        }
        break;
      case PointerEvent::scroll:
        if (inside) {
          Vec2 before = canvas_to_world(ui, event.x, event.y);
          ui.camera.pixels_per_metre = std::clamp(ui.camera.pixels_per_metre * std::pow(1.15, event.wheel), 20.0, 3000.0);
          Vec2 after = canvas_to_world(ui, event.x, event.y);
          ui.camera.center += before - after;
        }
        break;
    }
  }
  ui.events.clear();
  // Lost the drag (e.g. a prompt opened): end the stroke rather than leave it hanging.
  if (ui.drawing && !document.drawing()) ui.drawing = false;
}

unsigned motion_color(const std::string& type, float alpha) {
  static const ImU32 palette[] = {
      IM_COL32(59, 125, 216, 255), IM_COL32(232, 136, 58, 255), IM_COL32(58, 166, 107, 255),
      IM_COL32(155, 89, 182, 255), IM_COL32(214, 79, 106, 255), IM_COL32(42, 163, 163, 255),
      IM_COL32(160, 120, 40, 255), IM_COL32(90, 90, 200, 255),
  };
  if (type == "unknown") return IM_COL32(214, 40, 40, int(255 * alpha));
  if (type == "stand") return IM_COL32(120, 120, 130, int(255 * alpha));
  uint32_t hash = 2166136261u;
  for (char c : type) hash = (hash ^ uint8_t(c)) * 16777619u;
  ImU32 color = palette[hash % (sizeof palette / sizeof palette[0])];
  return (color & 0x00ffffffu) | (ImU32(255 * alpha) << 24);
}

}  // namespace doodle::editor
