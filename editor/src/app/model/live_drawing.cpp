// Streaming recognition and live synthesis of the stroke being drawn.
#include "app/model/live_drawing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace doodle::editor {

namespace {
const Recognition kNoRecognition{};
}

void LiveDrawing::begin(DrawTarget target, const SceneState& scene, const DocumentContent& content, Vec2 world,
                        double wall, double previous_stroke_end_wall, const DrawingSettings& settings) {
  cancel();
  active_ = true;
  target_ = target;
  settings_ = settings;
  wall_origin_ = wall;
  last_wall_ = wall;
  const auto& strokes = target == DrawTarget::motion ? content.sketch.motion : content.sketch.character.strokes;
  double last_t = -1;
  for (const auto& s : strokes)
    if (!s.empty()) last_t = std::max(last_t, s.back().t);
  if (last_t < 0) {
    sketch_origin_ = 0;
  } else {
    double gap = previous_stroke_end_wall >= 0 ? wall - previous_stroke_end_wall : settings.pen_up_seconds_after_open;
    sketch_origin_ = last_t + std::clamp(gap, 0.0, settings.max_pen_up_seconds);
  }
  if (target == DrawTarget::motion && scene.vocabulary) {
    vocabulary_ = scene.vocabulary;
    skeleton_ = scene.character.skeleton;
    recognizer_ = std::make_unique<StreamingRecognizer>(vocabulary_, scene.thresholds);
    tokenizer_ = std::make_unique<StreamingTokenizer>(scene.thresholds.tokenizer);
    const MotionPoints& old = scene.motion;
    for (size_t i = 0; i < old.points.size(); ++i) push(old.points[i], i > 0 && old.is_stroke_start(i));
  }
  stroke_.push_back({world.x, world.y, sketch_origin_});
  if (recognizer_) push(stroke_.back(), !points_.empty());
  resynthesize();
}

void LiveDrawing::push(TimedPoint point, bool pen_down) {
  if (pen_down || points_.empty()) stroke_starts_.push_back(points_.size());
  points_.push_back(point);
  tokens_stale_ = true;
  recognizer_->add_point(point, pen_down);
  tokenizer_->add_point(point, pen_down);
}

double LiveDrawing::sketch_now() const { return stroke_.empty() ? sketch_origin_ : stroke_.back().t; }

void LiveDrawing::add(Vec2 world, double wall) {
  if (!active_) return;
  double t = std::max(sketch_origin_ + (wall - wall_origin_), sketch_now());
  if (!stroke_.empty() && stroke_.back().x == world.x && stroke_.back().y == world.y && stroke_.back().t == t) return;
  last_wall_ = std::max(last_wall_, wall);
  stroke_.push_back({world.x, world.y, t});
  if (recognizer_) {
    push(stroke_.back(), false);
    if (recognizer_->live_version() != synthesized_version_) resynthesize();
  }
}

void LiveDrawing::hold(double wall) {
  if (!active_ || stroke_.empty() || wall - last_wall_ < settings_.hold_sample_seconds) return;
  add(stroke_.back().position(), wall);
}

const std::vector<Token>& LiveDrawing::tokens() const {
  if (tokens_stale_ && tokenizer_) {
    tokens_ = tokenizer_->final_tokens();
    auto tail = tokenizer_->provisional_tokens();
    tokens_.insert(tokens_.end(), tail.begin(), tail.end());
    for (Token& token : tokens_) token = tokenizer_->in_input_indices(token);  // into points_
  }
  tokens_stale_ = false;
  return tokens_;
}

const Recognition& LiveDrawing::recognition() const {
  return recognizer_ ? recognizer_->result() : kNoRecognition;
}

void LiveDrawing::resynthesize() {
  tokens_stale_ = true;
  if (!recognizer_ || !skeleton_ || !vocabulary_) return;
  const Recognition& recognition = recognizer_->result();
  synthesized_version_ = recognizer_->live_version();
  auto start = std::chrono::steady_clock::now();
  // The committed motions, then the live reading of the words not final yet: the character
  // starts a gesture when the pen reaches its end, not when the tokenizer is sure of it.
  std::vector<Motion> motions = recognition.motions;
  SynthesisOptions options;
  options.timing = Timing::live;
  options.limits = vocabulary_->motion_limits;
  options.commit_times = recognition.commit_times;
  for (const Motion& m : recognizer_->provisional_motions()) motions.push_back(m);
  for (double t : recognizer_->provisional_times()) options.commit_times.push_back(t);
  options.end_time = sketch_now();
  // Only gestures of this stroke count (the doodle before it was replayed in one go at begin).
  for (const Motion& m : motions) {
    if (m.type == "stand" || m.t1 < sketch_origin_) continue;
    bool played = std::any_of(played_.begin(), played_.end(), [&](const auto& p) {
      return p.first == m.type && std::abs(p.second - m.t0) < 0.05;
    });
    if (played) continue;
    played_.push_back({m.type, m.t0});
    start_delays_.push_back(std::max(0.0, sketch_now() - m.t1));
  }
  auto animation = synthesize(*skeleton_, motions, vocabulary_->programs, options);
  if (animation) animation_ = std::move(animation.value());
  ++synthesis_count_;
  last_synthesis_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

TimedStroke LiveDrawing::end() {
  if (!active_) return {};
  if (recognizer_) {
    recognizer_->finish();
    tokenizer_->finish();
    resynthesize();
  }
  active_ = false;
  return stroke_;
}

void LiveDrawing::cancel() {
  active_ = false;
  stroke_.clear();
  points_.clear();
  stroke_starts_.clear();
  tokens_.clear();
  recognizer_.reset();
  tokenizer_.reset();
  vocabulary_.reset();
  skeleton_.reset();
  synthesized_version_ = SIZE_MAX;
  played_.clear();
  start_delays_.clear();
  animation_.reset();
}

}  // namespace doodle::editor
