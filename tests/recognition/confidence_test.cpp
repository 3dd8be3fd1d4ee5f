// Confidence and runner-up: every identification says how close it came to the next reading (the
// margin of the deciding threshold) and what that reading was, so a vocabulary author sees which
// threshold to move; `recognize --json` carries them with the reason for every motion.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include "doodle_generator.hpp"
#include "identification_fixture.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

using Confidence = test::Identification;

TEST_F(Confidence, AWalkJustUnderTheJumpLineIsUnsureAndNamesTheJump) {
  const double h_walk = vocabulary->thresholds.h_walk;
  WordTrace trace;
  Motion apart = identify_motion("ab", arc_gesture(0.6, h_walk - 0.01, 0.5), &trace);
  EXPECT_EQ(apart.type, "walk");
  EXPECT_LT(apart.confidence, 0.2);
  EXPECT_EQ(apart.runner_up, "leap") << "after a step the feet are apart";
  EXPECT_EQ(trace.runner_up, "leap");
  EXPECT_EQ(trace.deciding, "h_walk");
  EXPECT_NE(trace.reason.find("h_walk"), std::string::npos) << trace.reason;
  Motion together = identify_motion("ab", arc_gesture(0.6, h_walk - 0.01, 0.5, true));
  EXPECT_EQ(together.runner_up, "jump");
}

TEST_F(Confidence, AClearWalkIsSure) {
  Motion clear = identify_motion("ab", arc_gesture(0.5, 0.18, 0.5));
  EXPECT_EQ(clear.type, "walk");
  EXPECT_GE(clear.confidence, 0.9);
  // The higher the arc comes towards the jump line, the less sure the walk.
  Motion higher = identify_motion("ab", arc_gesture(0.5, 0.33, 0.5));
  EXPECT_EQ(higher.type, "walk");
  EXPECT_LT(higher.confidence, clear.confidence);
}

TEST_F(Confidence, AnApexRatioNearTheTipToeLineNamesTheWalk) {
  const double tiptoe_alpha = vocabulary->thresholds.tiptoe_alpha;
  WordTrace trace;
  Motion tiptoe = identify_motion("ab", arc_gesture(0.5, 0.18, tiptoe_alpha - 0.01), &trace);
  EXPECT_EQ(tiptoe.type, "tiptoe");
  EXPECT_EQ(tiptoe.runner_up, "walk");
  EXPECT_LT(tiptoe.confidence, 0.2);
  EXPECT_EQ(trace.deciding, "tiptoe_alpha");
  const double stomp_alpha = vocabulary->thresholds.stomp_alpha;
  Motion stomp = identify_motion("ab", arc_gesture(0.5, 0.18, stomp_alpha + 0.02));
  EXPECT_EQ(stomp.type, "stomp_walk");
  EXPECT_EQ(stomp.runner_up, "walk");
  EXPECT_LT(stomp.confidence, 0.2);
  EXPECT_GE(identify_motion("ab", arc_gesture(0.4, 0.18, 0.95)).confidence, 0.9)
      << "an apex this late is clearly a stomp";
}

TEST_F(Confidence, ALoopOfUnclearSenseNamesTheOtherFlip) {
  doodle_gesture g = arc_gesture(1.4, 1.1, 0.5);
  g.loops = 1;
  g.clockwise_loops = 1;
  g.clockwise_measure = 0.55;  // barely clockwise
  Motion unsure = identify_motion("abab", g);
  EXPECT_EQ(unsure.type, "front_flip");
  EXPECT_EQ(unsure.runner_up, "back_flip");
  EXPECT_LT(unsure.confidence, 0.2);
  g.clockwise_measure = 1.0;  // the turning of one whole clockwise loop
  Motion sure = identify_motion("abab", g);
  EXPECT_EQ(sure.type, "front_flip");
  EXPECT_GE(sure.confidence, 0.9);
}

// From the outside: every motion of `recognize --json` has a reason, a confidence in 0..1 and a
// runner-up (a motion type or null).
TEST_F(Confidence, EveryMotionInTheJsonCarriesReasonConfidenceAndRunnerUp) {
  auto rng = test::seeded_rng(23);
  int motions = 0, unsure = 0;
  for (int round = 0; round < 6; ++round) {
    Recognition recognition = recognize_drawn(rng, round);
    auto json = nlohmann::json::parse(recognition_json_text(recognition, "human"));
    for (const auto& motion : json["motions"]) {
      ++motions;
      ASSERT_TRUE(motion.contains("reason")) << motion.dump();
      EXPECT_FALSE(motion["reason"].get<std::string>().empty()) << motion.dump();
      ASSERT_TRUE(motion.contains("confidence")) << motion.dump();
      double confidence = motion["confidence"].get<double>();
      EXPECT_GE(confidence, 0.0);
      EXPECT_LE(confidence, 1.0);
      ASSERT_TRUE(motion.contains("runner_up")) << motion.dump();
      EXPECT_TRUE(motion["runner_up"].is_null() || motion["runner_up"].is_string()) << motion.dump();
      if (motion["runner_up"].is_string()) {
        EXPECT_NE(motion["runner_up"], motion["type"]) << motion.dump();
      }
      unsure += confidence < 1.0;
    }
  }
  EXPECT_GT(motions, 20);
  EXPECT_GT(unsure, 0) << "drawn gestures are not all perfectly clear";
}

TEST_F(Confidence, AnUnknownSaysWhatWasExpected) {
  WordTrace trace;
  Motion lone = identify_motion("g", arc_gesture(0.0, 0.3, 0.5), &trace);
  EXPECT_EQ(lone.type, "unknown");
  EXPECT_NE(trace.reason.find("match no motion"), std::string::npos) << trace.reason;
  // A fall then a rise in the air matches the ground strokes' expression, but is no shuffle.
  Motion dip = identify_motion("ba", arc_gesture(0.6, 0.2, 0.5), &trace);
  EXPECT_EQ(dip.type, "unknown");
  EXPECT_NE(trace.reason.find("expected a short straight stroke along the ground (shuffle)"), std::string::npos)
      << trace.reason;
}

}  // namespace
}  // namespace doodle
