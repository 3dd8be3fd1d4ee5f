// Reshaping the doodle: handles, the smooth falloff of a drag, the time stretch of a block, and
// the drags that apply them to a document as one undo step each.
#include "app/model/doodle_reshape.hpp"

#include <algorithm>
#include <cmath>

#include "app/model/document.hpp"

namespace doodle::editor {

const char* to_string(HandleKind kind) {
  switch (kind) {
    case HandleKind::start: return "start";
    case HandleKind::apex: return "apex";
    case HandleKind::end: return "end";
    case HandleKind::point: return "point";
  }
  return "point";
}

std::optional<PointSpan> motion_point_span(const Motion& motion, std::span<const Token> tokens, size_t point_count) {
  if (motion.type == "stand" || tokens.empty() || point_count == 0 || motion.first_token >= tokens.size()) return {};
  size_t last_token = std::min(motion.last_token, tokens.size() - 1);
  size_t first = tokens[motion.first_token].first, last = std::min(tokens[last_token].last, point_count - 1);
  if (last < first) return {};
  return PointSpan{first, last};
}

namespace {

std::optional<PointSpan> span_of(const Recognition& recognition, const MotionPoints& motion, int index) {
  if (index < 0 || size_t(index) >= recognition.motions.size()) return {};
  return motion_point_span(recognition.motions[size_t(index)], recognition.tokens, motion.points.size());
}

// The first and last point of the pen-down stroke that holds `point`.
PointSpan stroke_of(const MotionPoints& motion, size_t point) {
  auto after = std::upper_bound(motion.stroke_starts.begin(), motion.stroke_starts.end(), point);
  size_t first = after == motion.stroke_starts.begin() ? 0 : *(after - 1);
  size_t last = after == motion.stroke_starts.end() ? motion.points.size() - 1 : *after - 1;
  return {first, last};
}

// The nearest motion before (step -1) or after (step +1) `index` that has points.
std::optional<PointSpan> neighbour_span(const Recognition& recognition, const MotionPoints& motion, int index,
                                        int step) {
  for (int i = index + step; i >= 0 && size_t(i) < recognition.motions.size(); i += step)
    if (auto span = span_of(recognition, motion, i)) return span;
  return {};
}

// Eases from 0 to 1 with a flat start and end, so a bent path has no kink at the grabbed point.
double smooth(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

}  // namespace

std::vector<GestureHandle> gesture_handles(const Recognition& recognition, const MotionPoints& motion, int selected) {
  auto span = span_of(recognition, motion, selected);
  if (!span) return {};
  const auto& points = motion.points;
  size_t apex = span->first;
  for (size_t i = span->first; i <= span->last; ++i)
    if (points[i].y > points[apex].y) apex = i;
  std::vector<GestureHandle> handles{{HandleKind::start, span->first, points[span->first].position()}};
  // A gesture whose highest point is one of its ends (a line down) has no apex of its own to drag.
  if (apex != span->first && apex != span->last) handles.push_back({HandleKind::apex, apex, points[apex].position()});
  if (span->last != span->first) handles.push_back({HandleKind::end, span->last, points[span->last].position()});
  return handles;
}

std::optional<GestureHandle> handle_under(std::span<const GestureHandle> handles, Vec2 at, double radius) {
  std::optional<GestureHandle> nearest;
  double best = radius;
  for (const GestureHandle& handle : handles) {
    double distance = glm::distance(handle.position, at);
    if (distance <= best) best = distance, nearest = handle;
  }
  return nearest;
}

DragFalloff handle_falloff(const GestureHandle& handle, const Recognition& recognition, const MotionPoints& motion,
                           int selected) {
  if (handle.point >= motion.points.size()) return {handle.point, handle.point, handle.point};
  PointSpan stroke = stroke_of(motion, handle.point);
  PointSpan own = span_of(recognition, motion, selected).value_or(stroke);
  DragFalloff falloff{own.first, handle.point, own.last};
  if (handle.kind == HandleKind::start) {
    auto before = neighbour_span(recognition, motion, selected, -1);
    falloff.fixed_before = before && before->first < handle.point ? before->first : stroke.first;
  } else if (handle.kind == HandleKind::end) {
    auto after = neighbour_span(recognition, motion, selected, +1);
    falloff.fixed_after = after && after->last > handle.point ? after->last : stroke.last;
  }
  // Never across a pen lift: a stroke's own end is free.
  falloff.fixed_before = std::clamp(falloff.fixed_before, stroke.first, handle.point);
  falloff.fixed_after = std::clamp(falloff.fixed_after, handle.point, stroke.last);
  return falloff;
}

double clamped_brush_radius(double radius_m) {
  if (!std::isfinite(radius_m)) return ReshapeSettings{}.brush_radius_m;
  return std::clamp(radius_m, kBrushRadius.min_m, kBrushRadius.max_m);
}

double stepped_brush_radius(double radius_m, int presses) {
  return clamped_brush_radius(clamped_brush_radius(radius_m) * std::pow(kBrushRadius.step, presses));
}

DragFalloff brush_falloff(const MotionPoints& motion, size_t grabbed, double radius) {
  if (grabbed >= motion.points.size()) return {grabbed, grabbed, grabbed};
  PointSpan stroke = stroke_of(motion, grabbed);
  const auto& points = motion.points;
  DragFalloff falloff{grabbed, grabbed, grabbed};
  for (double along = 0; falloff.fixed_before > stroke.first && along < radius; --falloff.fixed_before)
    along += glm::distance(points[falloff.fixed_before].position(), points[falloff.fixed_before - 1].position());
  for (double along = 0; falloff.fixed_after < stroke.last && along < radius; ++falloff.fixed_after)
    along += glm::distance(points[falloff.fixed_after].position(), points[falloff.fixed_after + 1].position());
  return falloff;
}

std::vector<TimedStroke> drag_points(const std::vector<TimedStroke>& strokes, const DragFalloff& falloff, Vec2 offset) {
  std::vector<TimedStroke> out = strokes;
  MotionPoints flat = flatten_motion(strokes);
  const auto& points = flat.points;
  if (falloff.grabbed >= points.size() || falloff.fixed_before > falloff.grabbed ||
      falloff.fixed_after < falloff.grabbed || falloff.fixed_after >= points.size())
    return out;
  // Arc length from fixed_before, so that the falloff follows the path however fast it was drawn.
  std::vector<double> along(falloff.fixed_after - falloff.fixed_before + 1, 0.0);
  for (size_t i = falloff.fixed_before + 1; i <= falloff.fixed_after; ++i)
    along[i - falloff.fixed_before] =
        along[i - 1 - falloff.fixed_before] + glm::distance(points[i].position(), points[i - 1].position());
  auto at = [&](size_t i) { return along[i - falloff.fixed_before]; };
  auto fraction = [&](size_t i, size_t fixed) {
    double whole = std::abs(at(falloff.grabbed) - at(fixed));
    if (whole < 1e-12) {  // the points lie on top of each other: by index instead
      double count = std::abs(double(falloff.grabbed) - double(fixed));
      return count < 1 ? 1.0 : 1 - std::abs(double(falloff.grabbed) - double(i)) / count;
    }
    return 1 - std::abs(at(falloff.grabbed) - at(i)) / whole;
  };
  size_t stroke = 0;
  for (size_t i = falloff.fixed_before; i <= falloff.fixed_after; ++i) {
    double weight = i == falloff.grabbed
                        ? 1.0
                        : smooth(fraction(i, i < falloff.grabbed ? falloff.fixed_before : falloff.fixed_after));
    if (weight <= 0) continue;
    while (stroke + 1 < flat.stroke_starts.size() && flat.stroke_starts[stroke + 1] <= i) ++stroke;
    TimedPoint& p = out[stroke][i - flat.stroke_starts[stroke]];
    p.x += offset.x * weight;
    p.y += offset.y * weight;
  }
  return out;
}

std::vector<TimedStroke> stretch_time(const std::vector<TimedStroke>& strokes, double t0, double t1, BlockEdge edge,
                                      double new_time, double min_seconds) {
  std::vector<TimedStroke> out = strokes;
  if (!(t1 - t0 > 1e-9) || !std::isfinite(new_time)) return out;
  auto remap = [&](double t) {
    if (edge == BlockEdge::end) {
      double new_t1 = std::max(new_time, t0 + min_seconds);
      if (t < t0) return t;
      if (t <= t1) return t0 + (t - t0) * (new_t1 - t0) / (t1 - t0);
      return t + (new_t1 - t1);
    }
    double new_t0 = std::min(new_time, t1 - min_seconds);
    if (t > t1) return t;
    if (t >= t0) return t1 - (t1 - t) * (t1 - new_t0) / (t1 - t0);
    return t + (new_t0 - t0);
  };
  double earliest = INFINITY;
  for (auto& stroke : out)
    for (auto& p : stroke) earliest = std::min(earliest, p.t = remap(p.t));
  double shift = earliest < 0 ? -earliest : 0;
  double previous = 0;
  for (auto& stroke : out)
    for (auto& p : stroke) previous = p.t = std::max(previous, p.t + shift);
  return out;
}

void HandleDrag::begin(const Document& document, const GestureHandle& handle, Vec2 at,
                       const ReshapeSettings& settings) {
  const SceneState& scene = document.scene();
  handle_ = handle;
  falloff_ = handle.kind == HandleKind::point
                 ? brush_falloff(scene.motion, handle.point, settings.brush_radius_m)
                 : handle_falloff(handle, scene.recognition, scene.motion, document.selected_motion());
  grabbed_at_ = at;
  original_ = document.content().sketch.motion;
  active_ = true;
  applied_ = false;
}

void HandleDrag::move(Document& document, Vec2 at) {
  if (!active_) return;
  auto strokes = drag_points(original_, falloff_, at - grabbed_at_);
  if (document.apply(edit::ReplaceMotion{std::move(strokes), "reshape a gesture"}, applied_)) applied_ = true;
}

void TimeStretchDrag::begin(const Document& document, int index, BlockEdge edge, const ReshapeSettings& settings) {
  const auto& motions = document.scene().recognition.motions;
  active_ = index >= 0 && size_t(index) < motions.size();
  if (!active_) return;
  index_ = index;
  edge_ = edge;
  t0_ = motions[size_t(index)].t0;
  t1_ = motions[size_t(index)].t1;
  min_seconds_ = settings.min_block_seconds;
  original_ = document.content().sketch.motion;
  applied_ = false;
}

void TimeStretchDrag::move(Document& document, double time) {
  if (!active_) return;
  auto strokes = stretch_time(original_, t0_, t1_, edge_, time, min_seconds_);
  if (document.apply(edit::ReplaceMotion{std::move(strokes), "stretch a gesture's timing"}, applied_)) applied_ = true;
}

}  // namespace doodle::editor
