// The doodle as a re-editable source (issue 15 item 10): a selected gesture's handles (its start,
// apex and end on the pen path), which one is under the pointer, how dragging one (or any point,
// with a soft brush) bends the path smoothly, and how stretching a timeline block remaps the
// points' times. The geometry is pure functions on the motion strokes; the drags below turn it
// into edit::ReplaceMotion commands, one undo step per drag, re-recognized as they go.
#pragma once
#include <doodle/recognizer.hpp>
#include <doodle/sketch.hpp>

#include <optional>
#include <span>
#include <vector>

namespace doodle::editor {

class Document;

// What a drag may do, as named data.
struct ReshapeSettings {
  double handle_radius_px = 10;     // a press this close to a handle grabs it
  double brush_radius_m = 0.25;     // the soft brush: points this far along the path move with the one grabbed
  double min_block_seconds = 0.05;  // a stretched block is never shorter (its points would share a time)
};

// The soft brush's radius as the user sets it, by the inspector's Brush slider or by [ and ]
// (as painting tools have them): its range, and what one key press does to it. The slider, the
// keys and the default above all go through these.
struct BrushRadiusRange {
  double min_m = 0.05;  // a few pen points: finer than that is a handle drag
  double max_m = 1.0;   // each way along the path: about three steps of a walk in all
  double step = 1.25;   // ] multiplies the radius by this, [ divides it
};
inline constexpr BrushRadiusRange kBrushRadius{};
// `radius_m` within kBrushRadius.
double clamped_brush_radius(double radius_m);
// `radius_m` after `presses` presses of ] (negative: of [), within kBrushRadius.
double stepped_brush_radius(double radius_m, int presses);

enum class HandleKind { start, apex, end, point };
const char* to_string(HandleKind kind);

// A place on the pen path a drag can take hold of: `point` indexes the flattened motion points.
struct GestureHandle {
  HandleKind kind = HandleKind::apex;
  size_t point = 0;
  Vec2 position{0, 0};
};

// The points [first, last] (inclusive, into the flattened motion points) a motion was drawn with;
// none for a stand or a motion whose tokens are not there.
struct PointSpan {
  size_t first = 0, last = 0;
};
std::optional<PointSpan> motion_point_span(const Motion& motion, std::span<const Token> tokens, size_t point_count);

// The selected motion's start, apex (its highest point) and end handles, in that order; empty
// when it has no points (a stand, no selection).
std::vector<GestureHandle> gesture_handles(const Recognition& recognition, const MotionPoints& motion, int selected);

// The handle nearest `at` within `radius` (metres), or none.
std::optional<GestureHandle> handle_under(std::span<const GestureHandle> handles, Vec2 at, double radius);

// Which points a drag moves: the grabbed one by the whole offset, those between it and the two
// fixed points less and less (a smooth falloff along the path), the fixed ones and those beyond
// not at all. A fixed point equal to the grabbed one is a free end (the stroke's first or last).
struct DragFalloff {
  size_t fixed_before = 0, grabbed = 0, fixed_after = 0;
};
// The apex bends its gesture between the gesture's ends; the start bends the gesture and the one
// before it (up to that one's start), the end the gesture and the one after; never across a pen
// lift. `point` handles use brush_falloff.
DragFalloff handle_falloff(const GestureHandle& handle, const Recognition& recognition, const MotionPoints& motion,
                           int selected);
// The soft brush: the points within `radius` along the path of `grabbed`, in its stroke.
DragFalloff brush_falloff(const MotionPoints& motion, size_t grabbed, double radius);

// The strokes with the points of `falloff` moved by `offset` times their weight (1 at the grabbed
// point, easing to 0 at the fixed ones by arc length).
std::vector<TimedStroke> drag_points(const std::vector<TimedStroke>& strokes, const DragFalloff& falloff, Vec2 offset);

// Stretching a block [t0, t1] of the timeline by one edge: that edge goes to `new_time` (kept at
// least min_seconds from the other edge), the block's points are spread evenly over the new span
// and the points after it (an end edge) or before it (a start edge) keep their spacing, shifted.
// Times never go below 0 or backwards.
enum class BlockEdge { start, end };
std::vector<TimedStroke> stretch_time(const std::vector<TimedStroke>& strokes, double t0, double t1, BlockEdge edge,
                                      double new_time, double min_seconds);

// A drag of a handle from press to release. Every move reshapes the doodle as it was at the press
// (so nothing drifts), the first as a new undo step and the rest merged into it: one undo per drag.
class HandleDrag {
 public:
  // Takes hold of `handle` of the document's selected motion at world point `at`.
  void begin(const Document& document, const GestureHandle& handle, Vec2 at, const ReshapeSettings& settings = {});
  // The pointer is at `at`: the reshaped doodle is applied (recognized and synthesized again).
  void move(Document& document, Vec2 at);
  void end() { active_ = false; }
  bool active() const { return active_; }
  const GestureHandle& handle() const { return handle_; }

 private:
  bool active_ = false, applied_ = false;
  GestureHandle handle_;
  DragFalloff falloff_;
  Vec2 grabbed_at_{0, 0};
  std::vector<TimedStroke> original_;
};

// A drag of a timeline block's edge: the same one undo step, the times remapped by stretch_time.
class TimeStretchDrag {
 public:
  // Takes hold of `edge` of motion `index` of the document's recognition.
  void begin(const Document& document, int index, BlockEdge edge, const ReshapeSettings& settings = {});
  // The edge is now at sketch time `time`.
  void move(Document& document, double time);
  void end() { active_ = false; }
  bool active() const { return active_; }
  int motion() const { return index_; }

 private:
  bool active_ = false, applied_ = false;
  int index_ = -1;
  BlockEdge edge_ = BlockEdge::end;
  double t0_ = 0, t1_ = 0, min_seconds_ = 0.05;
  std::vector<TimedStroke> original_;
};

}  // namespace doodle::editor
