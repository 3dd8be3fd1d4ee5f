// Identification of hand-made gestures (what measure_word would report) by the human vocabulary's
// plugins: shared by the tests of identification, confidence and scribbles.
#pragma once
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>

#include "doodle_generator.hpp"
#include "test_support.hpp"

namespace doodle::test {

class Identification : public WithHumanVocabulary {
 protected:
  Motion identify_motion(const char* word, doodle_gesture g, WordTrace* trace = nullptr) {
    Word w;
    w.symbols = word;
    g.word = word;
    return identify_word(w, g, *vocabulary, vocabulary->thresholds, trace);
  }
  std::string identify(const char* word, doodle_gesture g, WordTrace* trace = nullptr) {
    return identify_motion(word, g, trace).type;
  }
  // An arc along +x from the origin: its length, apex height and apex ratio.
  static doodle_gesture arc_gesture(double length, double height, double alpha, bool feet_together = false) {
    doodle_gesture g{};
    g.end_x = length;
    g.length = length;
    g.height = g.apex_y = height;
    g.alpha = alpha;
    g.apex_x = alpha * length;
    g.direction = 1;
    g.feet_together = feet_together;
    return g;
  }
  // A generated doodle drawn with the input profile of `round` (each profile in turn), recognized.
  Recognition recognize_drawn(std::mt19937_64& rng, int round) {
    DoodleOptions options;
    options.profile = kInputProfiles[size_t(round) % kInputProfiles.size()];
    auto doodle = generate_doodle(rng, options);
    return recognize(flatten_motion(doodle.motion), *vocabulary, vocabulary->thresholds);
  }
};

}  // namespace doodle::test
