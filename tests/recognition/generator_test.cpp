// The doodle generator: its doodles are well formed and its expectations agree with its drawing.
#include "doodle_generator.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace doodle::test {
namespace {

TEST(DoodleGenerator, EveryKindAndProfileGivesWellFormedStrokes) {
  auto rng = seeded_rng(11);
  for (InputProfile profile : kInputProfiles) {
    for (GestureKind kind : kGestureKinds) {
      for (Direction dir : {Direction::forward, Direction::backward}) {
        DoodleOptions options;
        options.profile = profile;
        GeneratedDoodle d = draw_gestures(rng, {{GestureKind::walk, Direction::forward}, {kind, dir}}, options);
        ASSERT_EQ(d.gestures.size(), 2u);
        ASSERT_FALSE(d.motion.empty());
        double last = -1;
        for (const auto& stroke : d.motion) {
          ASSERT_FALSE(stroke.empty());
          for (const auto& p : stroke) {
            ASSERT_GE(p.t, last) << gesture_name(kind) << " " << profile_name(profile);
            last = p.t;
          }
        }
        const ExpectedGesture& g = d.gestures[1];
        EXPECT_LE(g.t0, g.t1);
        EXPECT_GE(g.t0, d.gestures[0].t1);
        EXPECT_EQ(g.type, kind == GestureKind::jump || kind == GestureKind::leap ? "leap" : gesture_name(kind));
        if (kind == GestureKind::stand) {
          EXPECT_TRUE(g.word.empty());
          EXPECT_GT(g.t1 - g.t0, 0.5);
        } else {
          EXPECT_FALSE(g.word.empty());
        }
        bool moving_backward = dir == Direction::backward && has_backward_variant(kind);
        if (kind != GestureKind::stand && kind != GestureKind::stomp_in_place && kind != GestureKind::tuck_jump) {
          EXPECT_EQ(g.direction, moving_backward ? Direction::backward : Direction::forward);
          if (moving_backward) EXPECT_LT(g.end.x, g.start.x) << gesture_name(kind);
          else EXPECT_GT(g.end.x, g.start.x) << gesture_name(kind);
        }
      }
    }
  }
}

TEST(DoodleGenerator, SizesFollowTheVocabulary) {
  auto rng = seeded_rng(12);
  for (int i = 0; i < 40; ++i) {
    for (GestureKind kind : {GestureKind::walk, GestureKind::tiptoe, GestureKind::stomp_walk, GestureKind::stiff_walk,
                             GestureKind::stomp_in_place, GestureKind::moonwalk}) {
      auto g = draw_gesture(rng, kind, Direction::forward).gestures[0];
      EXPECT_LT(g.height, 0.40) << gesture_name(kind);
      EXPECT_LT(std::abs(g.end.x - g.start.x), 1.0) << gesture_name(kind);
    }
    for (GestureKind kind : {GestureKind::jump, GestureKind::hop, GestureKind::tuck_jump, GestureKind::front_flip,
                             GestureKind::back_flip, GestureKind::butterfly, GestureKind::front_handspring}) {
      auto g = draw_gesture(rng, kind, Direction::forward).gestures[0];
      EXPECT_GT(g.height, 0.45) << gesture_name(kind);
    }
    auto walk = draw_gesture(rng, GestureKind::walk, Direction::forward).gestures[0];
    EXPECT_GE(walk.end.x - walk.start.x, 0.3 - 1e-9);
    EXPECT_LE(walk.end.x - walk.start.x, 0.9 + 1e-9);
    EXPECT_GE(walk.height, 0.08 - 1e-9);
    auto shuffle = draw_gesture(rng, GestureKind::shuffle, Direction::forward).gestures[0];
    EXPECT_LT(shuffle.end.x - shuffle.start.x, 1.0);
    auto slide = draw_gesture(rng, GestureKind::slide, Direction::backward).gestures[0];
    EXPECT_GT(slide.start.x - slide.end.x, 1.0);
    DoodleOptions three;
    three.loops = 3;
    auto flip = draw_gesture(rng, GestureKind::back_flip, Direction::forward, three).gestures[0];
    EXPECT_EQ(flip.rotations, 3);
    EXPECT_EQ(flip.word, "abababab");
  }
}

TEST(DoodleGenerator, ExpectedWordsFollowTheDrawingDirection) {
  auto rng = seeded_rng(13);
  auto fwd = draw_gesture(rng, GestureKind::stiff_walk, Direction::forward).gestures[0].word;
  auto back = draw_gesture(rng, GestureKind::stiff_walk, Direction::backward).gestures[0].word;
  ASSERT_EQ(fwd.size(), 2u);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NE(fwd[0], 'f');  // rising forward: "/" or steep
  EXPECT_NE(back[0], 'e'); // rising backward: "\" or steep
  EXPECT_EQ(draw_gesture(rng, GestureKind::stand, Direction::none).gestures[0].word, "");
}

TEST(DoodleGenerator, MouseQuantizesToPixels) {
  auto rng = seeded_rng(14);
  DoodleOptions options;
  options.profile = InputProfile::mouse;
  auto d = generate_doodle(rng, options);
  // Every coordinate is a multiple of one pixel size between 3 and 6 mm.
  double pixel = 0;
  for (const auto& stroke : d.motion)
    for (size_t i = 1; i < stroke.size(); ++i) {
      double dx = std::abs(stroke[i].x - stroke[i - 1].x);
      if (dx > 1e-9 && (pixel == 0 || dx < pixel)) pixel = dx;
    }
  EXPECT_GE(pixel, 0.003 - 1e-9);
  EXPECT_LE(pixel, 0.006 + 1e-9);
  double rate_sum = 0;
  size_t n = 0;
  for (const auto& stroke : d.motion)
    for (size_t i = 1; i + 1 < stroke.size(); ++i) { rate_sum += stroke[i].t - stroke[i - 1].t; ++n; }
  EXPECT_NEAR(rate_sum / double(n), 1.0 / 60, 1e-3);
}

TEST(DoodleGenerator, WordsByGestureAssignsTokensByTime) {
  GeneratedDoodle d;
  d.gestures.resize(2);
  d.gestures[0].t0 = 0; d.gestures[0].t1 = 1;
  d.gestures[1].t0 = 1.2; d.gestures[1].t1 = 2;
  Token a; a.symbol = 'a'; a.t0 = 0; a.t1 = 0.5;
  Token b; b.symbol = 'b'; b.t0 = 0.5; b.t1 = 1.05;
  Token h; h.symbol = 'h'; h.t0 = 1.2; h.t1 = 1.9;
  auto words = words_by_gesture(d, {a, b, h});
  EXPECT_EQ(words[0], "ab");
  EXPECT_EQ(words[1], "h");
}

}  // namespace
}  // namespace doodle::test
