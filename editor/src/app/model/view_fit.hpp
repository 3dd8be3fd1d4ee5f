// What the canvas shows: the view a new document opens with, "Fit" (the doodle and the character
// where it starts and where it ends up), and the view kept across a resize with the ground in it.
// Pure functions of the scene and the canvas's size in pixels; no ImGui.
#pragma once
#include <doodle/render.hpp>

#include "app/model/scene_state.hpp"

namespace doodle::editor {

// A new document's view: 3.4 m of height, the character at x = 0 0.9 m from the left edge, the
// ground 0.35 m above the bottom.
Camera2D default_view(double width, double height);

// What Fit shows: the ground under the character standing at the doodle's start (its height),
// every point of the doodle, and the character where the animation ends. Empty without a
// character and a doodle.
Bounds content_bounds(const SceneState& scene);

// The default view when `content` lies within it (a new document, a short doodle); otherwise the
// content and the ground under it, zoomed out to fit with a margin, never closer than the
// default view.
Camera2D fit_view(const Bounds& content, double width, double height);

// The canvas went from old_width x old_height to width x height pixels: the same height of the
// world stays in view and the world point at the bottom-left corner stays there, so the ground
// stays where it was; a ground that was out of view is brought back near the bottom.
Camera2D resized_view(const Camera2D& camera, double old_width, double old_height, double width, double height);

// Playing with Follow on: the view moves sideways only when the character's hip (at hip_x) leaves
// the middle 60 % of the canvas, so that it stays in view without the picture jittering.
Camera2D followed_view(const Camera2D& camera, double hip_x, double width);

// Whether the ground line (y = 0) is inside the view.
bool ground_in_view(const Camera2D& camera, double width, double height);

}  // namespace doodle::editor
