// Parsing stage 1 and 2: where a word of tokens ends (ground contact, low dip, pause, pen lift)
// and what identification needs to know about it (apex, alpha, loops and their turning, dips).
#include <doodle/recognizer.hpp>

#include "word_path.hpp"

#include <algorithm>
#include <cmath>

namespace doodle {
namespace {

// +1 when the word travels towards +x, -1 towards -x: the sign at the farthest x reached so far
// (so a loop that curls back does not flip it).
int travel_direction(double farthest) { return farthest < 0 ? -1 : 1; }

// Loops so far: each run in which the pen travels back (against the word's direction) by more
// than `min_backtrack`, heading back while it does so (the backtrack is at least `heading_back`
// of the chord from the farthest point: a curl, not a stroke retraced up and down with some
// drift), is one loop (a figure of eight has two). `inside` when the span ends before the pen has
// passed its farthest point again since the last loop; `loop_start` is where the last loop's
// backward run began (its farthest point). One step per point, so that a word's scan can be kept
// and extended (WordEndCache).
LoopScanState start_loop_scan(std::span<const TimedPoint> points, size_t first) {
  LoopScanState scan;
  scan.x0 = points[first].x;
  scan.run_max_at = first;
  return scan;
}

void loop_step(LoopScanState& s, std::span<const TimedPoint> points, size_t i, int direction, double min_backtrack,
               double heading_back) {
  double u = direction * (points[i].x - s.x0);
  if (!s.backward) {
    if (u >= s.run_max) s.run_max = u, s.run_max_at = i;
    if (s.run_max - u > min_backtrack) {
      s.backward = true;
      s.counted = false;
      s.run_min = u;
    }
  } else {
    s.run_min = std::min(s.run_min, u);
    if (u - s.run_min > min_backtrack) {
      s.backward = false;
      s.run_max = u;
      s.run_max_at = i;
      return;
    }
  }
  if (s.backward && !s.counted) {
    double back = s.run_max - u;
    double chord = glm::length(points[i].position() - points[s.run_max_at].position());
    if (back > min_backtrack && back >= heading_back * chord) {
      s.counted = true;
      ++s.loops;
      s.inside = true;
      s.loop_start = s.run_max_at;
    }
  }
  if (u >= s.furthest) {
    s.furthest = u;
    s.inside = s.backward && s.counted;
  }
}

// Whether the path after points[from] crosses the path before it: a loop drawn so large that
// it reaches forward past the landing is closed where the pen crosses its own way in. The cost
// is the product of the two parts' lengths, so a part too long for that is judged not closed.
constexpr double kMaxCrossingTests = 4e6;
// A word's crossing tests over all its tokens and readings (WordEndCache): sixteen whole ones.
constexpr double kWordCrossingBudget = 16 * kMaxCrossingTests;
bool crosses_back(std::span<const TimedPoint> points, size_t first, size_t from, size_t last) {
  if (from <= first + 1 || last <= from + 1 || double(from - first) * double(last - from) > kMaxCrossingTests) return false;
  auto cross = [](Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; };
  for (size_t j = from + 1; j < last; ++j) {
    Vec2 c = points[j].position(), d = points[j + 1].position();
    for (size_t i = first; i + 1 < from; ++i) {  // not the segment that ends where the loop begins
      Vec2 a = points[i].position(), b = points[i + 1].position();
      double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
      if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
    }
  }
  return false;
}

// True when the pen, at the end of the span, is travelling against the word's direction over
// the last `distance` metres: the bottom of a loop drawn under, never the end of a step.
// A pen held within `distance` of the end for more than kMaxHeadingBackWalk points (20 s at
// 200 Hz) is judged not heading back: the walk back is asked at every token.
constexpr size_t kMaxHeadingBackWalk = 4096;
bool heading_back(std::span<const TimedPoint> points, size_t first, size_t last, int direction, double distance) {
  Vec2 end = points[last].position();
  if (last - first > kMaxHeadingBackWalk) first = last - kMaxHeadingBackWalk;
  for (size_t i = last; i-- > first;) {
    Vec2 d = end - points[i].position();
    if (glm::length(d) >= distance) return direction * d.x < -0.5 * glm::length(d);
  }
  return false;
}

// True when the pen, after points[last], goes on down: the first point it reaches `distance`
// from there lies below, heading down by kFallingOnSlope or more. A hand that hesitates low in a
// fall (corpus C: 0.1 to 0.15 s, 10 cm up) ends a token there, but no dip between two gestures:
// after a dip the pen rises. Looks at the points known so far, at most kMaxHeadingBackWalk.
constexpr double kFallingOnSlope = 0.25;  // the sine of 15 degrees: a tip-toe's long low fall is as flat
bool falls_on_after(std::span<const TimedPoint> points, size_t last, double distance) {
  Vec2 end = points[last].position();
  for (size_t i = last + 1; i < points.size() && i - last <= kMaxHeadingBackWalk; ++i) {
    Vec2 d = points[i].position() - end;
    double length = glm::length(d);
    if (length >= distance) return d.y < -kFallingOnSlope * length;
  }
  return false;
}

// Whether the pen, having fallen to the token's end high in the ground band (above kHighInBand
// of ground_tolerance), goes on falling into it as it fell: over the next kFallOnRun it heads down
// by kShallowFallSlope or more and by at least kFallOnShare of the slope of the token's last
// kFallOnRun, without rising by vertical_hysteresis first. A hand that draws a tip-toe's long low
// landing in two strokes (corpus C: the second from 4 cm down to the ground, 30 cm long) has not
// reached the ground where the first ends; a steep landing that turns into a slide along the band
// has, and so has a landing followed by a shuffle. Looks at the points known so far.
constexpr double kHighInBand = 0.4;
constexpr double kFallOnRun = 0.15;         // m
constexpr double kShallowFallSlope = 0.07;  // the sine of 4 degrees
constexpr double kFallOnShare = 0.35;
bool falls_on_into_ground(std::span<const TimedPoint> points, const Token& token, const RecognitionThresholds& thresholds) {
  const Vec2 end = points[token.last].position();
  if (end.y < kHighInBand * thresholds.ground_tolerance) return false;
  double slope_before = 0;  // as a sine, downwards positive
  for (size_t i = token.last; i-- > token.first && token.last - i <= kMaxHeadingBackWalk;) {
    Vec2 d = end - points[i].position();
    double length = glm::length(d);
    slope_before = length > 0 ? -d.y / length : 0;
    if (length >= kFallOnRun) break;
  }
  for (size_t i = token.last + 1; i < points.size() && i - token.last <= kMaxHeadingBackWalk; ++i) {
    Vec2 d = points[i].position() - end;
    if (d.y > thresholds.tokenizer.vertical_hysteresis) return false;
    double length = glm::length(d);
    if (length >= kFallOnRun) return -d.y >= std::max(kShallowFallSlope, kFallOnShare * slope_before) * length;
  }
  return false;
}

// Visits points every `spacing` metres along the path (its first point, then by arc length, and
// its last point unless one fell within a quarter spacing of it), so that turning and tangents do
// not depend on the input rate. Positions are interpolated within each input edge: no square
// root per visited point, and nothing stored.
// An absurd edge (two points a kilometre apart) gets at most this many visits, as the tokenizer
// gives it at most max_samples_per_edge samples: a word's cost stays linear in its points.
constexpr double kMaxVisitsPerEdge = 10000;

template <class Visit>
void for_each_resampled(std::span<const TimedPoint> points, size_t first, size_t last, double spacing, Visit&& visit) {
  if (first > last) return;
  Vec2 previous = points[first].position(), last_visited = previous;
  visit(previous);
  double next_at = spacing;  // arc length from `previous` of the next visited point
  for (size_t i = first + 1; i <= last; ++i) {
    Vec2 p = points[i].position();
    double length = glm::length(p - previous);
    if (length > 0) {
      const double step = std::max(spacing, length / kMaxVisitsPerEdge);
      for (; next_at <= length; next_at += step) {
        last_visited = previous + (p - previous) * (next_at / length);
        visit(last_visited);
      }
      next_at = step > spacing ? spacing : next_at - length;
    }
    previous = p;
  }
  if (glm::length(points[last].position() - last_visited) > spacing * 0.25) visit(points[last].position());
}

// The path walked with dividers: points `spacing` apart in straight line, each on the path, so
// that a pen resting with jitter (a tangle of tiny steps within a millimetre or two) adds nothing,
// while evenly spaced points still follow every turn larger than the spacing. One step takes in
// points[i] (the edge from points[i - 1]); the walk is prefix-stable, so a word measured again
// as it grows goes on from where it stood (WordPathCache).
void divider_step(std::span<const TimedPoint> points, size_t i, double spacing, Vec2& at, std::vector<Vec2>& path) {
  const double r2 = spacing * spacing;
  Vec2 p = points[i].position();
  // Where the segment from the previous point to p leaves the circle of `spacing` around `at`:
  // |a + u (p - a) - at| = spacing for the largest u in [0, 1], repeatedly.
  Vec2 a = points[i - 1].position();
  // The square root only for an edge that may be that long (sqrt is monotonic: the same test).
  const double absurd = spacing * kMaxVisitsPerEdge, near2 = 0.5 * absurd * absurd;
  if ((glm::dot(p - a, p - a) > near2 || !(near2 < INFINITY)) && glm::length(p - a) > absurd) {
    for (double k = 1; k <= kMaxVisitsPerEdge; ++k) path.push_back(a + (p - a) * (k / kMaxVisitsPerEdge));
    at = p;
    return;
  }
  Vec2 here = at;  // in registers across the path's stores
  while (glm::dot(p - here, p - here) >= r2) {
    Vec2 d = p - a, f = a - here;
    double qa = glm::dot(d, d), qb = 2 * glm::dot(f, d), qc = glm::dot(f, f) - r2;
    double disc = qb * qb - 4 * qa * qc;
    double u = qa > 0 && disc >= 0 ? (-qb + std::sqrt(disc)) / (2 * qa) : 1.0;
    here = a + d * std::clamp(u, 0.0, 1.0);
    path.push_back(here);
    a = here;
  }
  at = here;
}

// The divider path of points[first..last] (first <= last), from the cache when it has one.
std::span<const Vec2> divider_path(std::span<const TimedPoint> points, size_t first, size_t last, double spacing,
                                   WordPathCache& cache) {
  if (cache.first != first || cache.spacing != spacing || cache.walked < first) {
    cache.reset();
    cache.first = cache.walked = first;
    cache.spacing = spacing;
    cache.at = points[first].position();
    cache.path.push_back(cache.at);
    cache.path_after.push_back(1);
  }
  Vec2 at = cache.at;  // a local: the path's stores (doubles) could alias cache.at for the compiler
  for (size_t i = cache.walked + 1; i <= last; ++i) {
    divider_step(points, i, spacing, at, cache.path);
    cache.path_after.push_back(cache.path.size());
  }
  cache.at = at;
  cache.walked = std::max(cache.walked, last);
  return std::span<const Vec2>(cache.path.data(), cache.path_after[last - first]);
}

// The apex of points[first..last]: the highest point (`top`, the first of them), moved within
// the stretch around it that stays within `band` of its height. A low arc drawn with a mouse
// tops out in a plateau of equal pixel rows, and its first point would put the apex early.
// Where in the stretch: an arc whose
// rise and fall are the same curve stretched to different lengths (an early or late apex)
// enters the band at the same fraction of each half, so the apex u divides the stretch [a, b]
// as it divides the word [x0, x1]: (u - a) / (b - u) = (u - x0) / (x1 - u).
struct Apex {
  size_t top;   // the highest point (its height is the word's)
  size_t apex;  // where the apex is placed
};
Apex highest_point(std::span<const TimedPoint> points, size_t first, size_t last, size_t top, double band) {
  double floor = points[top].y - band;
  size_t a = top, b = top;
  while (a > first && points[a - 1].y >= floor) --a;
  while (b < last && points[b + 1].y >= floor) ++b;
  double xa = points[a].x, xb = points[b].x, x0 = points[first].x, x1 = points[last].x;
  double denominator = x1 - x0 + xa - xb;
  double u = std::abs(denominator) > 1e-9 ? (xa * x1 - xb * x0) / denominator : 0.5 * (xa + xb);
  u = std::clamp(u, std::min(xa, xb), std::max(xa, xb));
  size_t apex = top;
  for (size_t i = a; i <= b; ++i)
    if (std::abs(points[i].x - u) < std::abs(points[apex].x - u)) apex = i;
  return {top, apex};
}

// Turning (radians) of the pen at points[at], between the chords from `reach` metres of path
// before it and to `reach` metres after it: a corner turns sharply, a smooth arc's top barely.
// between_samples: a corner that falls between two samples (a mouse at 60 Hz puts 2-5 cm between
// them) turns at both, so the turn is also taken across each pair of samples at `at`, from the
// chord that ends at the first to the chord that starts at the second.
double turn_at(std::span<const TimedPoint> points, size_t first, size_t last, size_t at, double reach,
               bool between_samples = false) {
  auto walk = [&](size_t from, int step) {
    size_t i = from;
    double travelled = 0;
    while ((step < 0 ? i > first : i < last) && travelled < reach) {
      size_t next = step < 0 ? i - 1 : i + 1;
      travelled += glm::length(points[next].position() - points[i].position());
      i = next;
    }
    return points[i].position();
  };
  auto turn = [&](size_t in_end, size_t out_start) {
    Vec2 in = points[in_end].position() - walk(in_end, -1), out = walk(out_start, +1) - points[out_start].position();
    if (glm::length(in) < 1e-9 || glm::length(out) < 1e-9) return 0.0;
    return std::abs(std::atan2(in.x * out.y - in.y * out.x, glm::dot(in, out)));
  };
  double most = turn(at, at);
  if (between_samples && at > first) most = std::max(most, turn(at - 1, at));
  if (between_samples && at < last) most = std::max(most, turn(at, at + 1));
  return most;
}

// Straight, or curved so little that a hand meant it straight (a bowed side of an inverted V),
// unlike the rounded fall of a tip-toe step.
bool nearly_straight(const Token& token, const RecognitionThresholds& thresholds) {
  if (!token.curved()) return true;
  double chord = glm::length(token.end - token.start);
  return chord > 1e-6 && std::abs(token.signed_area) / (chord * chord) < thresholds.nearly_straight_bow;
}

// A corner judged by the top's shape, not the sides': the pen turns corner_wide_turn_deg within
// corner_wide_reach either side of the junction, and that is most (corner_concentration) of the
// turn between the two tokens' chords. Sides bowed by tremor or pixel steps still meet at a
// corner; the rounded top of a step turns a little all the way along, so the stretch around it
// holds only a part of its turn.
bool concentrated_corner(std::span<const TimedPoint> points, size_t first, size_t last, const Token& a, const Token& b,
                         const RecognitionThresholds& thresholds) {
  Vec2 in = a.end - a.start, out = b.end - b.start;
  // Sides shorter than the reach are wobbles of a stroke, not the sides of a V.
  if (glm::length(in) < thresholds.corner_wide_reach || glm::length(out) < thresholds.corner_wide_reach) return false;
  double sides = std::abs(std::atan2(in.x * out.y - in.y * out.x, glm::dot(in, out)));
  double turn = turn_at(points, first, last, a.last, thresholds.corner_wide_reach);
  return turn >= thresholds.corner_wide_turn_deg * kPi / 180 && turn >= thresholds.corner_concentration * sides;
}

// A side of an inverted V from one end of the word to its highest point: it runs straight (bows
// less than v_side_max_bow from its chord, by the area between them) and diagonal (steeper than
// angle_rule_deg).
bool straight_diagonal_side(std::span<const TimedPoint> points, size_t from, size_t to, const RecognitionThresholds& thresholds) {
  const Vec2 origin = points[from].position(), chord = points[to].position() - origin;
  const double chord_squared = glm::dot(chord, chord);
  if (to <= from + 1 || std::sqrt(chord_squared) < 2 * thresholds.corner_wide_reach) return false;
  if (std::abs(chord.y) < std::tan(thresholds.tokenizer.angle_rule_deg * kPi / 180) * std::abs(chord.x)) return false;
  double twice_area = 0;  // the polygon of the side closed by its chord
  for (size_t i = from; i < to; ++i) {
    Vec2 a = points[i].position() - origin, b = points[i + 1].position() - origin;
    twice_area += a.x * b.y - a.y * b.x;
  }
  return std::abs(twice_area) / 2 < thresholds.v_side_max_bow * chord_squared;
}

// atan2 to within 2e-6 rad, several times faster than libm's: the structure pass takes one per
// divider step of every word, and its turning sums need no more precision than that.
double fast_atan2(double y, double x) {
  double ax = std::abs(x), ay = std::abs(y), big = std::max(ax, ay);
  if (big == 0) return 0;
  double a = std::min(ax, ay) / big, s = a * a;
  double r = a * (0.99997726 + s * (-0.33262347 + s * (0.19354346 + s * (-0.11643287 + s * (0.05265332 + s * -0.01172120)))));
  if (ay > ax) r = 0.5 * kPi - r;
  if (x < 0) r = kPi - r;
  return y < 0 ? -r : r;
}

double wrap_angle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

// The structure of the path (walked with dividers): a sharp corner is a stretch where the chords
// sharp_turn_reach before and after a point differ by sharp_turn_deg or more, with the path on its
// sides nearly straight (a tight loop turns as sharply, but all the way round). The tangent is the
// chord twice that long, so that tremor and pixel steps do not turn it; a run is a stretch where
// it keeps turning one way, counted once it has turned turning_run_deg (a hysteresis: wobbles
// smaller than that do not end it).
// Both passes step along the path; a step depends on the path's end only within 2k points of it,
// so the cache keeps their state from a little before the end, and a longer measure goes on.
struct StructureParams {
  size_t k;
  double cos_sharp, cos_half, cos_one_side, hysteresis;
  size_t knot_steps;  // sharp corners this few divider steps apart are one knot (knot_max_path)
};

// The corner pass's steps up to `until`, on a path of `size` points.
void corner_steps(std::span<const Vec2> path, const std::vector<double>& cosine, const StructureParams& q,
                  WordPathCache::Scan& s, size_t until, size_t size) {
  const size_t k = q.k;
  // A corner has sides that run nearly straight (turning less than half as much) up to it: a loop
  // so tight that it turns as much within the reach keeps turning on both sides. A turn of
  // sharp_turn_one_side_deg or more needs one straight side only (a U-turn of hatching has a short
  // side before the next corner).
  auto straight_sides = [&](size_t i) {
    bool before = i < 2 * k || cosine[i - k] >= q.cos_half, after = i + 2 * k >= size || cosine[i + k] >= q.cos_half;
    return cosine[i] <= q.cos_one_side ? before || after : before && after;
  };
  for (; s.corner_next < until; ++s.corner_next) {
    size_t i = s.corner_next;
    bool corner = cosine[i] <= q.cos_sharp && straight_sides(i);
    if (corner && !s.in_corner) {
      // A hesitating hand's tremor draws a knot, a tangle of a centimetre or two whose chords
      // turn sharply again and again: corners that close together are one.
      if (s.corner_end == 0 || i > s.corner_end + q.knot_steps) ++s.sharp_corners;
      s.sharpest = i;
    }
    if (corner) s.corner_end = i;
    if (corner && cosine[i] < cosine[s.sharpest]) s.sharpest = i;
    if (!corner && s.in_corner) s.top_corner = std::max(s.top_corner, path[s.sharpest].y);
    s.in_corner = corner;
  }
}

// The tangent pass's steps up to `until`: the tangent's angle, unwrapped, relative to the first
// chord; its extremes with hysteresis.
void tangent_steps(std::span<const Vec2> path, const StructureParams& q, WordPathCache::Scan& s, size_t until) {
  const size_t span = 2 * q.k;
  for (; s.tangent_next < until; ++s.tangent_next) {
    size_t i = s.tangent_next;
    Vec2 chord = path[i + span] - path[i];
    double step = fast_atan2(s.before.x * chord.y - s.before.y * chord.x, glm::dot(s.before, chord));
    s.before = chord;
    s.tangent += step;
    s.turning += std::abs(step);
    if (s.direction == 0) {  // of the current run: +1 counter-clockwise, -1 clockwise, 0 none yet
      s.low = std::min(s.low, s.tangent);
      s.high = std::max(s.high, s.tangent);
      if (s.tangent - s.low >= q.hysteresis) s.direction = 1, s.extreme = s.tangent, s.turning_runs = 1;
      else if (s.high - s.tangent >= q.hysteresis) s.direction = -1, s.extreme = s.tangent, s.turning_runs = 1;
    } else if (s.direction * (s.tangent - s.extreme) > 0) {
      s.extreme = s.tangent;
    } else if (s.direction * (s.extreme - s.tangent) >= q.hysteresis) {
      s.direction = -s.direction;
      s.extreme = s.tangent;
      ++s.turning_runs;
    }
  }
}

// `top_corner` is set to the height of the highest sharp corner's sharpest point (or -inf: none).
// `path` is a prefix of cache.path (or the whole of it).
void measure_structure(std::span<const Vec2> path, const RecognitionThresholds& structure, doodle_gesture& g,
                       double& top_corner, WordPathCache& cache) {
  top_corner = -INFINITY;
  const size_t k = std::max<size_t>(1, size_t(std::lround(structure.sharp_turn_reach / structure.structure_spacing)));
  const size_t size = path.size();
  if (size < 2 * k + 1) return;
  const StructureParams q{k, std::cos(structure.sharp_turn_deg * kPi / 180), std::cos(structure.sharp_turn_deg * kPi / 360),
                          std::cos(structure.sharp_turn_one_side_deg * kPi / 180), structure.turning_run_deg * kPi / 180,
                          size_t(std::lround(structure.knot_max_path / structure.structure_spacing))};
  // At each point, the cosine of the turn between the chords before and after it.
  std::vector<double>& cosine = cache.cosine;
  if (cosine.size() < k) cosine.assign(k, 1.0);
  for (size_t i = cosine.size(); i + k < size; ++i) {
    Vec2 in = path[i] - path[i - k], out = path[i + k] - path[i];
    double norms = std::sqrt(glm::dot(in, in) * glm::dot(out, out));
    cosine.push_back(norms > 0 ? glm::dot(in, out) / norms : 1.0);
  }
  // Steps before `stable` are the same on any longer path: the cached state goes on from there,
  // if it has not passed it (a measure ending earlier than the last), and is moved up to a
  // little before it.
  const size_t stable = size - 2 * k;
  auto usable = [&](const WordPathCache::Scan& kept) {
    return kept.started && kept.corner_next <= stable && kept.tangent_next <= stable;
  };
  // The state at the last measure's `stable` when this measure is no shorter (as the growing
  // word's are), else the one kStructureSlack before it.
  WordPathCache::Scan s = usable(cache.scan_at_stable) ? cache.scan_at_stable : cache.scan;
  if (!usable(s)) {
    s = WordPathCache::Scan{};
    s.started = true;
    s.corner_next = k;
    s.top_corner = -INFINITY;
    s.before = path[2 * k] - path[0];
  }
  const size_t keep = stable > WordPathCache::kStructureSlack ? stable - WordPathCache::kStructureSlack : 0;
  if (s.corner_next <= keep && s.tangent_next <= keep) {
    corner_steps(path, cosine, q, s, keep, size);
    tangent_steps(path, q, s, keep);
    cache.scan = s;
  }
  corner_steps(path, cosine, q, s, stable, size);
  tangent_steps(path, q, s, stable);
  cache.scan_at_stable = s;
  corner_steps(path, cosine, q, s, size - k, size);
  top_corner = s.in_corner ? std::max(s.top_corner, path[s.sharpest].y) : s.top_corner;
  g.sharp_corners = s.sharp_corners;
  g.turning_runs = s.turning_runs;
  g.turning = s.turning / (2 * kPi);
}

// The word's scans from `first` up to `last` (its farthest travel in x, signed; its first highest
// point; the loop scan either way),
// from the cached prefix that ends nearest before it; a prefix past all the others is kept.
WordEndCache::Prefix scanned_up_to(WordEndCache& cache, std::span<const TimedPoint> points, size_t first, size_t last,
                                   const RecognitionThresholds& th) {
  const double backtrack = th.loop_min_backtrack, heading = th.loop_heading_back;
  if (cache.first != first || cache.prefixes.empty()) {
    cache.reset();
    cache.first = first;
    cache.crossing_budget = kWordCrossingBudget;
    WordEndCache::Prefix start;
    start.at = first;
    start.top = first;
    start.forward = start_loop_scan(points, first);
    start.backward = start_loop_scan(points, first);
    loop_step(start.forward, points, first, +1, backtrack, heading);
    loop_step(start.backward, points, first, -1, backtrack, heading);
    cache.prefixes.push_back(start);
  }
  auto after = std::upper_bound(cache.prefixes.begin(), cache.prefixes.end(), last,
                                [](size_t at, const WordEndCache::Prefix& p) { return at < p.at; });
  WordEndCache::Prefix p = *std::prev(after);  // prefixes[0] is at `first` <= last
  if (p.at == last) return p;
  const double x0 = points[first].x;
  for (size_t i = p.at + 1; i <= last; ++i) {
    double dx = points[i].x - x0;
    if (std::abs(dx) > std::abs(p.farthest)) p.farthest = dx;
    if (points[i].y > points[p.top].y) p.top = i;
    loop_step(p.forward, points, i, +1, backtrack, heading);
    loop_step(p.backward, points, i, -1, backtrack, heading);
  }
  p.at = last;
  if (last > cache.prefixes.back().at) cache.prefixes.push_back(p);
  return p;
}

// crosses_back, answered once per span and within the word's budget of crossing tests: a word
// past it is judged not closed (a tangle on the ground inside a loop asks at every token).
bool crosses_back_within(WordEndCache& cache, std::span<const TimedPoint> points, size_t first, size_t from,
                         size_t last) {
  const auto key = std::make_pair(from, last);
  if (auto known = cache.crossings.find(key); known != cache.crossings.end()) return known->second;
  // crosses_back itself gives up (not closed) beyond kMaxCrossingTests, at no cost.
  double cost = from > first && last > from ? double(from - first) * double(last - from) : 0;
  bool crossed = false;
  if (cost > kMaxCrossingTests || cost <= cache.crossing_budget) {
    if (cost <= kMaxCrossingTests) cache.crossing_budget -= cost;
    crossed = crosses_back(points, first, from, last);
  }
  cache.crossings.emplace(key, crossed);
  return crossed;
}

}  // namespace

bool stays_along_ground(const Token& token, const RecognitionThresholds& thresholds) {
  return token.max_y <= thresholds.ground_tolerance &&
         token.max_y - std::min(token.start.y, token.end.y) < thresholds.step_min_height;
}

bool word_ends_after(std::span<const Token> tokens, size_t index, size_t word_first,
                     std::span<const TimedPoint> points, const RecognitionThresholds& thresholds) {
  return word_ends_after_cached(tokens, index, word_first, points, thresholds, nullptr);
}

bool word_ends_after_cached(std::span<const Token> tokens, size_t index, size_t word_first,
                            std::span<const TimedPoint> points, const RecognitionThresholds& thresholds,
                            WordEndCache* cache) {
  const Token& token = tokens[index];
  bool on_ground = token.end.y <= thresholds.ground_tolerance;
  if (token.pen_up_after) return true;
  // A pause ends a word only on the ground: a hesitation in mid-air is part of the gesture.
  if (on_ground && token.pause_after >= thresholds.word_pause) return true;
  // A flat stroke on the ground ends the word (a shuffle or slide), but not one rising as much
  // as a step is high: that is the first half of a very low arc, drawn nearly flat.
  // A long one that rises that much only by drifting (at under kGroundDriftSlope: a slide of
  // 1.8 m drawn 3 cm uphill) is still along the ground: the first half of the lowest arc, 3 cm
  // high and 1.2 m long, rises at 3 degrees.
  if (token.symbol == 'h') {
    constexpr double kGroundDriftSlope = 0.025;  // the tangent of 1.4 degrees
    double rise = token.end.y - token.start.y, run = std::abs(token.end.x - token.start.x);
    // A fall drawn straight that goes on down into the band is no more on the ground than a curved one (below).
    if (on_ground && -rise >= thresholds.step_min_height && falls_on_into_ground(points, token, thresholds)) return false;
    return on_ground && (rise < thresholds.step_min_height || rise < kGroundDriftSlope * run);
  }
  // So does a stroke that stays along the ground however a trembling hand curved it ('a' or
  // 'b'), unless it is the bottom of a loop (below).
  bool along_ground = stays_along_ground(token, thresholds);
  bool falling = token.end.y < token.start.y;
  if (!falling && !along_ground) return false;
  size_t first_point = tokens[word_first].first;
  WordEndCache afresh;
  WordEndCache& kept = cache ? *cache : afresh;
  const WordEndCache::Prefix prefix = scanned_up_to(kept, points, first_point, token.last, thresholds);
  double farthest = prefix.farthest;
  int direction = travel_direction(farthest);
  // The bottom of a loop is not the end of the word, however low it is drawn; a loop is left
  // when the pen passes its farthest point again, or on the ground once it has crossed its own
  // way in (a loop drawn larger than the jump, reaching forward past the landing). A word that
  // has stayed in place has no way to travel back against: a stroke up and down drifts sideways
  // by a few centimetres, and its fall is not a loop drawn under.
  if (std::abs(farthest) >= thresholds.in_place_max) {
    const LoopScanState& loops = direction > 0 ? prefix.forward : prefix.backward;
    if (loops.inside && !(on_ground && crosses_back_within(kept, points, first_point, loops.loop_start, token.last)))
      return false;
    if (heading_back(points, first_point, token.last, direction, thresholds.loop_min_backtrack)) return false;
  }
  if (on_ground) return !(falling && falls_on_into_ground(points, token, thresholds));  // a token along the ground is on it
  double apex = points[prefix.top].y;
  double fraction = thresholds.low_dip_fraction;
  return token.end.y < fraction * apex && token.end.y < fraction * thresholds.h_walk &&
         !falls_on_after(points, token.last, thresholds.tokenizer.pause_radius);
}

doodle_gesture measure_word(const Word& word, std::span<const Token> tokens,
                            std::span<const TimedPoint> points, const RecognitionThresholds& thresholds) {
  return measure_word_cached(word, tokens, points, thresholds, nullptr, nullptr);
}

doodle_gesture measure_word_cached(const Word& word, std::span<const Token> tokens, std::span<const TimedPoint> points,
                                   const RecognitionThresholds& thresholds, WordPathCache* cache, WordEndCache* ends) {
  doodle_gesture g{};
  g.struct_size = sizeof(doodle_gesture);
  const Token& first = tokens[word.first_token];
  const Token& last = tokens[word.last_token];
  size_t p0 = first.first, p1 = last.last;
  g.t0 = points[p0].t;
  g.t1 = points[p1].t;
  g.start_x = points[p0].x;
  g.start_y = points[p0].y;
  g.end_x = points[p1].x;
  g.end_y = points[p1].y;
  // The scans from the word's first point that judging its end made (or afresh).
  WordEndCache afresh_ends;
  const WordEndCache::Prefix prefix = scanned_up_to(ends ? *ends : afresh_ends, points, p0, p1, thresholds);
  Apex apex = highest_point(points, p0, p1, prefix.top, thresholds.apex_band);
  g.apex_x = points[apex.apex].x;
  g.apex_y = points[apex.top].y;  // the height is that of the highest point itself
  g.t_apex = points[apex.apex].t;
  g.height = std::max(0.0, g.apex_y);
  double dx = g.end_x - g.start_x;
  g.length = std::abs(dx);
  const double farthest = prefix.farthest;
  g.direction = travel_direction(farthest);
  g.alpha = g.length > 1e-6 ? (g.apex_x - g.start_x) / dx : 0.5;
  g.pause_after = word.pause_after;

  // In place there is no way of travel to loop back against: a stroke up and down drifts
  // sideways by a few centimetres, back and forth, and a tremor's hesitation at its top adds
  // turning of either sense (neither backtracks nor turning tell a loop there).
  if (std::abs(farthest) >= thresholds.in_place_max)
    g.loops = (g.direction > 0 ? prefix.forward : prefix.backward).loops;
  // A flat top drawn as its own strokes: a run of 'h' tokens inside the word, high up, as long as
  // the smooth rule below asks (flat_top_fraction of the length). One pixel row of a mouse at
  // the top of a round arc comes out as a short 'h' of its own: 5 cm of a 1.3 m leap is no top.
  double flat_run_from = NAN;
  for (size_t i = word.first_token; i <= word.last_token; ++i) {
    const Token& t = tokens[i];
    if (!t.curved()) ++g.straight_tokens;
    // A kept corner, or a sharp turn where the token split for another reason (the top of an
    // inverted V splits on the change of vertical direction), where one side came out straight;
    // between two curved sides, only a turn concentrated at the junction (the top's shape) is a
    // corner: a tall arc's narrow top can turn as much within corner_reach, and the tokenizer
    // can keep a corner there.
    if (i < word.last_token) {
      const Token& u = tokens[i + 1];
      // A corner between two samples is looked for only at a balanced top: a tip-toe's early apex
      // is tight enough to turn as much across two samples.
      const bool balanced = g.alpha >= thresholds.tiptoe_alpha && g.alpha <= thresholds.stomp_alpha;
      bool kept_or_sharp =
          t.corner_after || (nearly_straight(t, thresholds) && nearly_straight(u, thresholds) &&
                             turn_at(points, p0, p1, t.last, thresholds.corner_reach, balanced) >=
                                 thresholds.corner_turn_deg * kPi / 180);
      // Two curved sides meet at a corner only where neither bows like a rounded step (below).
      bool one_straight = !t.curved() || !u.curved();
      bool could_be_v = one_straight || (nearly_straight(t, thresholds) && nearly_straight(u, thresholds));
      if ((one_straight && kept_or_sharp) || (could_be_v && concentrated_corner(points, p0, p1, t, u, thresholds))) ++g.corners;
    }
    bool high_flat = t.symbol == 'h' && i != word.first_token && i != word.last_token &&
                     std::min(t.start.y, t.end.y) > 0.5 * g.height;
    if (!high_flat) {
      flat_run_from = NAN;
      continue;
    }
    if (std::isnan(flat_run_from)) flat_run_from = t.start.x;
    if (std::abs(t.end.x - flat_run_from) >= thresholds.flat_top_fraction * g.length) g.flat_top = 1;
  }
  // A flat top drawn smoothly has no 'h' token of its own: the longest stretch of x that the pen
  // covers within flat_top_band of the height below the top (and over the jump line) also tells
  // it, when it is flat_top_fraction of the length. The top is first levelled: a butterfly's may
  // be tilted, so heights are taken from the line fitted (least squares) to the points above
  // kTopHeight of the height, which a flat top dominates and which is level for a round top. A
  // round top, however broad, stays within the band for under a third of its length (a
  // half-ellipse 31 %, a parabola 22 %).
  if (!g.flat_top && g.length > 0 && g.height > thresholds.h_walk) {
    constexpr double kTopHeight = 0.8;
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t i = p0; i <= p1; ++i) {
      if (points[i].y < kTopHeight * g.height) continue;
      double x = points[i].x - g.apex_x, y = points[i].y;
      n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    double spread = n * sxx - sx * sx;
    double tilt = n >= 2 && spread > 1e-12 ? (n * sxy - sx * sy) / spread : 0.0;
    auto levelled = [&](size_t i) { return points[i].y - tilt * (points[i].x - g.apex_x); };
    double top = -INFINITY;
    for (size_t i = p0; i <= p1; ++i) top = std::max(top, levelled(i));
    double run_start = 0, longest = 0;
    bool in_run = false;
    for (size_t i = p0; i <= p1; ++i) {
      bool high = levelled(i) >= top - thresholds.flat_top_band * g.height;
      if (high && !in_run) run_start = points[i].x, in_run = true;
      if (!high) in_run = false;
      if (in_run) longest = std::max(longest, std::abs(points[i].x - run_start));
    }
    if (longest >= thresholds.flat_top_fraction * g.length) g.flat_top = 1;
  }
  int minima = 0;  // interior junctions where the pen stops falling and rises again
  for (size_t i = word.first_token; i < word.last_token; ++i) {
    const Token& a = tokens[i];
    const Token& b = tokens[i + 1];
    if (a.end.y < a.start.y && b.end.y > b.start.y) ++minima;
  }
  g.dips = std::max(0, minima - g.loops);

  double top_corner;
  WordPathCache afresh;
  WordPathCache& kept = cache ? *cache : afresh;
  measure_structure(divider_path(points, p0, p1, thresholds.structure_spacing, kept), thresholds, g, top_corner, kept);
  // A shaky hand's V turns sharply at its top, but tremor moves the vertical turn where its
  // tokens split away from it (or bows both sides): a sharp corner at the top counts as the
  // junction's, when no junction was counted.
  // ... but not where every token came out curved and one bows like a rounded step: a tiptoe's
  // early apex is so tight that it turns as sharply as a corner (and tremor sharpens it), yet
  // its fall is a quarter ellipse, bowing 0.045-0.11 on corpus B where a shaky V's sides bow
  // 0.04 at most.
  auto word_tokens = tokens.subspan(word.first_token, word.last_token - word.first_token + 1);
  bool could_be_v = g.straight_tokens > 0 ||
                    std::all_of(word_tokens.begin(), word_tokens.end(), [&](const Token& t) { return nearly_straight(t, thresholds); });
  if (g.corners == 0 && g.height > 0 && could_be_v && top_corner >= g.apex_y - thresholds.top_corner_depth * g.height) g.corners = 1;
  // A trembling hand rounds a low V's top over several centimetres, where no turn is
  // concentrated, and its tokens may come out curved; but both sides, from the ends to the
  // highest point, still run straight and diagonal.
  if (g.corners == 0 && g.height > 0 && g.height <= thresholds.h_walk && straight_diagonal_side(points, p0, apex.top, thresholds) &&
      straight_diagonal_side(points, apex.top, p1, thresholds))
    g.corners = 1;
  // Loop direction from the total turning: each clockwise loop adds -360 degrees and each
  // counter-clockwise one +360 to the turning of the arc itself (start tangent to end tangent).
  if (g.loops > 0) {
    std::vector<Vec2> path;
    // Resampled 4 cm apart: a knot a trembling hand draws where it stops on the loop (1-2 cm
    // across) turns the pen a whole turn either way at 2 cm, and cancelled the loop it sits on;
    // a loop of 5 cm radius still turns under 50 degrees a step.
    constexpr double kTurningSpacing = 0.04;
    for_each_resampled(points, p0, p1, kTurningSpacing, [&](Vec2 here) { path.push_back(here); });
    if (path.size() >= 3) {
      double turning = 0;
      for (size_t i = 2; i < path.size(); ++i) {
        Vec2 u = path[i - 1] - path[i - 2], v = path[i] - path[i - 1];
        turning += fast_atan2(u.x * v.y - u.y * v.x, glm::dot(u, v));
      }
      size_t k = std::max<size_t>(1, std::min<size_t>(3, path.size() / 4));
      Vec2 start_tangent = path[k] - path[0];
      Vec2 end_tangent = path.back() - path[path.size() - 1 - k];
      double base = wrap_angle(std::atan2(end_tangent.y, end_tangent.x) - std::atan2(start_tangent.y, start_tangent.x));
      // The arc itself turns clockwise travelling +x (up, over, down) and counter-clockwise
      // travelling -x. Drawn steep at both ends its turning is near half a turn, where the
      // wrapped difference of the tangents can land on either side: a start leaning back by a
      // degree would add a whole turn of the wrong sense and put the loops half-way. Beyond
      // base_max_against_deg against the arc's sense, the base is the arc's own way round.
      if (g.direction * base > thresholds.base_max_against_deg * kPi / 180) base -= g.direction * 2 * kPi;
      double loops_turning = (turning - base) / (2 * kPi);  // counter-clockwise minus clockwise
      g.clockwise_measure = (g.loops - loops_turning) / 2;
      g.clockwise_loops = int(std::clamp(std::round(g.clockwise_measure), 0.0, double(g.loops)));
      // A lone loop turns the pen a whole turn beyond the arc's own; a backtrack that turns it
      // net less than loop_min_net_turning is no loop (a shaky walk's hesitation drifting back,
      // a shuffle's tremor: 0.05-0.2 turns on corpus B, where real lone loops turn 0.6 or more).
      // Two loops may turn opposite ways and cancel: those are not judged so.
      if (g.loops == 1 && std::abs(loops_turning) < thresholds.loop_min_net_turning) {
        g.loops = g.clockwise_loops = 0;
        g.clockwise_measure = 0;
        g.dips = minima;
      }
    }
  }
  return g;
}

}  // namespace doodle
