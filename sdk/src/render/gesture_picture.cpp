// A picture of one gesture example of a vocabulary: the doodle coloured by token with its motions
// named, over the ground and the jump line. The gesture sheet, `doodle vocab sheet` and the
// pictures in docs/vocabulary.md all come from here.
#include <doodle/recognizer.hpp>
#include <doodle/render.hpp>

#include <algorithm>

namespace doodle {

GesturePicture picture_of_gesture(const GestureExample& example, const Vocabulary& vocabulary, int width, int height) {
  GesturePicture picture;
  MotionPoints points = flatten_motion(example.strokes);
  picture.recognition = recognize(points, vocabulary, vocabulary.thresholds);
  SceneInput input;
  input.doodle = points.points;
  input.stroke_starts = points.stroke_starts;
  input.tokens = picture.recognition.tokens;
  input.motions = picture.recognition.motions;
  input.played_until = std::numeric_limits<double>::infinity();
  input.jump_line_height = vocabulary.thresholds.h_walk;
  Bounds bounds = scene_bounds(input);
  bounds.add(Vec2{bounds.min.x, bounds.max.y + 0.25});  // room for the labels above
  picture.camera = fit_camera(bounds, width, height, 0.06);
  input.visible = picture.camera.visible(width, height);
  build_scene(input, SceneStyle{}, picture.list);

  const SceneStyle style;
  for (const Motion& motion : picture.recognition.motions) {
    double top = 0;
    for (size_t k = motion.first_token; k <= motion.last_token && k < picture.recognition.tokens.size(); ++k)
      top = std::max(top, picture.recognition.tokens[k].max_y);
    double x = motion.type == "stand" ? motion.start.x : (motion.start.x + motion.end.x) / 2;
    bool shown = motion.type == example.motion;
    picture.labels.push_back({{x, top + 0.1}, motion.type, shown ? style.ink : style.ink_far, shown ? 16.0f : 13.0f});
  }
  for (const Token& token : picture.recognition.tokens) {
    const TimedPoint& middle = points.points[(token.first + token.last) / 2];
    picture.labels.push_back(
        {{middle.x, middle.y - 0.09}, std::string(1, token.symbol), style.token_color(token.symbol), 12.0f});
  }
  return picture;
}

}  // namespace doodle
