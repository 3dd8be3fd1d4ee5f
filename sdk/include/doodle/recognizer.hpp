// Parsing and identification (paper 4.2): tokens are grouped into words at ground contacts and
// pauses, words are matched against the token expressions plugins registered (linear-time
// automata), and identification picks the motion. Streaming: motions commit as soon as final.
#pragma once
#include <doodle/motion.hpp>
#include <doodle/plugin.h>
#include <doodle/recognition_thresholds.hpp>
#include <doodle/sketch.hpp>
#include <doodle/token_regex.hpp>
#include <doodle/tokenizer.hpp>

#include <map>
#include <memory>
#include <span>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace doodle {

// A plugin whose init succeeded (sdk/src/vocabulary/plugin_host.cpp). Held by the vocabulary that
// loaded it, its copies and its motions; the last of them to go calls the plugin's deinit.
struct LoadedPlugin;

// A motion as a plugin registered it, with its compiled expression.
struct RegisteredMotion {
  std::string name, plugin, expression, program, summary;
  std::string source;  // where a gesture declared as data was declared ("FILE:LINE"), else empty
  bool has_backward = false;
  int priority = 0;
  doodle_identify_fn identify = nullptr;
  void* user = nullptr;
  TokenRegex regex;
  // The plugin stays initialised (no deinit) while a motion that calls into it exists.
  std::shared_ptr<const LoadedPlugin> loaded_plugin;
  std::shared_ptr<const void> user_data;  // what `user` points into, when the host owns it (a rule)
};

// What recognition reads of a vocabulary. The vocabulary stage's Vocabulary is one (it loads the
// plugins that register the motions); recognition itself never loads anything.
struct MotionVocabulary {
  RecognitionThresholds thresholds;
  std::vector<std::shared_ptr<const RegisteredMotion>> motions;  // from the plugins, in load order
  std::vector<std::string> feet_apart_after;  // motions that end with the feet apart (a jump after them is a leap)
};

// Why a word became what it became: shown by the editor's inspector and `recognize --json`.
struct WordTrace {
  std::string word;
  size_t first_token = 0, last_token = 0;
  std::vector<std::string> matched;   // motions whose expression matched, in the order asked
  std::string chosen;                 // the motion that accepted, or "unknown"
  std::string reason;                 // e.g. "height 0.62 > h_walk 0.40; feet apart after walk"
  double confidence = 1;              // as Motion::confidence
  std::string runner_up;              // as Motion::runner_up
  std::string deciding;               // the threshold whose margin set the confidence ("h_walk")
  doodle_gesture features{};          // what identification saw (word/previous point into traces)
  std::string previous_storage;
};

struct Recognition {
  std::vector<Token> tokens;
  std::vector<Motion> motions;        // in sketch order, stands and unknowns included
  std::vector<WordTrace> traces;
  std::vector<double> commit_times;   // per motion: sketch time it was committed (streaming)
};


// --- Stages, each pure and testable alone -------------------------------------------------

// A word: consecutive tokens between two ground contacts, pauses or pen lifts.
struct Word {
  size_t first_token = 0, last_token = 0;  // inclusive
  std::string symbols;
  double pause_after = 0;                  // rest after its last token (stand when long)
};

// The token lies within ground_tolerance of the ground and is flat: it rises less than
// step_min_height above its lower end (a very low step is not a stroke along the ground).
bool stays_along_ground(const Token& token, const RecognitionThresholds& thresholds);

// Decides whether the word that ends with tokens[index] is over there (ground contact that is
// not the bottom of a loop, a low dip between arcs, a pause or a pen lift). Causal: looks at
// tokens up to index and the points known so far (for a low dip, whether the pen then went on
// down: a token is final only once the tokenizer has seen where the pen went after it).
bool word_ends_after(std::span<const Token> tokens, size_t index, size_t word_first,
                     std::span<const TimedPoint> points, const RecognitionThresholds& thresholds);

// What identification sees of a word: start, end, apex, alpha, loops and their turning, dips.
doodle_gesture measure_word(const Word& word, std::span<const Token> tokens,
                            std::span<const TimedPoint> points, const RecognitionThresholds& thresholds);

// Asks the motions whose expressions match the word, by priority; the first that accepts wins.
Motion identify_word(const Word& word, const doodle_gesture& gesture, const MotionVocabulary& vocabulary,
                     const RecognitionThresholds& thresholds, WordTrace* trace);

// Batch recognition of a whole doodle.
Recognition recognize(const MotionPoints& motion, const MotionVocabulary& vocabulary,
                      const RecognitionThresholds& thresholds);

// Streaming recognition: points in, motions out as soon as they are final.
class StreamingRecognizer {
 public:
  StreamingRecognizer(std::shared_ptr<const MotionVocabulary> vocabulary, const RecognitionThresholds& thresholds);
  void add_point(const TimedPoint& point, bool pen_down = false);
  void reserve(size_t points);  // room for this many points
  void finish();
  const Recognition& result() const;  // committed motions so far
  size_t committed_count() const;
  // The live reading of the words after the last committed one, in order, and since when each
  // has read so: what a live view plays before the words are final. A final word that reads the
  // same is committed from that time, so the view never has to jump.
  std::vector<Motion> provisional_motions() const;
  std::vector<double> provisional_times() const;
  // Changes whenever the committed motions or the live reading change.
  size_t live_version() const;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

// What later stages add to `doodle recognize --json`: synthesis its notes on each motion, a
// scene where each motion goes and its planes at the top. Keys of recognition's own are left out.
struct RecognitionJsonExtras {
  std::vector<nlohmann::json::object_t> motions;  // by motion (fewer than the motions is fine)
  nlohmann::json::object_t top;
};
// The `doodle recognize --json` text of docs/contract.md, indented, with a newline at its end:
// written as it goes (a long doodle's document cost more to build than to write), the same bytes
// as dump_json(document, 2) of the document it describes.
std::string recognition_json_text(const Recognition& recognition, const std::string& vocabulary_name,
                                  const RecognitionJsonExtras& extras = {});

}  // namespace doodle
