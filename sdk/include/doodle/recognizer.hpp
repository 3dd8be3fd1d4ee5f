// Parsing and identification (paper 4.2): tokens are grouped into words at ground contacts and
// pauses, words are matched against the token expressions plugins registered (linear-time
// automata), and identification picks the motion. Streaming: motions commit as soon as final.
#pragma once
#include <doodle/motion.hpp>
#include <doodle/plugin.h>
#include <doodle/sketch.hpp>
#include <doodle/token_regex.hpp>
#include <doodle/tokenizer.hpp>
#include <doodle/vocabulary.hpp>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace doodle {

// A motion as a plugin registered it, with its compiled expression.
struct RegisteredMotion {
  std::string name, plugin, expression, program, summary;
  bool has_backward = false;
  int priority = 0;
  doodle_identify_fn identify = nullptr;
  void* user = nullptr;
  TokenRegex regex;
};

// Why a word became what it became: shown by the editor's inspector and `recognize --json`.
struct WordTrace {
  std::string word;
  size_t first_token = 0, last_token = 0;
  std::vector<std::string> matched;   // motions whose expression matched, in the order asked
  std::string chosen;                 // the motion that accepted, or "unknown"
  std::string reason;                 // e.g. "height 0.62 > h_walk 0.40; feet apart after walk"
  doodle_gesture features{};          // what identification saw (word/previous point into traces)
  std::string previous_storage;
};

struct Recognition {
  std::vector<Token> tokens;
  std::vector<Motion> motions;        // in sketch order, stands and unknowns included
  std::vector<WordTrace> traces;
  std::vector<double> commit_times;   // per motion: sketch time it was committed (streaming)
};

// Batch recognition of a whole doodle.
Recognition recognize(const MotionPoints& motion, const Vocabulary& vocabulary,
                      const RecognitionThresholds& thresholds);

// Streaming recognition: points in, motions out as soon as they are final.
class StreamingRecognizer {
 public:
  StreamingRecognizer(std::shared_ptr<const Vocabulary> vocabulary, const RecognitionThresholds& thresholds);
  void add_point(const TimedPoint& point, bool pen_down = false);
  void finish();
  const Recognition& result() const;  // committed motions so far
  size_t committed_count() const;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

// CONTRACT.md's `doodle recognize --json` object.
nlohmann::json recognition_to_json(const Recognition& recognition, const std::string& vocabulary_name);

}  // namespace doodle
