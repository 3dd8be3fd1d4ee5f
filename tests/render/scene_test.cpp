// The scene-building stage: where the character, the doodle, the ground and the jump line land in
// the world, for given poses and recognitions. No GL.
#include <doodle/pipeline.hpp>
#include <doodle/render.hpp>
#include <gtest/gtest.h>

#include "render_fixture.hpp"
#include "test_support.hpp"

#include <cmath>

namespace doodle {
namespace {

using test::arc_doodle;
using test::standing_pose;
using test::stick_human;

const DrawPath* path_of_stroke(const DrawList& list, DrawRole role, int stroke) {
  for (const auto& path : list.paths)
    if (path.role == role && path.source == stroke) return &path;
  return nullptr;
}

Vec2 rotate_about(Vec2 p, Vec2 centre, double angle) {
  Vec2 d = p - centre;
  return centre + Vec2{std::cos(angle) * d.x - std::sin(angle) * d.y, std::sin(angle) * d.x + std::cos(angle) * d.y};
}

TEST(Scene, EveryStrokeOfTheCharacterIsDrawnInInk) {
  Skeleton skeleton = stick_human();
  Pose pose = standing_pose(skeleton);
  SceneInput input;
  input.skeleton = &skeleton;
  input.pose = &pose;
  SceneStyle style;
  DrawList list = build_scene(input, style);
  EXPECT_EQ(list.paths_with(DrawRole::character).size(), 7u);
  EXPECT_EQ(list.paths_with(DrawRole::annotation).size(), 1u);
  for (const DrawPath* path : list.paths_with(DrawRole::character)) EXPECT_EQ(path->color, style.ink);
  // The sketched (right) limbs have far twins: arm (2), leg (3) strokes.
  EXPECT_EQ(list.paths_with(DrawRole::character_far).size(), 5u);
  // Standing: the foot stroke rests on the ground, the head is on top.
  Bounds foot, head;
  for (Vec2 p : list.path_points(*path_of_stroke(list, DrawRole::character, 6))) foot.add(p);
  for (Vec2 p : list.path_points(*path_of_stroke(list, DrawRole::character, 0))) head.add(p);
  EXPECT_NEAR(foot.min.y, -0.03, 1e-9);
  EXPECT_NEAR(head.max.y, 0.9 + 0.6 + 0.25, 1e-9);
}

TEST(Scene, MovingTheHipMovesEveryStrokeByTheSameAmount) {
  Skeleton skeleton = stick_human();
  Pose a = standing_pose(skeleton), b = standing_pose(skeleton, {1.25, 1.2});
  SceneInput input;
  input.skeleton = &skeleton;
  input.pose = &a;
  DrawList at_a = build_scene(input);
  input.pose = &b;
  DrawList at_b = build_scene(input);
  for (DrawRole role : {DrawRole::character, DrawRole::character_far, DrawRole::annotation}) {
    auto pa = at_a.paths_with(role), pb = at_b.paths_with(role);
    ASSERT_EQ(pa.size(), pb.size());
    for (size_t i = 0; i < pa.size(); ++i) {
      auto qa = at_a.path_points(*pa[i]), qb = at_b.path_points(*pb[i]);
      ASSERT_EQ(qa.size(), qb.size());
      for (size_t k = 0; k < qa.size(); ++k) {
        EXPECT_NEAR(qb[k].x - qa[k].x, 1.25, 1e-9);
        EXPECT_NEAR(qb[k].y - qa[k].y, 0.3, 1e-9);
      }
    }
  }
}

TEST(Scene, RotatingABoneRotatesItsStrokeAndItsChildrenAboutItsStart) {
  Skeleton skeleton = stick_human();
  Pose a = standing_pose(skeleton), b = a;
  const double turn = kPi / 6;
  const int torso = 0, head = 1;
  b.world_angles[torso] += turn;
  b.world_angles[head] += turn;  // world angles: a rigid lean of the upper body
  SceneInput input;
  input.skeleton = &skeleton;
  input.show_far_limbs = false;
  input.pose = &a;
  DrawList before = build_scene(input);
  input.pose = &b;
  DrawList after = build_scene(input);
  for (int stroke : {0, 1, 7}) {  // head, torso, the head's annotation
    DrawRole role = stroke == 7 ? DrawRole::annotation : DrawRole::character;
    auto pa = before.path_points(*path_of_stroke(before, role, stroke));
    auto pb = after.path_points(*path_of_stroke(after, role, stroke));
    ASSERT_EQ(pa.size(), pb.size());
    for (size_t k = 0; k < pa.size(); ++k) {
      Vec2 expected = rotate_about(pa[k], a.hip, turn);
      EXPECT_NEAR(pb[k].x, expected.x, 1e-9) << "stroke " << stroke << " point " << k;
      EXPECT_NEAR(pb[k].y, expected.y, 1e-9);
    }
  }
  // The legs hang from the hip, not from the torso: unchanged.
  auto leg_a = before.path_points(*path_of_stroke(before, DrawRole::character, 4));
  auto leg_b = after.path_points(*path_of_stroke(after, DrawRole::character, 4));
  for (size_t k = 0; k < leg_a.size(); ++k) EXPECT_NEAR(glm::distance(leg_a[k], leg_b[k]), 0, 1e-12);
}

TEST(Scene, TheFarLimbFollowsItsOwnBone) {
  Skeleton skeleton = stick_human();
  Pose pose = standing_pose(skeleton);
  const int left_thigh = 5;
  pose.world_angles[left_thigh] = -kPi / 2 + 0.5;  // the left leg swings forward
  SceneInput input;
  input.skeleton = &skeleton;
  input.pose = &pose;
  DrawList list = build_scene(input);
  auto near = list.path_points(*path_of_stroke(list, DrawRole::character, 4));
  auto far = list.path_points(*path_of_stroke(list, DrawRole::character_far, 4));
  ASSERT_EQ(near.size(), far.size());
  for (size_t k = 0; k < near.size(); ++k) {
    Vec2 expected = rotate_about(near[k], pose.hip, 0.5);
    EXPECT_NEAR(far[k].x, expected.x, 1e-9);
    EXPECT_NEAR(far[k].y, expected.y, 1e-9);
  }
  // Far limbs come before the body so the body covers them.
  size_t first_far = 0, first_near = 0;
  for (size_t i = 0; i < list.paths.size(); ++i) {
    if (list.paths[i].role == DrawRole::character_far && !first_far) first_far = i + 1;
    if (list.paths[i].role == DrawRole::character && !first_near) first_near = i + 1;
  }
  EXPECT_LT(first_far, first_near);
}

TEST(Scene, BoneFramesChainFromTheHip) {
  Skeleton skeleton = stick_human();
  Pose pose = standing_pose(skeleton, {2, 0.9});
  auto frames = bone_frames(skeleton, pose);
  ASSERT_EQ(frames.size(), skeleton.bones.size());
  EXPECT_NEAR(glm::distance(frames[0].end, Vec2{2, 1.5}), 0, 1e-12);                 // neck
  EXPECT_NEAR(glm::distance(frames[4].end, Vec2{2.22, 0}), 0, 1e-12);                // right toe
  EXPECT_NEAR(glm::distance(frames[8].start, Vec2{2, 0.9 + 0.6 * 0.92}), 0, 1e-12);  // shoulder
  // A pose with fewer angles than bones keeps the reference angles for the rest.
  Pose short_pose;
  short_pose.hip = {0, 0.9};
  EXPECT_EQ(bone_frames(skeleton, short_pose).size(), skeleton.bones.size());
}

TEST(Scene, TheGroundAndTheDashedJumpLineSpanTheView) {
  SceneInput input;
  input.jump_line_height = 0.4;
  input.visible.add({-3, -1});
  input.visible.add({5, 3});
  DrawList list = build_scene(input);
  auto ground = list.paths_with(DrawRole::ground);
  auto jump = list.paths_with(DrawRole::jump_line);
  ASSERT_EQ(ground.size(), 1u);
  ASSERT_EQ(jump.size(), 1u);
  for (Vec2 p : list.path_points(*ground[0])) EXPECT_EQ(p.y, 0);
  for (Vec2 p : list.path_points(*jump[0])) EXPECT_EQ(p.y, 0.4);
  Bounds span;
  for (Vec2 p : list.path_points(*jump[0])) span.add(p);
  EXPECT_LE(span.min.x, -3);
  EXPECT_GE(span.max.x, 5);
  EXPECT_GT(jump[0]->dash, 0);
  EXPECT_GT(jump[0]->gap, 0);
  EXPECT_EQ(ground[0]->dash, 0);
  EXPECT_EQ(list.fills.size(), 1u);  // the earth below the line, since the view reaches below it
  input.jump_line_height = 0;
  EXPECT_TRUE(build_scene(input).paths_with(DrawRole::jump_line).empty());
}

TEST(Scene, TheDoodleIsColouredByTokenAndThePlayedPartIsHighlighted) {
  auto doodle = arc_doodle(0, 1, 0.2, 0, 1.0);  // 101 points, t 0..1
  std::vector<Token> tokens(2);
  tokens[0].symbol = 'a';
  tokens[0].first = 0;
  tokens[0].last = 50;
  tokens[1].symbol = 'b';
  tokens[1].first = 50;
  tokens[1].last = 100;
  SceneInput input;
  input.doodle = doodle;
  input.tokens = tokens;
  SceneStyle style;

  DrawList none_played = build_scene(input, style);
  auto unplayed = none_played.paths_with(DrawRole::doodle);
  ASSERT_EQ(unplayed.size(), 2u);
  EXPECT_EQ(unplayed[0]->color, mix(style.token_a, style.paper, style.unplayed_fade));
  EXPECT_EQ(unplayed[1]->color, mix(style.token_b, style.paper, style.unplayed_fade));
  EXPECT_TRUE(none_played.paths_with(DrawRole::doodle_played).empty());
  EXPECT_TRUE(none_played.paths_with(DrawRole::playhead).empty());

  input.played_until = 0.255;  // a quarter and a bit: inside the first token, between samples
  DrawList quarter = build_scene(input, style);
  auto played = quarter.paths_with(DrawRole::doodle_played);
  ASSERT_EQ(played.size(), 1u);
  EXPECT_EQ(played[0]->color, style.token_a);
  EXPECT_GT(played[0]->width, unplayed[0]->width);
  auto played_points = quarter.path_points(*played[0]);
  EXPECT_NEAR(played_points.back().x, 0.255, 1e-9);  // x = t on this doodle
  EXPECT_NEAR(played_points.front().x, 0, 1e-12);
  auto rest = quarter.paths_with(DrawRole::doodle);
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_NEAR(quarter.path_points(*rest[0]).front().x, 0.255, 1e-9);  // no gap, no overlap
  auto playhead = quarter.paths_with(DrawRole::playhead);
  ASSERT_FALSE(playhead.empty());
  EXPECT_NEAR(quarter.path_points(*playhead[0])[0].x, 0.255, 1e-9);

  input.played_until = std::numeric_limits<double>::infinity();
  DrawList all = build_scene(input, style);
  EXPECT_EQ(all.paths_with(DrawRole::doodle_played).size(), 2u);
  EXPECT_TRUE(all.paths_with(DrawRole::doodle).empty());
}

TEST(Scene, NoLineIsDrawnAcrossAPenUp) {
  auto first = arc_doodle(0, 1, 0.2, 0, 0.5);
  auto second = arc_doodle(2, 3, 0.2, 1.0, 0.5);
  std::vector<TimedPoint> doodle = first;
  doodle.insert(doodle.end(), second.begin(), second.end());
  std::vector<size_t> starts = {0, first.size()};
  SceneInput input;
  input.doodle = doodle;
  input.stroke_starts = starts;
  DrawList list = build_scene(input);
  for (const auto& path : list.paths) {
    if (path.role != DrawRole::doodle) continue;
    auto pts = list.path_points(path);
    for (size_t k = 1; k < pts.size(); ++k) EXPECT_LT(glm::distance(pts[k - 1], pts[k]), 0.5);
  }
  EXPECT_EQ(list.paths_with(DrawRole::doodle).size(), 2u);
}

TEST(Scene, ColouringByMotionUsesOneColourPerMotion) {
  auto doodle = arc_doodle(0, 1, 0.2, 0, 1.0);
  std::vector<Token> tokens(2);
  tokens[0] = Token{'a', 0, 50};
  tokens[1] = Token{'b', 50, 100};
  std::vector<Motion> motions(1);
  motions[0].type = "walk";
  motions[0].first_token = 0;
  motions[0].last_token = 1;
  motions[0].start = {0, 0};
  motions[0].end = {1, 0};
  SceneInput input;
  input.doodle = doodle;
  input.tokens = tokens;
  input.motions = motions;
  input.coloring = DoodleColoring::by_motion;
  DrawList list = build_scene(input);
  EXPECT_EQ(list.paths_with(DrawRole::doodle).size(), 1u);
  EXPECT_EQ(list.paths_with(DrawRole::motion_marker).size(), 2u);  // take-off and landing
}

TEST(Scene, BrokenRecognitionDataNeverCrashes) {
  auto doodle = arc_doodle(0, 1, 0.2, 0, 0.2);
  std::vector<Token> tokens = {Token{'a', 5, 1000}, Token{'z', 3000, 4000}, Token{'b', 7, 2}};
  std::vector<Motion> motions(1);
  motions[0].first_token = 10;
  motions[0].last_token = 20;
  std::vector<size_t> starts = {0, 5, 5, 999, 3};
  SceneInput input;
  input.doodle = doodle;
  input.tokens = tokens;
  input.motions = motions;
  input.stroke_starts = starts;
  input.played_until = 0.1;
  DrawList list = build_scene(input);
  EXPECT_FALSE(list.paths.empty());
  input.coloring = DoodleColoring::by_motion;
  EXPECT_FALSE(build_scene(input).paths.empty());
  SceneInput empty;
  EXPECT_FALSE(build_scene(empty).paths.empty());  // the ground still
}

TEST(Scene, RebuildingIntoTheSameListReusesItsStorage) {
  Skeleton skeleton = stick_human();
  Pose pose = standing_pose(skeleton);
  auto doodle = arc_doodle(0, 1, 0.2, 0, 1.0);
  SceneInput input;
  input.skeleton = &skeleton;
  input.pose = &pose;
  input.doodle = doodle;
  DrawList list;
  build_scene(input, {}, list);
  const Vec2* storage = list.points.data();
  size_t count = list.points.size();
  pose.hip.x += 0.5;
  build_scene(input, {}, list);
  EXPECT_EQ(list.points.data(), storage);
  EXPECT_EQ(list.points.size(), count);
}

// Onion skin: each ghost is the whole character in its own pose, behind the doodle and the solid
// character, and the older a ghost the nearer its ink is to the paper.
TEST(Scene, OnionGhostsStandBehindAndFadeWithAge) {
  Skeleton skeleton = stick_human();
  std::vector<Pose> ghosts = {standing_pose(skeleton, {0, 0.9}), standing_pose(skeleton, {1, 0.9}),
                              standing_pose(skeleton, {2, 0.9})};
  Pose now = standing_pose(skeleton, {3, 0.9});
  auto doodle = arc_doodle(0, 3, 0.3, 0, 1);
  SceneInput input;
  input.skeleton = &skeleton;
  input.pose = &now;
  input.doodle = doodle;
  input.ghosts = ghosts;
  SceneStyle style;
  DrawList list = build_scene(input, style);

  auto near_paths = list.paths_with(DrawRole::ghost);
  ASSERT_EQ(near_paths.size(), 3u * 8u) << "7 link strokes and the annotation per ghost";
  EXPECT_EQ(list.paths_with(DrawRole::ghost_far).size(), 3u * 5u);
  auto distance_to_paper = [&](Rgba c) {
    return std::abs(c.r - style.paper.r) + std::abs(c.g - style.paper.g) + std::abs(c.b - style.paper.b);
  };
  double previous = -1;
  for (int g = 0; g < 3; ++g) {
    Bounds where;
    double darkness = -1;
    for (const DrawPath* path : near_paths) {
      if (path->source != g) continue;
      for (Vec2 p : list.path_points(*path)) where.add(p);
      darkness = distance_to_paper(path->color);
    }
    EXPECT_NEAR(where.center().x, ghosts[size_t(g)].hip.x, 0.2) << "ghost " << g;
    EXPECT_GT(darkness, previous) << "ghost " << g << " is no darker than the older one";
    EXPECT_LT(darkness, distance_to_paper(style.ink)) << "ghost " << g << " is as dark as the character";
    previous = darkness;
  }
  // Drawn before (under) the doodle and the solid character.
  size_t last_ghost = 0, first_doodle = list.paths.size(), first_character = list.paths.size();
  for (size_t i = 0; i < list.paths.size(); ++i) {
    DrawRole role = list.paths[i].role;
    if (role == DrawRole::ghost || role == DrawRole::ghost_far) last_ghost = i;
    if (role == DrawRole::doodle || role == DrawRole::doodle_played) first_doodle = std::min(first_doodle, i);
    if (role == DrawRole::character) first_character = std::min(first_character, i);
  }
  EXPECT_LT(last_ghost, first_doodle);
  EXPECT_LT(last_ghost, first_character);
}

TEST(Scene, OnionGhostsAreEvenlySpacedOverTheAnimationAndStopBeforeItsEnd) {
  std::vector<double> sampled;
  std::vector<Pose> ghosts;
  auto sample = [&](double t, Pose& pose) {
    sampled.push_back(t);
    pose.hip = {t, 0.9};
  };
  sample_onion_ghosts(sample, 2.0, 4, ghosts);
  ASSERT_EQ(ghosts.size(), 4u);
  std::vector<double> expected = {0.0, 0.5, 1.0, 1.5};
  EXPECT_EQ(sampled, expected);
  EXPECT_DOUBLE_EQ(ghosts[3].hip.x, 1.5);
  sample_onion_ghosts(sample, std::nan(""), 2, ghosts);  // a broken duration: every ghost at the start
  EXPECT_DOUBLE_EQ(ghosts[1].hip.x, 0.0);
  sample_onion_ghosts(nullptr, 2.0, 3, ghosts);
  EXPECT_TRUE(ghosts.empty());
}

TEST(Camera, FitKeepsTheBoundsInsideTheMargins) {
  Bounds bounds;
  bounds.add({-1, 0});
  bounds.add({7, 2});
  Camera2D camera = fit_camera(bounds, 1280, 720, 0.1);
  for (Vec2 corner : {bounds.min, bounds.max, Vec2{bounds.min.x, bounds.max.y}}) {
    Vec2 px = camera.world_to_pixel(corner, 1280, 720);
    EXPECT_GE(px.x, 72 - 1e-6);
    EXPECT_LE(px.x, 1280 - 72 + 1e-6);
    EXPECT_GE(px.y, 72 - 1e-6);
    EXPECT_LE(px.y, 720 - 72 + 1e-6);
  }
  Vec2 back = camera.pixel_to_world(camera.world_to_pixel({3.3, 1.1}, 1280, 720), 1280, 720);
  EXPECT_NEAR(glm::distance(back, Vec2{3.3, 1.1}), 0, 1e-12);
  // y up in the world is y down in the image.
  EXPECT_LT(camera.world_to_pixel({0, 2}, 1280, 720).y, camera.world_to_pixel({0, 0}, 1280, 720).y);
}

TEST(Camera, FollowMovesOnlyWhenTheSubjectLeavesTheDeadZone) {
  Camera2D camera;
  camera.center = {0, 1};
  Bounds subject;
  subject.add({-0.2, 0});
  subject.add({0.2, 1.8});
  Camera2D still = follow_camera(camera, subject, 1280, 720, 3.0);
  EXPECT_EQ(still.center.x, 0);
  EXPECT_NEAR(still.pixels_per_metre, 240, 1e-12);
  Bounds ahead;
  ahead.add({4, 0});
  ahead.add({4.4, 1.8});
  Camera2D moved = follow_camera(still, ahead, 1280, 720, 3.0);
  EXPECT_GT(moved.center.x, 0);
  Vec2 px = moved.world_to_pixel({4.4, 0}, 1280, 720);
  EXPECT_LT(px.x, 1280);
  Vec2 ground = moved.world_to_pixel({0, 0}, 1280, 720);
  EXPECT_NEAR(ground.y, 720 * 0.9, 1);
}

}  // namespace
}  // namespace doodle

namespace doodle {
namespace {

// The renderer draws strokes exactly where the character stage says they are, for the preset
// human in its reference pose and in a pose with every bone turned.
TEST(Scene, StrokesOfThePresetHumanAreWhereTheCharacterStagePutsThem) {
  SketchFile sketch;
  sketch.character.preset = "human";
  auto scene = load_scene(sketch);
  ASSERT_TRUE(scene) << "the preset human does not load: " << scene.error().text();
  const Skeleton& skeleton = scene->skeleton;
  Pose turned = reference_pose(skeleton);
  turned.hip += Vec2{0.7, 0.2};
  auto rng = test::seeded_rng(7);
  std::uniform_real_distribution<double> turn(-0.8, 0.8);
  for (double& angle : turned.world_angles) angle += turn(rng);
  for (const Pose& pose : {reference_pose(skeleton), turned}) {
    SceneInput input;
    input.skeleton = &skeleton;
    input.pose = &pose;
    DrawList list = build_scene(input);
    auto joints = joint_positions(skeleton, pose);
    auto frames = bone_frames(skeleton, pose);
    for (size_t b = 0; b < skeleton.bones.size(); ++b)
      EXPECT_NEAR(glm::distance(frames[b].end, joints[size_t(skeleton.bones[b].end)]), 0, 1e-9) << "bone " << b;
    size_t checked = 0;
    for (const auto& stroke : skeleton.strokes) {
      DrawRole role = stroke.is_link ? DrawRole::character : DrawRole::annotation;
      const DrawPath* path = path_of_stroke(list, role, stroke.stroke);
      ASSERT_NE(path, nullptr) << "stroke " << stroke.stroke;
      Polyline expected = stroke_in_pose(skeleton, pose, stroke);
      auto drawn = list.path_points(*path);
      ASSERT_EQ(drawn.size(), expected.size());
      for (size_t k = 0; k < drawn.size(); ++k) EXPECT_NEAR(glm::distance(drawn[k], expected[k]), 0, 1e-9);
      ++checked;
    }
    EXPECT_EQ(checked, skeleton.strokes.size());
    EXPECT_GE(list.paths_with(DrawRole::character).size(), 7u);
    EXPECT_FALSE(list.paths_with(DrawRole::character_far).empty());
  }
}

}  // namespace
}  // namespace doodle
