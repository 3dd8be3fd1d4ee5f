// Scribbles are not gestures: zigzags in the air, tangles turning sharply both ways, hatching and
// stars drawn in one stroke, from a tablet, a mouse and a shaky hand, all come out `unknown`, with
// a reason that says what was expected. Tuned on one seed, held to the same on another.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "scribble_generator.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

struct ScribbleTally {
  int scribbles = 0, named = 0;  // named: became at least one motion
  std::map<std::string, int> motions_named;
  std::vector<std::string> examples;
};

ScribbleTally recognize_scribbles(const Vocabulary& vocabulary, uint64_t seed, int count) {
  ScribbleTally tally;
  for (const auto& scribble : test::scribble_corpus(seed, count)) {
    Recognition recognition = recognize(flatten_motion(scribble.motion), vocabulary, vocabulary.thresholds);
    ++tally.scribbles;
    bool named = false;
    for (size_t i = 0; i < recognition.motions.size(); ++i) {
      const Motion& motion = recognition.motions[i];
      if (motion.type == "unknown") {
        // The reason says what the drawing was taken for and what it lacked.
        const std::string& reason = recognition.traces[i].reason;
        EXPECT_FALSE(reason.empty()) << scribble.description;
        continue;
      }
      named = true;
      ++tally.motions_named[motion.type];
      if (tally.examples.size() < 12)
        tally.examples.push_back(scribble.description + " -> " + motion.type + " (" + recognition.traces[i].word +
                                 "): " + recognition.traces[i].reason);
    }
    tally.named += named;
  }
  std::printf("%d of %d scribbles became motions\n", tally.named, tally.scribbles);
  for (auto& [type, n] : tally.motions_named) std::printf("  %3d x %s\n", n, type.c_str());
  for (auto& example : tally.examples) std::printf("  e.g. %s\n", example.c_str());
  return tally;
}

class Scribbles : public test::WithHumanVocabulary {};

// The seed the structural limits were chosen on.
TEST_F(Scribbles, NoScribbleOfTheTuningSeedBecomesAMotion) {
  auto tally = recognize_scribbles(*vocabulary, 1, 120);
  EXPECT_EQ(tally.named, 0);
}

// A seed that was not looked at while choosing them.
TEST_F(Scribbles, NoScribbleOfAnotherSeedBecomesAMotion) {
  auto tally = recognize_scribbles(*vocabulary, 8675309, 120);
  EXPECT_EQ(tally.named, 0);
}

TEST_F(Scribbles, AnUnknownScribbleSaysWhatWasExpectedAndWhatWasFound) {
  std::mt19937_64 rng(5);
  auto star = test::draw_scribble(rng, test::ScribbleKind::star, test::ScribbleDevice::tablet);
  Recognition recognition = recognize(flatten_motion(star.motion), *vocabulary, vocabulary->thresholds);
  ASSERT_FALSE(recognition.motions.empty()) << star.description;
  for (size_t i = 0; i < recognition.motions.size(); ++i) {
    EXPECT_EQ(recognition.motions[i].type, "unknown") << star.description;
    const std::string& reason = recognition.traces[i].reason;
    EXPECT_NE(reason.find("expected"), std::string::npos) << reason;
    EXPECT_NE(reason.find("sharp corner"), std::string::npos) << reason;
  }
}

}  // namespace
}  // namespace doodle
