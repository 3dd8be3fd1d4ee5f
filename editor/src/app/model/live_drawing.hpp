// The stroke being drawn right now. In motion mode every point goes straight into a
// StreamingRecognizer (and a StreamingTokenizer for the colours), and each committed motion
// re-synthesizes the live-timed animation, so the character moves while the pen is still down.
#pragma once
#include <doodle/recognizer.hpp>
#include <doodle/synthesis.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/model/scene_state.hpp"

namespace doodle::editor {

struct DrawingSettings {
  // Pen-up time between two strokes counts as a pause (docs/contract.md), but a long think between
  // strokes should not become a long stand: the gap is capped at this many seconds.
  double max_pen_up_seconds = 1.0;
  double pen_up_seconds_after_open = 0.3;  // gap before the first stroke drawn on an opened file
  // While the pen is held still the mouse sends nothing; the editor adds a point this often so
  // that recognition sees the pause (a stand).
  double hold_sample_seconds = 1.0 / 60.0;
};

enum class DrawTarget { motion, character };

class LiveDrawing {
 public:
  // Starts a stroke at `world` at wall-clock time `wall` (seconds, any steady clock). For motion
  // strokes the doodle so far is replayed into a fresh streaming recognizer first.
  void begin(DrawTarget target, const SceneState& scene, const DocumentContent& content, Vec2 world, double wall,
             double previous_stroke_end_wall, const DrawingSettings& settings = {});
  void add(Vec2 world, double wall);
  void hold(double wall);  // the pen rests: adds a point at the same place when due
  // The stroke is over: finishes recognition and the live animation; returns the stroke in
  // sketch time, ready for edit::AddMotionStroke / AddCharacterStroke.
  TimedStroke end();
  void cancel();

  bool active() const { return active_; }
  DrawTarget target() const { return target_; }
  const TimedStroke& stroke() const { return stroke_; }
  double sketch_now() const;  // sketch time of the latest point

  // Motion strokes: everything drawn so far, old strokes and this one.
  const std::vector<TimedPoint>& points() const { return points_; }
  const std::vector<size_t>& stroke_starts() const { return stroke_starts_; }
  const std::vector<Token>& tokens() const;  // final + provisional (refreshed when asked)
  const Recognition& recognition() const;    // committed so far
  const std::optional<Animation>& animation() const { return animation_; }  // live timing
  int synthesis_count() const { return synthesis_count_; }
  // Per gesture of this stroke (stands left out): sketch seconds from its end to the first live
  // animation that played it; 0 when it was playing by then. The figure the issue asks for.
  const std::vector<double>& start_delays() const { return start_delays_; }
  double last_synthesis_ms() const { return last_synthesis_ms_; }

 private:
  void push(TimedPoint point, bool pen_down);
  void resynthesize();

  bool active_ = false;
  DrawTarget target_ = DrawTarget::motion;
  DrawingSettings settings_;
  double wall_origin_ = 0, sketch_origin_ = 0, last_wall_ = 0;
  TimedStroke stroke_;
  std::vector<TimedPoint> points_;
  std::vector<size_t> stroke_starts_;
  mutable std::vector<Token> tokens_;
  mutable bool tokens_stale_ = false;
  std::unique_ptr<StreamingRecognizer> recognizer_;
  std::unique_ptr<StreamingTokenizer> tokenizer_;
  std::shared_ptr<const Vocabulary> vocabulary_;
  std::optional<Skeleton> skeleton_;
  size_t synthesized_version_ = SIZE_MAX;               // the recognizer's live_version last synthesized
  std::vector<std::pair<std::string, double>> played_;  // type and start of each gesture played so far
  std::vector<double> start_delays_;
  std::optional<Animation> animation_;
  int synthesis_count_ = 0;
  double last_synthesis_ms_ = 0;
};

}  // namespace doodle::editor
