// The doodle as a re-editable source (issue 15 item 10), headless: a gesture's handles lie on its
// pen path, the handle under the pointer is picked, dragging the apex bends the path smoothly with
// its ends kept, the soft brush moves only what is near (more of the path the larger its radius),
// stretching a block remaps the times; and through the document, dragging an apex changes the
// recognized height and the baked motion in one undo step that restores both.
#include "app/model/doodle_reshape.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/model/document.hpp"
#include "drawn_steps.hpp"

namespace doodle::editor {
namespace {

// A document with the preset human and the steps drawn, its middle gesture selected.
Document walked(int count = 3) {
  Document document;
  document.apply(edit::AddMotionStroke{test::drawn_steps(count)});
  document.select_motion(1);
  return document;
}

const GestureHandle* find(const std::vector<GestureHandle>& handles, HandleKind kind) {
  for (const auto& handle : handles)
    if (handle.kind == kind) return &handle;
  return nullptr;
}

TEST(GestureHandles, AStepHasItsStartApexAndEndOnItsPenPath) {
  Document document = walked();
  const SceneState& scene = document.scene();
  ASSERT_EQ(scene.recognition.motions.size(), 3u);
  auto handles = gesture_handles(scene.recognition, scene.motion, 1);
  ASSERT_EQ(handles.size(), 3u);
  const GestureHandle *start = find(handles, HandleKind::start), *apex = find(handles, HandleKind::apex),
                      *end = find(handles, HandleKind::end);
  ASSERT_TRUE(start && apex && end);
  EXPECT_NEAR(start->position.x, 0.6, 0.05);
  EXPECT_NEAR(end->position.x, 1.2, 0.05);
  EXPECT_NEAR(apex->position.x, 0.9, 0.05);
  EXPECT_NEAR(apex->position.y, 0.15, 0.005) << "the apex is the step's highest point";
  for (const auto& handle : handles) EXPECT_EQ(scene.motion.points[handle.point].position(), handle.position);
  EXPECT_TRUE(gesture_handles(scene.recognition, scene.motion, -1).empty()) << "no selection, no handles";
}

TEST(GestureHandles, ThePressNearestAHandleWithinItsRadiusPicksIt) {
  std::vector<GestureHandle> handles{
      {HandleKind::start, 0, {0, 0}}, {HandleKind::apex, 5, {0.3, 0.15}}, {HandleKind::end, 10, {0.6, 0}}};
  auto picked = handle_under(handles, {0.31, 0.16}, 0.05);
  ASSERT_TRUE(picked);
  EXPECT_EQ(picked->kind, HandleKind::apex);
  EXPECT_FALSE(handle_under(handles, {0.15, 0.3}, 0.05)) << "a press away from every handle draws";
}

TEST(DragPoints, DraggingTheApexBendsTheStepSmoothlyAndKeepsItsEnds) {
  Document document = walked();
  const SceneState& scene = document.scene();
  auto handles = gesture_handles(scene.recognition, scene.motion, 1);
  const GestureHandle* apex = find(handles, HandleKind::apex);
  ASSERT_TRUE(apex);
  DragFalloff falloff = handle_falloff(*apex, scene.recognition, scene.motion, 1);
  const Vec2 offset{0.05, 0.4};
  auto dragged = drag_points(document.content().sketch.motion, falloff, offset);
  const auto& before = scene.motion.points;
  auto after = flatten_motion(dragged).points;
  ASSERT_EQ(after.size(), before.size());
  EXPECT_NEAR(after[apex->point].y - before[apex->point].y, 0.4, 1e-12) << "the grabbed point follows the pointer";
  double highest = 0, last_rise = 0;
  for (size_t i = 0; i < before.size(); ++i) {
    double rise = after[i].y - before[i].y;
    EXPECT_EQ(after[i].t, before[i].t) << "a shape drag keeps the timing";
    if (i <= falloff.fixed_before || i >= falloff.fixed_after) {
      EXPECT_EQ(rise, 0) << "point " << i << " is outside";
    }
    EXPECT_LE(rise, 0.4 + 1e-12);
    // Rising up to the apex and falling after it: no kink, no point left behind.
    if (i > falloff.fixed_before && i <= apex->point) {
      EXPECT_GE(rise, last_rise - 1e-12) << i;
    } else if (i > apex->point && i <= falloff.fixed_after) {
      EXPECT_LE(rise, last_rise + 1e-12) << i;
    }
    last_rise = rise;
    highest = std::max(highest, after[i].y);
  }
  EXPECT_NEAR(highest, after[apex->point].y, 0.01) << "the apex stays the step's top";
}

TEST(DragPoints, TheSoftBrushMovesOnlyThePointsWithinItsRadiusAlongThePath) {
  Document document = walked();
  const SceneState& scene = document.scene();
  size_t grabbed = scene.motion.points.size() / 2;
  DragFalloff falloff = brush_falloff(scene.motion, grabbed, 0.1);
  auto after = flatten_motion(drag_points(document.content().sketch.motion, falloff, {0, 0.2})).points;
  const auto& before = scene.motion.points;
  size_t moved = 0;
  for (size_t i = 0; i < before.size(); ++i) {
    if (after[i].y == before[i].y) continue;
    ++moved;
    double along = 0;
    for (size_t k = std::min(i, grabbed); k < std::max(i, grabbed); ++k)
      along += glm::distance(before[k].position(), before[k + 1].position());
    EXPECT_LT(along, 0.1 + 0.02) << "point " << i << " is beyond the brush";
  }
  EXPECT_GT(moved, 4u);
  EXPECT_LT(moved, before.size() / 3);
}

// How many points of the doodle a soft-brush drag 0.2 m up from the middle of the second step
// moves, with the brush at `radius_m`, through the document as the canvas does it.
size_t points_the_brush_moves(double radius_m) {
  Document document = walked();
  const SceneState& scene = document.scene();
  auto span = motion_point_span(scene.recognition.motions[1], scene.recognition.tokens, scene.motion.points.size());
  if (!span) return 0;
  const std::vector<TimedPoint> before = scene.motion.points;
  size_t middle = (span->first + span->last) / 2;
  GestureHandle point{HandleKind::point, middle, before[middle].position()};
  ReshapeSettings settings;
  settings.brush_radius_m = radius_m;
  HandleDrag drag;
  drag.begin(document, point, point.position, settings);
  drag.move(document, point.position + Vec2{0, 0.2});
  drag.end();
  const auto& after = document.scene().motion.points;
  if (after.size() != before.size()) return 0;
  size_t moved = 0;
  for (size_t i = 0; i < before.size(); ++i) moved += after[i].position() != before[i].position();
  return moved;
}

TEST(BrushRadius, ALargerBrushMovesMoreOfThePathForTheSameDragAndASmallerOneFewer) {
  const double radius = ReshapeSettings{}.brush_radius_m;
  const double larger = stepped_brush_radius(radius, 2), smaller = stepped_brush_radius(radius, -2);
  ASSERT_GT(larger, radius) << "] twice makes the brush larger";
  ASSERT_LT(smaller, radius) << "[ twice makes it smaller";
  size_t at_default = points_the_brush_moves(radius);
  EXPECT_GT(points_the_brush_moves(larger), at_default);
  EXPECT_LT(points_the_brush_moves(smaller), at_default);
  EXPECT_GT(points_the_brush_moves(smaller), 1u) << "a small brush still bends the path, not one point";
}

TEST(BrushRadius, TheKeysStopAtTheEndsOfItsRangeAndUndoEachOther) {
  const double radius = ReshapeSettings{}.brush_radius_m;
  EXPECT_GE(radius, kBrushRadius.min_m);
  EXPECT_LE(radius, kBrushRadius.max_m);
  EXPECT_EQ(stepped_brush_radius(radius, 100), kBrushRadius.max_m);
  EXPECT_EQ(stepped_brush_radius(radius, -100), kBrushRadius.min_m);
  EXPECT_NEAR(stepped_brush_radius(stepped_brush_radius(radius, 1), -1), radius, 1e-12) << "[ takes back ]";
  EXPECT_EQ(clamped_brush_radius(10), kBrushRadius.max_m) << "the slider's value is kept within the range too";
  EXPECT_EQ(clamped_brush_radius(NAN), radius);
}

TEST(StretchTime, AStretchedBlockSpreadsItsPointsAndTheRestKeepsItsSpacing) {
  std::vector<TimedStroke> strokes{{{0, 0, 0}, {1, 0, 1}, {2, 0, 2}}, {{3, 0, 3}, {4, 0, 4}}};
  auto longer = stretch_time(strokes, 1, 2, BlockEdge::end, 3, 0.05);
  EXPECT_EQ(longer[0][1].t, 1);
  EXPECT_EQ(longer[0][2].t, 3) << "the block's end is where the edge was dragged";
  EXPECT_EQ(longer[1][0].t, 4) << "what follows shifts by as much";
  EXPECT_EQ(longer[1][1].t, 5);
  // The start edge 0.5 s earlier: the block lasts 1.5 s, what comes before keeps its spacing and
  // moves earlier with it, and as that would start before 0 the whole doodle moves on by 0.5 s.
  auto earlier = stretch_time(strokes, 1, 2, BlockEdge::start, 0.5, 0.05);
  EXPECT_EQ(earlier[0][2].t - earlier[0][1].t, 1.5) << "the block starts where the edge was dragged";
  EXPECT_EQ(earlier[0][1].t - earlier[0][0].t, 1) << "what comes before keeps its spacing";
  EXPECT_EQ(earlier[1][0].t - earlier[0][2].t, 1) << "and what comes after";
  EXPECT_EQ(earlier[0][0].t, 0) << "times never go below 0";
  auto squeezed = stretch_time(strokes, 1, 2, BlockEdge::end, -5, 0.05);
  EXPECT_NEAR(squeezed[0][2].t - squeezed[0][1].t, 0.05, 1e-12) << "a block is never shorter than the minimum";
  for (const auto& stroke : squeezed)
    for (size_t i = 1; i < stroke.size(); ++i) EXPECT_GE(stroke[i].t, stroke[i - 1].t);
}

// The joints of the replay animation at a fraction of its length.
std::vector<Vec2> baked(const Document& document, double fraction) {
  const auto& animation = document.scene().animation;
  if (!animation) return {};
  Pose pose;
  animation->sample_into(fraction * animation->duration(), pose);
  return {pose.hip};
}

TEST(HandleDrag, DraggingAnApexChangesTheRecognizedHeightAndTheBakedMotionAndOneUndoRestoresIt) {
  Document document = walked();
  const SceneState& scene = document.scene();
  ASSERT_TRUE(scene.animation) << scene.animation_error;
  const double height = scene.recognition.motions[1].height;
  const std::string type = scene.recognition.motions[1].type;
  const auto motion_before = document.content().sketch.motion;
  const auto hip_before = baked(document, 0.5);
  size_t depth = document.undo_depth();
  auto handles = gesture_handles(scene.recognition, scene.motion, 1);
  const GestureHandle* apex = find(handles, HandleKind::apex);
  ASSERT_TRUE(apex);

  HandleDrag drag;
  drag.begin(document, *apex, apex->position);
  for (int i = 1; i <= 10; ++i) {  // the pointer moving up 0.5 m, re-recognized at every move
    drag.move(document, apex->position + Vec2{0, 0.05 * i});
    ASSERT_EQ(document.scene().recognition.motions.size(), 3u) << "move " << i;
    EXPECT_GT(document.scene().recognition.motions[1].height, height + 0.04 * i) << "move " << i;
  }
  drag.end();
  EXPECT_NEAR(document.scene().recognition.motions[1].height, height + 0.5, 0.02);
  EXPECT_NE(document.scene().recognition.motions[1].type, type) << "a step lifted over the jump line is read anew";
  EXPECT_NE(baked(document, 0.5), hip_before) << "and synthesized anew";
  EXPECT_EQ(document.undo_depth(), depth + 1) << "one undo step for the whole drag";
  EXPECT_EQ(document.undo_label(), "reshape a gesture");

  ASSERT_TRUE(document.undo());
  EXPECT_EQ(document.content().sketch.motion, motion_before);
  EXPECT_EQ(document.scene().recognition.motions[1].height, height);
  EXPECT_EQ(document.scene().recognition.motions[1].type, type);
  EXPECT_EQ(baked(document, 0.5), hip_before);
  ASSERT_TRUE(document.redo());
  EXPECT_NEAR(document.scene().recognition.motions[1].height, height + 0.5, 0.02);
}

TEST(HandleDrag, TwoDragsAreTwoUndoSteps) {
  Document document = walked();
  auto handles = gesture_handles(document.scene().recognition, document.scene().motion, 1);
  const GestureHandle* end = find(handles, HandleKind::end);
  ASSERT_TRUE(end);
  size_t depth = document.undo_depth();
  for (int k = 1; k <= 2; ++k) {
    HandleDrag drag;
    drag.begin(document, *end, end->position);
    drag.move(document, end->position + Vec2{0.05 * k, 0});
    drag.move(document, end->position + Vec2{0.1 * k, 0});
    drag.end();
  }
  EXPECT_EQ(document.undo_depth(), depth + 2);
  HandleDrag still;
  still.begin(document, *end, end->position);
  still.move(document, end->position);
  still.end();
  EXPECT_EQ(document.undo_depth(), depth + 2) << "a press on a handle that does not move it changes nothing";
}

TEST(TimeStretchDrag, DraggingABlocksEndStretchesItsGestureAndUndoRestoresTheTiming) {
  Document document = walked();
  const auto& motions = document.scene().recognition.motions;
  ASSERT_EQ(motions.size(), 3u);
  const double first = motions[0].duration(), second = motions[1].duration();
  const double duration = document.current_duration();
  TimeStretchDrag drag;
  drag.begin(document, 0, BlockEdge::end);
  for (int i = 1; i <= 5; ++i) drag.move(document, motions[0].t0 + first * (1 + 0.2 * i));
  drag.end();
  const auto& stretched = document.scene().recognition.motions;
  ASSERT_EQ(stretched.size(), 3u);
  EXPECT_NEAR(stretched[0].duration(), 2 * first, 0.05) << "the block is twice as long";
  EXPECT_NEAR(stretched[1].duration(), second, 0.05) << "the next one keeps its length";
  EXPECT_NEAR(document.current_duration(), duration + first, 0.05) << "the animation with it";
  EXPECT_EQ(document.undo_label(), "stretch a gesture's timing");
  ASSERT_TRUE(document.undo());
  EXPECT_NEAR(document.scene().recognition.motions[0].duration(), first, 1e-9);
  EXPECT_NEAR(document.current_duration(), duration, 1e-9);
}

}  // namespace
}  // namespace doodle::editor
