// What measuring a word keeps between calls: a word is measured again and again as it grows
// (each live reading, then its commit), and the costly passes over its points are prefix-stable.
// Internal to the recognition stage.
#pragma once
#include <doodle/recognizer.hpp>

#include <cstddef>
#include <map>
#include <utility>
#include <span>
#include <vector>

namespace doodle {

// The divider walk of a word's points from one start, extended as points arrive, and the state
// of the structure pass over it, kept a little behind the walk's end: a later measure of the same
// word (up to a point at most kStructureSlack divider steps earlier, or any later one) goes on
// from there instead of starting over, and gives the same numbers to the bit.
// Valid only while the points it was given are appended to, never changed: the streaming
// recognizer's points.
class WordPathCache {
 public:
  // The state of the structure pass (measure_structure in words.cpp) after its first steps.
  struct Scan {
    size_t corner_next = 0;  // next divider point of the corner pass
    bool in_corner = false;
    size_t sharpest = 0;
    size_t corner_end = 0;  // the last point of the latest sharp corner (0: none yet)
    int sharp_corners = 0;
    double top_corner = 0;
    size_t tangent_next = 1;  // next divider point of the tangent pass
    Vec2 before{0, 0};
    double tangent = 0, extreme = 0, low = 0, high = 0, turning = 0;
    int direction = 0, turning_runs = 0;
    bool started = false;
  };
  static constexpr size_t kStructureSlack = 48;

  size_t first = SIZE_MAX;  // the word's first point
  size_t walked = 0;        // the last point the walk has taken in
  double spacing = 0;
  Vec2 at{0, 0};                   // where the dividers stand
  std::vector<Vec2> path;          // the divider points so far
  std::vector<size_t> path_after;  // path.size() once points[first + j] was taken in
  std::vector<double> cosine;      // the structure pass's turn cosines, as far as the path allows
  Scan scan;                       // the structure pass's state, kStructureSlack behind
  Scan scan_at_stable;             // ... and at the last measure's end of prefix-stable steps

  // Empty, as a new cache, but keeping the vectors' storage: each word starts one afresh, and
  // regrowing them was a tenth of measuring a word.
  void reset() {
    std::vector<Vec2> kept_path = std::move(path);
    std::vector<size_t> kept_after = std::move(path_after);
    std::vector<double> kept_cosine = std::move(cosine);
    *this = WordPathCache{};
    kept_path.clear(), kept_after.clear(), kept_cosine.clear();
    path = std::move(kept_path), path_after = std::move(kept_after), cosine = std::move(kept_cosine);
  }
};

// The loop scan of a word's points (words.cpp, scan_loops) after some point: each run in which
// the pen travels back against the word's direction.
struct LoopScanState {
  double x0 = 0, furthest = 0, run_max = 0, run_min = 0;
  size_t run_max_at = 0;
  bool backward = false, counted = false;
  int loops = 0;
  bool inside = false;
  size_t loop_start = 0;
};

// What judging a word's end keeps between its tokens (word_ends_after asks at every token, and
// each live reading asks again for all of the open word's): the scans from the word's first
// point, at each point they were asked up to (the farthest travel, the apex, the loop scan
// either way), so that a word of n points costs n, not n per token. Same validity as
// WordPathCache: the points are only appended to.
class WordEndCache {
 public:
  struct Prefix {
    size_t at = 0;          // the last point scanned
    double farthest = 0;    // farthest travel in x from the first point, signed
    size_t top = 0;         // the first highest point
    LoopScanState forward;  // the loop scan for a word travelling +x, and -x
    LoopScanState backward;
  };
  size_t first = SIZE_MAX;
  std::vector<Prefix> prefixes;  // by `at`, increasing
  // Crossing tests (crosses_back) this word may still spend, and the answers given, by the
  // loop's start and the span's end: a ground tangle inside a loop asks at every token.
  double crossing_budget = 0;
  std::map<std::pair<size_t, size_t>, bool> crossings;

  // Empty, as a new cache, keeping the prefixes' storage (as WordPathCache::reset).
  void reset() {
    std::vector<Prefix> kept = std::move(prefixes);
    *this = WordEndCache{};
    kept.clear();
    prefixes = std::move(kept);
  }
};

// word_ends_after with its scans kept in `cache` (null: computed afresh).
bool word_ends_after_cached(std::span<const Token> tokens, size_t index, size_t word_first,
                            std::span<const TimedPoint> points, const RecognitionThresholds& thresholds,
                            WordEndCache* cache);

// measure_word with the costly passes kept in `cache` and the scans from the word's start shared
// with word_ends_after_cached in `ends` (either null: computed afresh).
doodle_gesture measure_word_cached(const Word& word, std::span<const Token> tokens, std::span<const TimedPoint> points,
                                   const RecognitionThresholds& thresholds, WordPathCache* cache, WordEndCache* ends);

}  // namespace doodle
