// Parsing and identification over the streaming tokenizer: words are cut as soon as their end
// is certain, identified by the registered motions (priority order), and committed to the queue
// with the sketch time of the commit so the recognition delay can be measured and replayed.
#include <doodle/recognizer.hpp>

#include <doodle/json_text.hpp>

#include "word_path.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>

namespace doodle {

const char* to_string(Direction direction) {
  switch (direction) {
    case Direction::forward: return "forward";
    case Direction::backward: return "backward";
    case Direction::none: break;
  }
  return "none";
}

namespace {

// Threshold look-up for plugins, by name, over the scaled thresholds of this recognition.
// Plugins name thresholds with string literals, so the names' addresses repeat: they are
// remembered in a small table hashed on the address, and a look-up is a probe or two rather
// than a string search (a scan of the addresses seen was a fiftieth of the recognition time).
struct ThresholdView {
  std::map<std::string, double, std::less<>> values;
  struct Seen {
    const char* name = nullptr;
    const double* value = nullptr;  // null: no such threshold
  };
  mutable std::vector<Seen> seen = std::vector<Seen>(64);  // a power of two, at most half full
  mutable size_t seen_count = 0;

  static size_t slot_of(const char* name, size_t slots) {
    return size_t((reinterpret_cast<uintptr_t>(name) >> 3) * 0x9E3779B97F4A7C15ull) & (slots - 1);
  }
  void remember(const char* name, const double* value) const {
    if (2 * (seen_count + 1) > seen.size()) {
      std::vector<Seen> old(seen.size() * 2);
      old.swap(seen);
      for (const Seen& s : old)
        if (s.name) place(s);
    }
    place({name, value});
    ++seen_count;
  }
  void place(Seen entry) const {
    for (size_t i = slot_of(entry.name, seen.size());; i = (i + 1) & (seen.size() - 1))
      if (!seen[i].name) {
        seen[i] = entry;
        return;
      }
  }
  static double get(const void* context, const char* name, double fallback) {
    if (!name) return fallback;
    const auto* view = static_cast<const ThresholdView*>(context);
    const size_t mask = view->seen.size() - 1;
    for (size_t i = slot_of(name, view->seen.size()); view->seen[i].name; i = (i + 1) & mask)
      if (view->seen[i].name == name) return view->seen[i].value ? *view->seen[i].value : fallback;
    auto it = view->values.find(std::string_view(name));
    const double* value = it == view->values.end() ? nullptr : &it->second;
    view->remember(name, value);
    return value ? *value : fallback;
  }
};

// A plugin's identify reads the thresholds of recognition, as scaled for this character.
ThresholdView make_view(const RecognitionThresholds& thresholds) {
  ThresholdView view;
  for (const RecognitionThresholdName& named : recognition_threshold_table())
    view.values.emplace(named.name, named.of(thresholds));
  return view;
}

// A number as the reasons show it: three significant digits, as printf's %.3g (and an ostream
// at precision 3) writes it, without the ostream (formatting was a twentieth of recognition).
std::string format_number(double value) {
  char text[32];
  auto written = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 3);
  return std::string(text, written.ptr);
}

std::string format_reason(const doodle_gesture& g, const RecognitionThresholds& th) {
  auto n = format_number;
  auto i = [](int value) { return std::to_string(value); };
  return "height " + n(g.height) + (g.height > th.h_walk ? " > " : " <= ") + "h_walk " + n(th.h_walk) + ", length " +
         n(g.length) + (g.length > th.d_maxstep ? " > " : " <= ") + "d_maxstep " + n(th.d_maxstep) + ", alpha " +
         n(g.alpha) + ", from y " + n(g.start_y) + " to " + n(g.end_y) + ", loops " + i(g.loops) + " (" +
         i(g.clockwise_loops) + " clockwise), dips " + i(g.dips) + ", corners " + i(g.corners) + ", sharp corners " +
         i(g.sharp_corners) + ", turning runs " + i(g.turning_runs) + " (" + n(g.turning) + " turns)" +
         (g.feet_together ? ", feet together" : ", feet apart");
}

// What the host hands a plugin to fill: pre-filled from the gesture, with its struct_size.
doodle_identification prefilled_identification(const doodle_gesture& gesture) {
  return doodle_identification{sizeof(doodle_identification), gesture.height, gesture.loops, 0, 0, nullptr};
}

// The first of `candidates` (in the order asked) that accepts the gesture, or null.
const RegisteredMotion* first_accepting(const std::vector<const RegisteredMotion*>& candidates,
                                        const doodle_gesture& gesture, const doodle_thresholds& thresholds,
                                        doodle_identification* out) {
  for (const RegisteredMotion* candidate : candidates) {
    *out = prefilled_identification(gesture);
    if (candidate->identify(candidate->user, &gesture, &thresholds, out)) return candidate;
  }
  return nullptr;
}

// A deciding comparison of one measure of the word against one threshold. The measure is moved
// just past the threshold and the plugins are asked again: when the reading changes, the
// threshold decided, its margin (|value - limit| / scale, 1 = clear) sets the confidence and the
// changed reading is the runner-up. `scale` is the margin at which a reading counts as clear.
struct Probe {
  const char* measure;
  const char* threshold;
  double value, limit, scale;
  enum Field { height, length, alpha, clockwise, sharp_corners, turning_runs } field;
};

std::vector<Probe> deciding_probes(const doodle_gesture& g, const RecognitionThresholds& th) {
  double alpha_scale = std::max(1e-6, 0.5 * (th.stomp_alpha - th.tiptoe_alpha));
  std::vector<Probe> probes = {
      {"height", "h_walk", g.height, th.h_walk, 0.5 * th.h_walk, Probe::height},
      {"length", "d_maxstep", g.length, th.d_maxstep, 0.5 * th.d_maxstep, Probe::length},
      {"length", "in_place_max", g.length, th.in_place_max, th.in_place_max, Probe::length},
      {"height", "step_min_height", g.height, th.step_min_height, th.step_min_height, Probe::height},
      {"height", "ground_tolerance", g.height, th.ground_tolerance, 0.5 * th.ground_tolerance, Probe::height},
      {"alpha", "tiptoe_alpha", g.alpha, th.tiptoe_alpha, alpha_scale, Probe::alpha},
      {"alpha", "stomp_alpha", g.alpha, th.stomp_alpha, alpha_scale, Probe::alpha},
  };
  if (g.loops > 0) {
    // The loops' sense: clockwise_loops is clockwise_measure rounded; the nearest half decides.
    double nearest = std::round(g.clockwise_measure);
    double limit = g.clockwise_measure >= nearest ? nearest + 0.5 : nearest - 0.5;
    probes.push_back({"loop sense", "the turning's half-way", g.clockwise_measure, limit, 0.5, Probe::clockwise});
  }
  // The structure: counts, so the limit lies half-way between the most allowed and one more; a
  // count one past it (or short of it) is clear.
  for (auto [name, most] : {std::pair{"arc_max_sharp_corners", th.arc_max_sharp_corners},
                            std::pair{"figure_max_sharp_corners", th.figure_max_sharp_corners}})
    probes.push_back({"sharp corners", name, double(g.sharp_corners), most + 0.5, 1, Probe::sharp_corners});
  probes.push_back({"turning runs", "curl_max_turning_runs", double(g.turning_runs), th.curl_max_turning_runs + 0.5,
                    2, Probe::turning_runs});
  return probes;
}

// The gesture with the probe's measure moved just past its threshold.
doodle_gesture crossed(doodle_gesture g, const Probe& probe) {
  double beyond = probe.limit + (probe.value > probe.limit ? -1 : 1) * std::max(1e-6, 1e-3 * probe.scale);
  switch (probe.field) {
    case Probe::height: g.height = g.apex_y = std::max(0.0, beyond); break;
    case Probe::length: g.length = std::max(0.0, beyond); break;
    case Probe::alpha: g.alpha = beyond; break;
    case Probe::clockwise:
      g.clockwise_measure = beyond;
      g.clockwise_loops = int(std::clamp(std::round(beyond), 0.0, double(g.loops)));
      break;
    case Probe::sharp_corners: g.sharp_corners = int(std::max(0.0, std::round(beyond))); break;
    case Probe::turning_runs: g.turning_runs = int(std::max(0.0, std::round(beyond))); break;
  }
  return g;
}

// The motions whose expressions match the whole word, in the order they are asked: by priority,
// then load order.
std::vector<const RegisteredMotion*> matching_motions(const MotionVocabulary& vocabulary, const std::string& word) {
  std::vector<const RegisteredMotion*> candidates;
  for (const auto& motion : vocabulary.motions)
    if (motion->identify && motion->regex.full_match(word)) candidates.push_back(motion.get());
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const RegisteredMotion* a, const RegisteredMotion* b) { return a->priority > b->priority; });
  return candidates;
}

// matching_motions remembered per word: a doodle repeats a few words ("ab", "h") hundreds of
// times, and matching every expression against each was a fifteenth of the recognition time.
// Bounded, so that a hostile sketch of ever new words costs no more than matching them.
class CandidateCache {
 public:
  const std::vector<const RegisteredMotion*>& for_word(const MotionVocabulary& vocabulary, const std::string& word) {
    auto found = by_word_.find(word);
    if (found != by_word_.end()) return found->second;
    if (by_word_.size() >= kMostWords) by_word_.clear();
    return by_word_.emplace(word, matching_motions(vocabulary, word)).first->second;
  }

 private:
  static constexpr size_t kMostWords = 512;
  std::unordered_map<std::string, std::vector<const RegisteredMotion*>> by_word_;
};

// identify_word with the plugins' threshold view already built (a recognizer builds it once:
// building it per word was a tenth of the whole recognition time).
Motion identify_with_view(const Word& word, const doodle_gesture& gesture_in, const MotionVocabulary& vocabulary,
                          const RecognitionThresholds& thresholds, const ThresholdView& view, WordTrace* trace,
                          CandidateCache* cache, bool with_confidence = true) {
  doodle_thresholds thresholds_c{sizeof(doodle_thresholds), &view, &ThresholdView::get};
  doodle_gesture gesture = gesture_in;
  // Set here, where every gesture is handed to the plugins, whoever measured it.
  gesture.struct_size = sizeof(doodle_gesture);
  // A backward gesture is the forward drawing mirrored (docs/vocabulary.md): expressions and
  // plugins see its word as if drawn forward, with the diagonals '/' (e) and '\' (f) swapped.
  std::string word_storage = word.symbols;
  if (gesture.direction < 0)
    for (char& c : word_storage) c = c == 'e' ? 'f' : c == 'f' ? 'e' : c;
  gesture.word = word_storage.c_str();

  CandidateCache uncached;  // identify_word alone: nothing to remember the word for
  const std::vector<const RegisteredMotion*>& candidates = (cache ? *cache : uncached).for_word(vocabulary, word_storage);

  Motion motion;
  motion.t0 = gesture.t0;
  motion.t1 = gesture.t1;
  motion.start = {gesture.start_x, 0};
  motion.end = {gesture.end_x, 0};
  motion.apex = {gesture.apex_x, gesture.apex_y};
  motion.t_apex = gesture.t_apex;
  motion.height = gesture.height;
  motion.first_token = word.first_token;
  motion.last_token = word.last_token;
  motion.feet_together = gesture.feet_together != 0;
  motion.direction = gesture.direction < 0 ? Direction::backward : Direction::forward;
  doodle_identification out{};
  const RegisteredMotion* chosen = first_accepting(candidates, gesture, thresholds_c, &out);
  if (chosen) {
    motion.type = chosen->name;
    motion.plugin = chosen->plugin;
    motion.program = chosen->program;
    motion.height = out.height;
    motion.rotations = out.rotations;
    motion.twists = out.twists;
    if (out.in_place) motion.direction = Direction::none;
  } else {
    motion.program = "unknown";
    motion.direction = Direction::none;
  }
  if (!with_confidence) return motion;  // a provisional reading: which motion, nothing more

  // Confidence and runner-up: the deciding threshold with the smallest margin. The reason's words
  // are written only for the trace, once the deciding thresholds are known.
  struct Decided {
    const Probe* probe;
    const char* type;
    double margin;
  };
  std::vector<Decided> decided;
  const Decided* closest = nullptr;
  const std::vector<Probe> probes = deciding_probes(gesture, thresholds);
  decided.reserve(probes.size());
  for (const Probe& probe : probes) {
    doodle_gesture other = crossed(gesture, probe);
    doodle_identification ignored{};
    const RegisteredMotion* reading = first_accepting(candidates, other, thresholds_c, &ignored);
    const char* type = reading ? reading->name.c_str() : "unknown";
    if (motion.type == type) continue;
    decided.push_back({&probe, type, std::abs(probe.value - probe.limit) / probe.scale});
  }
  for (const Decided& d : decided)
    if (!closest || d.margin < closest->margin) closest = &d;
  if (closest) motion.confidence = std::clamp(closest->margin, 0.0, 1.0);
  // Where every margin is clear, the runner-up is the nearest other motion rather than unknown.
  if (closest && closest->margin >= 1 && std::string_view(closest->type) == "unknown")
    for (const Decided& d : decided)
      if (std::string_view(d.type) != "unknown" && (std::string_view(closest->type) == "unknown" || d.margin < closest->margin))
        closest = &d;
  std::string runner_up = closest ? closest->type : "";
  motion.runner_up = runner_up;
  if (trace) {
    trace->word = word.symbols;
    trace->first_token = word.first_token;
    trace->last_token = word.last_token;
    trace->matched.clear();
    for (const RegisteredMotion* candidate : candidates) {
      trace->matched.push_back(candidate->name);
      if (candidate == chosen) break;
    }
    std::string features = format_reason(gesture, thresholds);
    // The comparisons that came close (or the closest, however far), with what they would give.
    std::string deciding;
    for (const Decided& d : decided) {
      if (d.margin >= 1 && &d != closest) continue;
      if (d.margin >= 1 && closest->margin < 1) continue;
      const Probe& probe = *d.probe;
      if (!deciding.empty()) deciding += ", ";
      deciding += std::string(probe.measure) + " " + format_number(probe.value) +
                  (probe.value > probe.limit ? " > " : " <= ") + probe.threshold + " " + format_number(probe.limit) +
                  " (else " + d.type + ")";
    }
    if (motion.type == "unknown") {
      // What was expected: the runner-up, else the first motion that said why it refused.
      const RegisteredMotion* nearest = nullptr;
      const char* refusal = nullptr;
      for (const RegisteredMotion* candidate : candidates) {
        doodle_identification asked = prefilled_identification(gesture);
        candidate->identify(candidate->user, &gesture, &thresholds_c, &asked);
        bool pick = runner_up.empty() ? (!nearest || (!refusal && asked.refusal)) : candidate->name == runner_up;
        if (pick) nearest = candidate, refusal = asked.refusal;
      }
      std::string expected;
      if (nearest) {
        expected = (nearest->summary.empty() ? nearest->name : nearest->summary + " (" + nearest->name + ")");
        if (refusal) expected += ", but " + std::string(refusal);
      }
      if (candidates.empty()) {
        // No expression matched: say what a gesture's tokens do that these do not.
        const double ground = thresholds.ground_tolerance;
        expected = gesture.end_y > ground     ? "a gesture that comes back down to the ground (it ends at y " +
                                                    format_number(gesture.end_y) + ")"
                   : gesture.start_y > ground ? "a gesture that takes off from the ground (it starts at y " +
                                                    format_number(gesture.start_y) + ")"
                                              : "a rise and a fall, a stroke along the ground, or an up-and-down in place";
      }
      trace->reason = (candidates.empty() ? "tokens " + word.symbols + " match no motion's expression"
                                          : "fits none of " + std::to_string(candidates.size()) + " motions") +
                      ": expected " + expected + "; found " + features;
    } else {
      trace->reason = deciding.empty() ? features : deciding + "; " + features;
    }
    trace->chosen = motion.type;
    trace->confidence = motion.confidence;
    trace->runner_up = runner_up;
    trace->deciding = closest ? closest->probe->threshold : "";
    trace->features = gesture;
    trace->previous_storage = gesture.previous ? gesture.previous : "";
    trace->features.word = nullptr;
    trace->features.previous = nullptr;
  }
  return motion;
}

// Each position of points[first..end) replaced by the mean of the points of [lo, hi) within
// `half_width` seconds either side.
void average_over(std::span<const TimedPoint> points, size_t first, size_t end, size_t lo, size_t hi, double half_width,
                  std::vector<Vec2>& out) {
  Vec2 sum{0, 0};
  // The points summed: [from, to), from the first within half_width before points[first] (found
  // by bisection: a walk from `lo`, the stroke's start, made every rest of a long stroke cost
  // the stroke's length).
  size_t from = static_cast<size_t>(
      std::lower_bound(points.begin() + static_cast<std::ptrdiff_t>(lo), points.begin() + static_cast<std::ptrdiff_t>(first),
                       points[first].t - half_width, [](const TimedPoint& p, double t) { return p.t < t; }) -
      points.begin());
  size_t to = from;
  for (size_t j = first; j < end; ++j) {
    while (to < hi && points[to].t <= points[j].t + half_width) sum += points[to++].position();
    while (points[from].t < points[j].t - half_width) sum -= points[from++].position();
    out[j - first] = sum / double(to - from);
  }
}

}  // namespace

Motion identify_word(const Word& word, const doodle_gesture& gesture, const MotionVocabulary& vocabulary,
                     const RecognitionThresholds& thresholds, WordTrace* trace) {
  return identify_with_view(word, gesture, vocabulary, thresholds, make_view(thresholds), trace, nullptr);
}

struct StreamingRecognizer::State {
  std::shared_ptr<const MotionVocabulary> vocabulary;
  RecognitionThresholds thresholds;
  StreamingTokenizer tokenizer;
  std::vector<size_t> stroke_starts;
  Recognition result;
  size_t next_token = 0;      // first final token not yet looked at
  size_t word_first = 0;      // first token of the open word
  bool word_open = false;
  bool feet_together = true;
  std::string previous;
  // The rest after the last committed word: which token it follows.
  bool resting = false;
  size_t rest_token = 0;
  bool finished = false;
  // word_ends_after is judged once per token, when it becomes final (with the points then known).
  size_t judged_token = SIZE_MAX;
  bool judged_ends = false;

  ThresholdView view;  // what plugins read thresholds from, built once
  CandidateCache candidate_cache;

  // The live reading of the open word, taken when the pen comes down to the ground (where a
  // gesture ends) from the final tokens and the provisional tail: the tokenizer's look-ahead
  // keeps a word's last token open for a few tenths of a second after the pen got there. When
  // the word is final and still reads the same, it counts as committed from then (the editor
  // has been playing it since): committed_at is the time since which the reading held.
  struct Reading {
    Motion motion;    // t0 and t1 are where the live reading put the word
    double shown_at;  // since when it has read so
  };
  std::vector<Reading> readings;  // the words after the last committed one, in order
  size_t live_version = 0;        // bumped when the committed motions or the readings change
  bool pen_on_ground = true;
  int provisional_attempts = 0;  // left for this visit to the ground
  int points_on_ground = 0;      // of this visit, before its bottom
  double lowest_on_ground = 0;
  // The bottom of a visit: below this fraction of ground_tolerance, rising again by the
  // tokenizer's vertical_hysteresis, or this many points after entering the band.
  static constexpr double kBottomFraction = 0.4;
  static constexpr int kMostPointsBeforeTheBottom = 6;
  double ground_entered_at = 0;
  double visit_min_x = 0, visit_max_x = 0;  // how far along x this visit to the ground went
  size_t rest_anchor = 0;     // the point the pen has stayed near since (a rest on the ground)
  bool rest_read = false;     // ... and whether this rest was read
  double reading_credit = 0;  // tail points the live readings may still tokenize
  static constexpr double kReadingCreditPerPoint = 8;
  static constexpr double kGroundStrokeSeconds = 0.2;  // a visit this long may be a shuffle
  // The smallest move seen between two points: a mouse on a zoomed-out canvas moves by whole
  // pixels of several millimetres, and a held pen jitters by one.
  double input_quantum = std::numeric_limits<double>::infinity();
  std::optional<TimedPoint> previous_input;  // the last point given (the tokenizer may hold it back)

  State(std::shared_ptr<const MotionVocabulary> v, const RecognitionThresholds& th)
      : vocabulary(std::move(v)), thresholds(th), tokenizer(th.tokenizer), view(make_view(th)) {}

  double now() const {
    const auto& points = tokenizer.points();
    return points.empty() ? 0 : points.back().t;
  }

  // How long the pen was really held after `token`, for stand_pause: the rest (the pen within
  // pause_radius of the token's end, or lifted) without the slow end of the stroke before it and
  // the slow start of the next one. A point is held when the pen moves less than hold_radius
  // within hold_window after it (at the start) or before it (at the end); a lift is all rest.
  double held_after(const Token& token, double rest, double* held_from = nullptr) const {
    const auto& points = tokenizer.points();
    // The rest's points: from the token's end to the last point within `rest` (or the lift).
    auto past = std::upper_bound(points.begin() + static_cast<std::ptrdiff_t>(token.last), points.end(),
                                 token.t1 + rest + 1e-9, [](double t, const TimedPoint& p) { return t < p.t; });
    size_t end = static_cast<size_t>(past - points.begin());
    bool lifted = false;
    auto lift = std::upper_bound(stroke_starts.begin(), stroke_starts.end(), token.last);
    if (lift != stroke_starts.end() && *lift <= end && *lift < points.size()) {
      end = *lift;
      lifted = true;
    }
    const double window = thresholds.hold_window;
    const double hold = std::max(thresholds.hold_radius, 2 * (std::isfinite(input_quantum) ? input_quantum : 0.0));
    const double r2 = hold * hold;
    std::vector<Vec2> at(end - token.last);
    for (size_t j = token.last; j < end; ++j) at[j - token.last] = points[j].position();
    auto moved2 = [&](size_t a, size_t b) {
      Vec2 d = at[a - token.last] - at[b - token.last];
      return d.x * d.x + d.y * d.y;
    };
    // A shaky hand's tremor moves a held pen by a centimetre within hold_window, and most of a
    // rest is holding: where the median move exceeds the hold radius, the pen is followed by its
    // position averaged over tremor_window, in which tremor cancels out while the slow end of a
    // stroke still moves on. The median is over the rest's time, not its points: a mouse sends
    // nothing while held, so a rest of a second may be one point between the moving ones.
    std::vector<std::pair<double, double>> moves;  // (move within hold_window, seconds it stands for)
    double seconds = 0;
    for (size_t j = token.last, k = token.last; j < end; ++j) {
      k = std::max(k, j);
      while (k + 1 < end && points[k].t < points[j].t + window) ++k;
      double lasts = j + 1 < points.size() ? points[j + 1].t - points[j].t : 0.0;
      moves.emplace_back(moved2(k, j), lasts);
      seconds += lasts;
    }
    if (!moves.empty()) {
      std::sort(moves.begin(), moves.end());
      double median = moves[moves.size() / 2].first, so_far = 0;  // by points, if no time passed
      if (seconds > 0)
        for (const auto& [move, lasts] : moves)
          if ((so_far += lasts) >= 0.5 * seconds) {
            median = move;
            break;
          }
      // Averaged over the stroke, not only the rest: the slow end of the stroke before moves on.
      size_t stroke_first = *std::prev(std::upper_bound(stroke_starts.begin(), stroke_starts.end(), token.last));
      if (median > r2)
        average_over(points, token.last, end, stroke_first, lifted ? end : points.size(), 0.5 * thresholds.tremor_window, at);
    }
    size_t first = end;
    for (size_t j = token.last, k = token.last; j < end; ++j) {
      k = std::max(k, j);
      while (k + 1 < end && points[k].t < points[j].t + window) ++k;
      if (moved2(k, j) <= r2) {
        first = j;
        break;
      }
    }
    if (first == end) {
      if (held_from) *held_from = points[end - 1].t;
      return lifted ? points[end].t - points[end - 1].t : 0.0;
    }
    if (held_from) *held_from = points[first].t;
    double until;
    if (end == points.size()) until = now();
    else if (lifted) until = points[end].t;
    else {
      size_t last = first;
      for (size_t j = end - 1, k = end - 1; j > first; --j) {
        k = std::min(k, j);
        while (k > first && points[k].t > points[j].t - window) --k;
        if (moved2(j, k) <= r2) {
          last = j;
          break;
        }
      }
      until = points[last].t;
    }
    return std::max(0.0, until - points[first].t);
  }

  // Seconds the pen has rested (or been lifted) after the token, judged from the points that
  // followed it; `still` says whether it is resting yet. Asked again after every point while
  // the pen rests, so the scan for the point that moves away resumes where it stopped.
  struct RestScan {
    size_t token_last = SIZE_MAX;  // the token it is for (its last point)
    size_t next = 0;               // first point not yet looked at
  };
  mutable RestScan rest_scan;

  // Per-word caches of the words looked at lately, by their first point, the oldest replaced:
  // the open word is measured and judged at each live reading and at its commit, and a reading
  // looks at the words after it too. Four: with two, the words a reading looks at pushed out
  // the scans of one still to be judged or committed, which were then redone (a fifth of the
  // end scans on a mouse doodle); more cost their look-up.
  template <class Cache>
  struct RecentWords {
    std::array<Cache, 4> caches;
    size_t next = 0;
    Cache* for_word(size_t first_point) {
      for (Cache& cache : caches)
        if (cache.first == first_point) return &cache;
      Cache* taken = &caches[next];
      next = (next + 1) % caches.size();
      taken->reset();
      return taken;
    }
  };
  RecentWords<WordPathCache> path_caches;  // divider walks (measure_word)
  RecentWords<WordEndCache> end_caches;    // scans for where words end (word_ends_after)
  WordPathCache* path_cache_for(size_t first_point) { return path_caches.for_word(first_point); }
  WordEndCache* end_cache_for(size_t first_point) { return end_caches.for_word(first_point); }

  double rest_after(const Token& token, bool* still) const {
    const auto& points = tokenizer.points();
    if (rest_scan.token_last != token.last) rest_scan = {token.last, token.last + 1};
    Vec2 anchor = points[token.last].position();
    double radius = std::max(thresholds.tokenizer.pause_radius, 1e-6), r2 = radius * radius;
    auto lift = std::upper_bound(stroke_starts.begin(), stroke_starts.end(), token.last);
    size_t lift_at = lift == stroke_starts.end() ? SIZE_MAX : *lift;
    for (size_t& i = rest_scan.next; i < points.size(); ++i) {
      bool lifted = i == lift_at;
      Vec2 d = points[i].position() - anchor;
      if (lifted || d.x * d.x + d.y * d.y > r2) {
        if (still) *still = false;
        double gap_end = lifted ? points[i].t : points[i - 1].t;
        return std::max(token.pause_after, gap_end - token.t1);
      }
    }
    if (still) *still = true;
    return std::max(token.pause_after, now() - token.t1);
  }

  void commit(Motion motion, WordTrace trace, double committed_at) {
    // Readings of this word and of anything before it are spent: those starting before its
    // middle (the next word's reading starts about where this one ends).
    const double middle = 0.5 * (motion.t0 + motion.t1);
    if (std::erase_if(readings, [&](const Reading& r) { return r.motion.t0 < middle; })) ++live_version;
    previous = motion.type;
    if (motion.type != "unknown") feet_together = feet_together_after(motion.type);
    result.motions.push_back(std::move(motion));
    result.traces.push_back(std::move(trace));
    result.commit_times.push_back(committed_at);
    ++live_version;
  }

  // The paper: a jump arc is a standing jump when the feet are together, a leap after a step.
  bool feet_together_after(const std::string& type) const {
    const auto& apart = vocabulary->feet_apart_after;
    return std::find(apart.begin(), apart.end(), type) == apart.end();
  }

  // A reading is of the word starting at t0 when it starts within provisional_end_tolerance of
  // it, and reads as `motion` when it is also of the same type and direction.
  bool of_word_at(const Reading& r, double t0) const {
    return std::abs(r.motion.t0 - t0) <= thresholds.provisional_end_tolerance;
  }
  bool reads_as(const Reading& r, const Motion& motion) const {
    return of_word_at(r, motion.t0) && r.motion.type == motion.type && r.motion.direction == motion.direction;
  }

  // When the live reading of the same word already showed this motion, ending within
  // provisional_end_tolerance of it too: since when; else now.
  double commit_time_of(const Motion& motion) {
    double at = now();
    for (const Reading& r : readings)
      if (reads_as(r, motion) && std::abs(r.motion.t1 - motion.t1) <= thresholds.provisional_end_tolerance)
        at = std::min(at, std::max(r.shown_at, motion.t1));
    return at;
  }

  void commit_word(size_t last, double pause_after) {
    const auto& tokens = tokenizer.final_tokens();
    Word word;
    word.first_token = word_first;
    word.last_token = last;
    for (size_t i = word_first; i <= last; ++i) word.symbols.push_back(tokens[i].symbol);
    word.pause_after = pause_after;
    doodle_gesture gesture =
        measure_word_cached(word, tokens, tokenizer.points(), thresholds, path_cache_for(tokens[word_first].first),
                            end_cache_for(tokens[word_first].first));
    gesture.feet_together = feet_together ? 1 : 0;
    gesture.previous = previous.c_str();
    WordTrace trace;
    Motion motion = identify_with_view(word, gesture, *vocabulary, thresholds, view, &trace, &candidate_cache);
    word_open = false;
    if (is_tick(motion, word, tokens)) return;
    double at = commit_time_of(motion);
    commit(std::move(motion), std::move(trace), at);
  }

  // A lone short token that fits nothing, or only a shuffle (the ground stroke a hook at pen-down
  // or pen-up makes: 0.5 to 2 cm in corpus C), is a tick of the pen, not a gesture: it is left out
  // rather than reported.
  bool is_tick(const Motion& motion, const Word& word, std::span<const Token> tokens) const {
    return (motion.type == "unknown" || motion.type == "shuffle") && word.first_token == word.last_token &&
           tokens[word.last_token].arc_length < thresholds.min_gesture_length;
  }

  // A stand is known once the pen has been held for stand_pause (and the word before it is):
  // that is its commit time, however long the rest then goes on.
  void commit_stand(double t0, double t1, Vec2 position, double held, double held_from) {
    Motion stand;
    stand.type = "stand";
    stand.plugin = "builtin";
    stand.program = "stand";
    stand.t0 = t0;
    stand.t1 = t1;
    stand.t_apex = t0;
    stand.start = stand.end = {position.x, 0};
    stand.apex = position;
    WordTrace trace;
    trace.chosen = "stand";
    std::ostringstream reason;
    reason.precision(3);
    reason << "the pen was held " << held << " s > stand_pause " << thresholds.stand_pause << " s (rested "
           << (t1 - t0) << " s)";
    trace.reason = reason.str();
    // The margin past stand_pause: a rest only just long enough nearly was no stand at all.
    stand.confidence = trace.confidence =
        std::clamp((held - thresholds.stand_pause) / (0.5 * thresholds.stand_pause), 0.0, 1.0);
    trace.deciding = "stand_pause";
    size_t count = tokenizer.final_tokens().size();
    stand.first_token = stand.last_token = count ? count - 1 : 0;
    double known = std::max(held_from + thresholds.stand_pause, result.commit_times.empty() ? 0.0 : result.commit_times.back());
    commit(std::move(stand), std::move(trace), std::min(known, now()));
  }

  // Every token of first..last stays along the ground (stays_along_ground), asked for a word's
  // first token and each later one in turn: the run is scanned once, not once per token.
  struct GroundRun {
    size_t first = SIZE_MAX;  // the word's first token
    size_t scanned = 0;       // tokens first..scanned-1 are looked at
    size_t breaks = SIZE_MAX; // the first of them that leaves the ground, if any
    bool along(const std::vector<Token>& tokens, size_t word_first, size_t last, const RecognitionThresholds& th) {
      if (first != word_first) *this = GroundRun{word_first, word_first, SIZE_MAX};
      for (; scanned <= last && breaks == SIZE_MAX; ++scanned)
        if (!stays_along_ground(tokens[scanned], th)) breaks = scanned;
      return breaks > last;
    }
  };
  GroundRun word_run;
  bool along_ground_in(const std::vector<Token>& tokens, size_t first, size_t last) const {
    for (size_t k = first; k <= last; ++k)
      if (!stays_along_ground(tokens[k], thresholds)) return false;
    return true;
  }

  // Looks at final tokens not yet consumed; commits words whose end is certain.
  void advance() {
    const auto& tokens = tokenizer.final_tokens();
    const auto& points = tokenizer.points();
    while (next_token < tokens.size()) {
      size_t i = next_token;
      if (resting) close_rest();
      if (!word_open) {
        word_first = i;
        word_open = true;
      }
      bool still = false;
      double rest = rest_after(tokens[i], &still);
      bool has_next = i + 1 < tokens.size();
      bool on_ground = tokens[i].end.y <= thresholds.ground_tolerance;
      if (judged_token != i) {
        judged_token = i;
        judged_ends =
            word_ends_after_cached(tokens, i, word_first, points, thresholds, end_cache_for(tokens[word_first].first));
      }
      bool ends = judged_ends || (on_ground && rest >= thresholds.word_pause);
      // A stroke along the ground goes on while the next token stays on the ground too: the
      // tokenizer may cut one shuffle in two (where it sinks or levels off), and a shuffle is
      // ended by a pause, a lift or the next gesture, not by its own pieces.
      if (ends && !tokens[i].pen_up_after && rest < thresholds.word_pause &&
          word_run.along(tokens, word_first, i, thresholds)) {
        if (!has_next && !finished) return;  // wait for the next token
        if (has_next && along_ground_in(tokens, i + 1, i + 1)) {
          ++next_token;
          continue;
        }
      }
      if (!ends && !has_next && !finished && still) return;  // a pause may still grow: wait
      if (!ends && has_next) {
        ++next_token;
        continue;
      }
      if (!ends && !finished && !has_next) return;
      commit_word(i, rest);
      ++next_token;
      resting = true;
      rest_token = i;
    }
    if (finished && resting) close_rest();
  }

  // Reads the open word from the final tokens and the tail tokenized as if the sketch ended now;
  // true when the word ends within them (and the reading is kept, the earliest of the same).
  bool read_provisionally() {
    const auto& final_tokens = tokenizer.final_tokens();
    const auto& points = tokenizer.points();
    size_t start = word_open ? word_first : next_token;
    // The tail: the points after the last final token, which the tokenizer decides as if the
    // sketch ended now (at the cost of its undecided part).
    size_t tail_from = final_tokens.empty() ? 0 : final_tokens.back().last;
    if (!final_tokens.empty() && final_tokens.back().pen_up_after) {
      auto next = std::upper_bound(stroke_starts.begin(), stroke_starts.end(), tail_from);
      if (next == stroke_starts.end()) return false;
      tail_from = *next;
    }
    if (points.size() < tail_from + 2 || double(points.size() - tail_from) > thresholds.provisional_max_points) return false;
    // Readings cost their tail's length; they may spend at most kReadingCreditPerPoint per point
    // drawn, so a pen that zigzags across the ground band at every point stays linear.
    // (A reading also measures the open word, so its cost is counted from the word's start.)
    size_t word_from = std::min(tail_from, start < final_tokens.size() ? final_tokens[start].first : tail_from);
    if (reading_credit < double(points.size() - word_from)) return false;
    reading_credit -= double(points.size() - word_from);
    std::vector<Token> word_tokens(final_tokens.begin() + static_cast<std::ptrdiff_t>(std::min(start, final_tokens.size())),
                                   final_tokens.end());
    for (Token& t : tokenizer.provisional_tokens()) word_tokens.push_back(std::move(t));
    if (word_tokens.empty()) return false;
    // Where each word ends, as advance() decides, on these tokens (the last one is the pen now);
    // each is identified as commit_word() would, the feet following from the one before.
    bool together = feet_together;
    std::string before = previous;
    bool any = false;
    size_t first = 0;
    GroundRun run;  // along_ground_in(word_tokens, first, i), kept as i moves on
    for (size_t i = 0; i < word_tokens.size(); ++i) {
      if (!word_ends_after_cached(word_tokens, i, first, points, thresholds, end_cache_for(word_tokens[first].first)))
        continue;
      // A stroke along the ground goes on while the next one does, and the last one may yet go
      // on, unless the pen has come to rest at its end (a shuffle ended by a pause is read as
      // the pause begins, not once it is word_pause long).
      bool last = i + 1 == word_tokens.size();
      bool resting = last && word_tokens[i].pause_after >= thresholds.tokenizer.pause_min_time;
      if (run.along(word_tokens, first, i, thresholds) &&
          ((last && !resting) || (!last && along_ground_in(word_tokens, i + 1, i + 1))))
        continue;
      // A word read before keeps its reading (only its end moves on): the one the pen is ending
      // now is the news, and identifying is most of a reading's cost.
      bool newest = i + 1 == word_tokens.size();
      double t0 = points[word_tokens[first].first].t;
      auto known = std::find_if(readings.begin(), readings.end(), [&](const Reading& r) { return of_word_at(r, t0); });
      if (!newest && known != readings.end()) {
        together = feet_together_after(known->motion.type);
        before = known->motion.type;
        first = i + 1;
        continue;
      }
      Word word;
      word.first_token = first;
      word.last_token = i;
      for (size_t k = first; k <= i; ++k) word.symbols.push_back(word_tokens[k].symbol);
      doodle_gesture gesture =
          measure_word_cached(word, word_tokens, points, thresholds, path_cache_for(word_tokens[first].first),
                              end_cache_for(word_tokens[first].first));
      gesture.feet_together = together ? 1 : 0;
      gesture.previous = before.c_str();
      Motion motion = identify_with_view(word, gesture, *vocabulary, thresholds, view, nullptr, &candidate_cache, false);
      first = i + 1;
      if (motion.type == "unknown" || is_tick(motion, word, word_tokens)) continue;
      together = feet_together_after(motion.type);
      before = motion.type;
      any = true;
      auto same = std::find_if(readings.begin(), readings.end(), [&](const Reading& r) { return reads_as(r, motion); });
      if (same != readings.end()) {
        same->motion.t1 = motion.t1;  // the same reading, ending where the pen is now
        continue;
      }
      std::erase_if(readings, [&](const Reading& r) { return of_word_at(r, motion.t0); });
      readings.push_back({std::move(motion), now()});
      std::sort(readings.begin(), readings.end(), [](const Reading& a, const Reading& b) { return a.motion.t0 < b.motion.t0; });
      ++live_version;
    }
    return any;
  }

  // After each point: a live reading at the bottom of each visit to the ground, and as the pen
  // leaves a long one.
  void after_point() {
    if (finished || tokenizer.points().empty()) return;
    reading_credit = std::min(reading_credit + kReadingCreditPerPoint, 4 * thresholds.provisional_max_points);
    // Words end where the pen comes down to the ground: the word is read once the pen is at the
    // bottom of that visit (low, or rising again), where the final word will end; read at the
    // band's edge its end came early, and the apex ratio with it. A stroke along the ground (a
    // shuffle, a slide) ends where the pen leaves it: a visit long enough for one is read again
    // as the pen lifts off (steps touch down only briefly, and reading at every lift-off would
    // cost a third of the recognition time).
    const double y = tokenizer.points().back().y;
    bool on_ground = y <= thresholds.ground_tolerance;
    const double x = tokenizer.points().back().x;
    if (on_ground && !pen_on_ground) {
      provisional_attempts = int(thresholds.provisional_attempts);
      points_on_ground = 0;
      lowest_on_ground = y;
      ground_entered_at = now();
      visit_min_x = visit_max_x = x;
    }
    if (on_ground) {
      visit_min_x = std::min(visit_min_x, x);
      visit_max_x = std::max(visit_max_x, x);
    }
    // Read once, at once: off the ground is past the bottom, and a later point would show the
    // stroke along the ground no differently. A visit that stayed within min_gesture_length in x
    // (a landing held, then a take-off) holds no stroke along the ground: not read.
    if (!on_ground && pen_on_ground && now() - ground_entered_at >= kGroundStrokeSeconds &&
        visit_max_x - visit_min_x >= thresholds.min_gesture_length)
      provisional_attempts = std::min(1, int(thresholds.provisional_attempts));
    pen_on_ground = on_ground;
    // The pen coming to rest on the ground (still within pause_radius for pause_min_time) may
    // end a stroke along it: read once per rest.
    const auto& points = tokenizer.points();
    const double radius = thresholds.tokenizer.pause_radius;
    Vec2 moved = points.back().position() - points[rest_anchor].position();  // rest_anchor < size: points only grow
    if (glm::dot(moved, moved) > radius * radius) {
      rest_anchor = points.size() - 1;
      rest_read = false;
    } else if (on_ground && !rest_read && now() - points[rest_anchor].t >= thresholds.tokenizer.pause_min_time) {
      rest_read = true;
      read_provisionally();
    }
    if (provisional_attempts <= 0) return;
    lowest_on_ground = std::min(lowest_on_ground, y);
    bool at_bottom = y <= kBottomFraction * thresholds.ground_tolerance ||
                     y > lowest_on_ground + thresholds.tokenizer.vertical_hysteresis || !on_ground ||
                     ++points_on_ground > kMostPointsBeforeTheBottom;
    if (!at_bottom) return;
    --provisional_attempts;
    if (read_provisionally()) provisional_attempts = 0;
  }

  // The pen moved on (or the sketch ended): a long enough rest after the last word is a stand.
  void close_rest() {
    const Token& token = tokenizer.final_tokens()[rest_token];
    double rest = rest_after(token, nullptr);
    double held_from = token.t1;
    double held = held_after(token, rest, &held_from);
    if (held >= thresholds.stand_pause) commit_stand(token.t1, token.t1 + rest, token.end, held, held_from);
    resting = false;
  }
};

StreamingRecognizer::StreamingRecognizer(std::shared_ptr<const MotionVocabulary> vocabulary,
                                         const RecognitionThresholds& thresholds)
    : state_(std::make_shared<State>(std::move(vocabulary), thresholds)) {}

void StreamingRecognizer::reserve(size_t points) { state_->tokenizer.reserve(points); }

void StreamingRecognizer::add_point(const TimedPoint& point, bool pen_down) {
  State& s = *state_;
  if (s.finished) return;
  const auto& points = s.tokenizer.points();
  if (s.previous_input && !pen_down) {
    double step = std::max(std::abs(point.x - s.previous_input->x), std::abs(point.y - s.previous_input->y));
    if (step > 0 && std::isfinite(step)) s.input_quantum = std::min(s.input_quantum, step);
  }
  bool starts_stroke = pen_down || !s.previous_input;
  s.previous_input = point;
  const size_t known = points.size();
  s.tokenizer.add_point(point, pen_down);
  // The tokenizer may hold a point back (after a gap) and take it first: a new stroke's first
  // point is the last one taken.
  if (starts_stroke) s.stroke_starts.push_back(points.size() - 1);
  s.advance();
  if (points.size() > known) s.after_point();  // nothing new while the tokenizer holds the point back
}

void StreamingRecognizer::finish() {
  State& s = *state_;
  if (s.finished) return;
  s.tokenizer.finish();
  s.finished = true;
  s.advance();
  // Reported with indices into the points as given (the tokenizer may hold a resting mouse).
  s.result.tokens.clear();
  for (const Token& token : s.tokenizer.final_tokens()) s.result.tokens.push_back(s.tokenizer.in_input_indices(token));
}

const Recognition& StreamingRecognizer::result() const { return state_->result; }

std::vector<Motion> StreamingRecognizer::provisional_motions() const {
  std::vector<Motion> out;
  for (const auto& reading : state_->readings) out.push_back(reading.motion);
  return out;
}

std::vector<double> StreamingRecognizer::provisional_times() const {
  std::vector<double> out;
  for (const auto& reading : state_->readings) out.push_back(reading.shown_at);
  return out;
}

size_t StreamingRecognizer::live_version() const { return state_->live_version; }
size_t StreamingRecognizer::committed_count() const { return state_->result.motions.size(); }

Recognition recognize(const MotionPoints& motion, const MotionVocabulary& vocabulary,
                      const RecognitionThresholds& thresholds) {
  // Non-owning view of the vocabulary for the streaming state.
  std::shared_ptr<const MotionVocabulary> view(&vocabulary, [](const MotionVocabulary*) {});
  StreamingRecognizer recognizer(view, thresholds);
  recognizer.reserve(motion.points.size());
  auto next_start = motion.stroke_starts.begin();  // sorted: walked along, not searched per point
  for (size_t i = 0; i < motion.points.size(); ++i) {
    while (next_start != motion.stroke_starts.end() && *next_start < i) ++next_start;
    bool pen_down = next_start != motion.stroke_starts.end() && *next_start == i;
    recognizer.add_point(motion.points[i], i > 0 && pen_down);
  }
  recognizer.finish();
  return recognizer.result();
}

namespace {

// Writes an object's own fields, in sorted order, with the extra fields merged in where their keys
// sort; an extra with one of the object's own keys is left out.
class SortedFields {
 public:
  SortedFields(JsonWriter& out, const nlohmann::json::object_t* extras) : out_(out), extras_(extras) {
    if (extras_) next_ = extras_->begin();
  }
  // The key of a value the caller writes.
  void key(std::string_view key) {
    extras_before(key);
    out_.key(key);
  }
  template <class Value>
  void field(std::string_view key, const Value& value) {
    extras_before(key);
    out_.field(key, value);
  }
  void point(std::string_view key, Vec2 point) {
    this->key(key);
    out_.begin_array();
    out_.value(double(point.x));
    out_.value(double(point.y));
    out_.end_array();
  }
  void strings(std::string_view key, const std::vector<std::string>& values) {
    this->key(key);
    out_.begin_array();
    for (const std::string& value : values) out_.value(value);
    out_.end_array();
  }
  // The extras whose keys sort after all of the object's own.
  void rest() {
    for (; extras_ && next_ != extras_->end(); ++next_) out_.field(next_->first, next_->second);
  }

 private:
  void extras_before(std::string_view key) {
    for (; extras_ && next_ != extras_->end() && next_->first <= key; ++next_)
      if (next_->first != key) out_.field(next_->first, next_->second);
  }
  JsonWriter& out_;
  const nlohmann::json::object_t* extras_;
  nlohmann::json::object_t::const_iterator next_;
};

void write_motion(JsonWriter& out, const Recognition& recognition, size_t i, const nlohmann::json::object_t* extras) {
  const Motion& m = recognition.motions[i];
  const WordTrace* trace = i < recognition.traces.size() ? &recognition.traces[i] : nullptr;
  SortedFields fields(out, extras);
  out.begin_object();
  if (i < recognition.commit_times.size()) fields.field("committed_at", recognition.commit_times[i]);
  fields.field("confidence", m.confidence);
  if (m.direction != Direction::none) fields.field("direction", to_string(m.direction));
  fields.point("end", m.end);
  fields.field("height", m.height);
  if (trace) fields.strings("matched", trace->matched);
  fields.field("plugin", m.plugin);
  if (trace) fields.field("reason", trace->reason);
  if (m.rotations > 0) fields.field("rotations", m.rotations);
  if (m.runner_up.empty()) fields.field("runner_up", nullptr);
  else fields.field("runner_up", m.runner_up);
  fields.point("start", m.start);
  fields.field("t0", m.t0);
  fields.field("t1", m.t1);
  if (m.twists > 0) fields.field("twists", m.twists);
  fields.field("type", m.type);
  if (trace && !trace->word.empty()) fields.field("word", trace->word);
  fields.rest();
  out.end_object();
}

}  // namespace

std::string recognition_json_text(const Recognition& recognition, const std::string& vocabulary_name,
                                  const RecognitionJsonExtras& extras) {
  std::string text;
  // About what the document's dump takes: 1 KB a motion with its reason, 90 bytes a token.
  text.reserve(1024 * recognition.motions.size() + 96 * recognition.tokens.size() + 256);
  JsonWriter out(text);
  SortedFields top(out, &extras.top);
  out.begin_object();
  top.key("motions");
  out.begin_array();
  for (size_t i = 0; i < recognition.motions.size(); ++i)
    write_motion(out, recognition, i, i < extras.motions.size() ? &extras.motions[i] : nullptr);
  out.end_array();
  top.key("tokens");
  out.begin_array();
  for (const Token& t : recognition.tokens) {
    out.begin_object();
    out.field("first", t.first);
    out.field("last", t.last);
    out.field("t0", t.t0);
    out.field("t1", t.t1);
    out.field("token", std::string_view(&t.symbol, 1));
    out.end_object();
  }
  out.end_array();
  top.field("vocabulary", vocabulary_name);
  top.rest();
  out.end_object();
  text += '\n';
  return text;
}

}  // namespace doodle
