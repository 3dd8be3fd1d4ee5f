// A sketch over its scene seen from the scene camera (docs/scene.md): the proxies as shaded faces,
// the ground below the horizon, the character as lines between its placed joints and the doodle
// as drawn, in a DrawList in the camera's image coordinates (image_camera maps them to pixels).
#pragma once
#include <doodle/placement.hpp>
#include <doodle/render.hpp>

#include <limits>
#include <span>

namespace doodle {

struct SceneViewStyle {
  Rgba sky = rgb_hex(0xdfe8ef), ground = rgb_hex(0xb9b3a4), proxy = rgb_hex(0xc98e62), outline = rgb_hex(0x4a4036);
  Rgba character = rgb_hex(0x2b2b33), doodle = rgb_hex(0x2f6fd0, 0.8f);
  float character_width = 4, doodle_width = 2.5f, outline_width = 1;
  // Onion-skin ghosts: this ink mixed towards the sky from ghost_fade_oldest (the first ghost) to
  // ghost_fade_newest (the last), opaque so that crossing limbs do not darken.
  Rgba ghost = rgb_hex(0x56648a);
  float ghost_fade_oldest = 0.75f, ghost_fade_newest = 0.35f, ghost_width = 2.6f;
  float unplayed_fade = 0.55f;  // the doodle not yet played is mixed this much towards the sky
};

// Maps image coordinates (origin at the centre, y up, one unit = half the height) to the pixels
// of a width x height viewport.
Camera2D image_camera(int width, int height);

// The proxies (faces towards the camera, cut at the near plane, painted far to near and lit from
// above), then the character of `frame` (joints in `joints`; nothing when frame is null) as lines
// on top, where no proxy face nearer to the camera hides them (a limb behind a wall is not drawn
// over it), then the doodle: in full up to sketch time `played_until`, faded after it, as a 2D
// render plays it. `aspect` = width / height of the picture.
void build_scene_view(const Scene& scene, const PlacedFrame* frame, std::span<const JointId> joints,
                      std::span<const TimedStroke> doodle, double aspect, DrawList& out,
                      const SceneViewStyle& style = {},
                      double played_until = std::numeric_limits<double>::infinity());
// One still of the whole motion: as build_scene_view, with `poses` (oldest first) all drawn, the
// last in the character's ink and the others as fading ghosts.
void build_scene_onion(const Scene& scene, std::span<const PlacedFrame> poses, std::span<const JointId> joints,
                       std::span<const TimedStroke> doodle, double aspect, DrawList& out,
                       const SceneViewStyle& style = {});

}  // namespace doodle
