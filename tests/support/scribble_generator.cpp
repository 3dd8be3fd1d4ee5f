// Scribble generator: the drawing is a chain of pieces (straight or curved) meeting at corners
// where the pen slows to a stop, each piece timed by a minimum-jerk speed profile, then sampled by
// a device and disturbed. Its parameters are its own, not doodle_generator's.
#include "scribble_generator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace doodle::test {
namespace {

using Rng = std::mt19937_64;
double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
int between(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
bool chance(Rng& rng, double p) { return uniform(rng, 0, 1) < p; }

// Lowest height a scribble's body reaches: well off the ground, and above the low junction that
// would cut a word in two (low_dip_fraction * h_walk), so the scribble stays one word.
constexpr double kAirFloor = 0.28;

using Piece = std::vector<Vec2>;  // a dense polyline; consecutive pieces meet at a corner

Piece line(Vec2 a, Vec2 b) {
  Piece p;
  int n = std::max(2, int(glm::length(b - a) / 0.002));
  for (int i = 0; i <= n; ++i) p.push_back(a + (b - a) * (double(i) / n));
  return p;
}

// A circular arc from `a` heading `heading` (radians), turning by `sweep` (signed) on `radius`.
Piece curve(Vec2 a, double heading, double radius, double sweep) {
  Piece p;
  double side = sweep > 0 ? 1 : -1;
  Vec2 centre = a + radius * Vec2{std::cos(heading + side * kPi / 2), std::sin(heading + side * kPi / 2)};
  double start = std::atan2(a.y - centre.y, a.x - centre.x);
  int n = std::max(4, int(std::abs(sweep) * radius / 0.002));
  for (int i = 0; i <= n; ++i) {
    double angle = start + sweep * double(i) / n;
    p.push_back(centre + radius * Vec2{std::cos(angle), std::sin(angle)});
  }
  return p;
}

double length_of(const Piece& p) {
  double total = 0;
  for (size_t i = 1; i < p.size(); ++i) total += glm::length(p[i] - p[i - 1]);
  return total;
}

// Vertices joined by straight pieces.
std::vector<Piece> polyline(const std::vector<Vec2>& vertices) {
  std::vector<Piece> pieces;
  for (size_t i = 1; i < vertices.size(); ++i) pieces.push_back(line(vertices[i - 1], vertices[i]));
  return pieces;
}

// Five corners or more: four from the ground and back is the front handspring's pointed "m".
std::vector<Piece> zigzag(Rng& rng, std::ostringstream& what) {
  int corners = between(rng, 5, 14);
  double base = uniform(rng, 0.4, 1.0), x = 0;
  std::vector<Vec2> v{{0, uniform(rng, kAirFloor, base)}};
  for (int i = 0; i < corners; ++i) {
    x += (chance(rng, 0.15) ? -1 : 1) * uniform(rng, 0.03, 0.35);
    double y = i % 2 == 0 ? uniform(rng, base + 0.12, base + 0.8) : uniform(rng, kAirFloor, base);
    v.push_back({x, y});
  }
  what << "zigzag of " << corners << " corners";
  return polyline(v);
}

std::vector<Piece> tangle(Rng& rng, std::ostringstream& what) {
  int pieces_count = between(rng, 6, 14);
  Vec2 at{0, uniform(rng, 0.5, 1.2)};
  double heading = uniform(rng, -kPi, kPi);
  std::vector<Piece> pieces;
  for (int i = 0; i < pieces_count; ++i) {
    if (i > 0) heading += (chance(rng, 0.5) ? 1 : -1) * uniform(rng, 1.2, 2.95);  // a sharp turn, either way
    Vec2 ahead{std::cos(heading), std::sin(heading)};
    double reach = uniform(rng, 0.08, 0.45);
    // Stay in the air: turn back up before going below the floor (or far above the character).
    if ((at + reach * ahead).y < kAirFloor || (at + reach * ahead).y > 2.0) {
      heading = -heading;
      ahead = {std::cos(heading), std::sin(heading)};
    }
    Piece piece;
    if (chance(rng, 0.5)) {
      piece = line(at, at + reach * ahead);
    } else {
      double radius = uniform(rng, 0.05, 0.3), sweep = (chance(rng, 0.5) ? 1 : -1) * uniform(rng, 1.0, 3.5);
      piece = curve(at, heading, radius, sweep);
      for (Vec2& p : piece) p.y = std::max(p.y, kAirFloor);
      heading += sweep;
    }
    at = piece.back();
    pieces.push_back(std::move(piece));
  }
  what << "tangle of " << pieces_count << " pieces";
  return pieces;
}

std::vector<Piece> hatching(Rng& rng, std::ostringstream& what) {
  int strokes = between(rng, 4, 14);
  double angle = uniform(rng, 0, kPi), length = uniform(rng, 0.2, 0.9), spacing = uniform(rng, 0.02, 0.12);
  Vec2 along{std::cos(angle), std::sin(angle)}, across{-along.y, along.x};
  std::vector<Vec2> v;
  for (int i = 0; i < strokes; ++i) {
    Vec2 offset = across * (spacing * i) + along * uniform(rng, -0.05, 0.05) * length;
    Vec2 a = offset, b = offset + along * (length * uniform(rng, 0.85, 1.15));
    if (i % 2) std::swap(a, b);
    if (v.empty()) v.push_back(a);
    else v.push_back(a + across * uniform(rng, -0.3, 0.3) * spacing);
    v.push_back(b);
  }
  double low = INFINITY;
  for (Vec2 p : v) low = std::min(low, p.y);
  double lift = kAirFloor + uniform(rng, 0, 0.4) - low;
  for (Vec2& p : v) p.y += lift;
  what << "hatching of " << strokes << " strokes at " << int(angle * 180 / kPi) << " deg";
  return polyline(v);
}

std::vector<Piece> star(Rng& rng, std::ostringstream& what) {
  int points = chance(rng, 0.7) ? 5 : 7, step = points == 5 ? 2 : between(rng, 2, 3);
  double radius = uniform(rng, 0.15, 0.7), rotation = uniform(rng, 0, 2 * kPi);
  Vec2 centre{0, kAirFloor + radius + uniform(rng, 0, 0.4)};
  std::vector<Vec2> v;
  for (int j = 0; j <= points; ++j) {
    double angle = rotation + 2 * kPi * j * step / points;
    double sloppy = j == points ? 0 : uniform(rng, -0.12, 0.12) * radius;
    v.push_back(centre + (radius + sloppy) * Vec2{std::cos(angle), std::sin(angle)});
  }
  what << "star {" << points << "/" << step << "}, radius " << radius;
  return polyline(v);
}

struct Knot {
  Vec2 p;
  double t;
};

// Times the pieces: each one a minimum-jerk stroke (it starts and ends at rest: a corner).
std::vector<Knot> timed(const std::vector<Piece>& pieces, double speed) {
  std::vector<Knot> knots;
  double t = 0;
  for (const Piece& piece : pieces) {
    double total = length_of(piece), duration = 0.05 + total / speed;  // a scribbling hand does not dwell at corners
    std::vector<double> at{0};
    for (size_t i = 1; i < piece.size(); ++i) at.push_back(at.back() + glm::length(piece[i] - piece[i - 1]));
    const int steps = std::max(8, int(duration * 400));
    size_t j = 0;
    for (int k = knots.empty() ? 0 : 1; k <= steps; ++k) {
      double tau = double(k) / steps, s = total * (10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5));
      while (j + 1 < at.size() && at[j + 1] < s) ++j;
      Vec2 p = piece[j];
      if (j + 1 < at.size() && at[j + 1] > at[j]) p += (piece[j + 1] - piece[j]) * ((s - at[j]) / (at[j + 1] - at[j]));
      knots.push_back({p, t + tau * duration});
    }
    t += duration;
  }
  return knots;
}

}  // namespace

const char* scribble_name(ScribbleKind kind) {
  switch (kind) {
    case ScribbleKind::zigzag: return "zigzag";
    case ScribbleKind::tangle: return "tangle";
    case ScribbleKind::hatching: return "hatching";
    case ScribbleKind::star: return "star";
  }
  return "?";
}

const char* scribble_device_name(ScribbleDevice device) {
  switch (device) {
    case ScribbleDevice::tablet: return "tablet";
    case ScribbleDevice::mouse: return "mouse";
    case ScribbleDevice::shaky: return "shaky";
  }
  return "?";
}

Scribble draw_scribble(Rng& rng, ScribbleKind kind, ScribbleDevice device) {
  Scribble scribble;
  scribble.kind = kind;
  scribble.device = device;
  std::ostringstream what;
  std::vector<Piece> pieces;
  switch (kind) {
    case ScribbleKind::zigzag: pieces = zigzag(rng, what); break;
    case ScribbleKind::tangle: pieces = tangle(rng, what); break;
    case ScribbleKind::hatching: pieces = hatching(rng, what); break;
    case ScribbleKind::star: pieces = star(rng, what); break;
  }
  // Size: from a hand's width to a couple of metres, about the body's lowest part.
  double lo = INFINITY, hi = -INFINITY;
  for (const Piece& p : pieces)
    for (Vec2 q : p) lo = std::min(lo, q.x), hi = std::max(hi, q.x);
  double scale = uniform(rng, 0.6, 1.6);
  for (Piece& p : pieces)
    for (Vec2& q : p) q = {(q.x - lo) * scale, kAirFloor + (q.y - kAirFloor) * scale};
  bool mirrored = chance(rng, 0.5);
  if (mirrored)
    for (Piece& p : pieces)
      for (Vec2& q : p) q.x = -q.x;
  // Sometimes taken off from the ground, or brought down to it, like a gesture.
  bool from_ground = chance(rng, 0.4), to_ground = chance(rng, 0.4);
  double side = mirrored ? -1 : 1;
  if (from_ground) {
    Vec2 first = pieces.front().front();
    pieces.insert(pieces.begin(), line({first.x - side * uniform(rng, 0.1, 0.5), 0}, first));
  }
  if (to_ground) {
    Vec2 last = pieces.back().back();
    pieces.push_back(line(last, {last.x + side * uniform(rng, 0.1, 0.5), 0}));
  }
  what << ", " << (hi - lo) * scale << " m wide" << (from_ground ? ", from the ground" : "")
       << (to_ground ? ", down to the ground" : "") << " (" << scribble_device_name(device) << ")";
  scribble.description = what.str();

  std::vector<Knot> knots = timed(pieces, uniform(rng, 0.8, 3.0));
  double rate = 200, pixel = 0, tremor = 0, noise = 0.0002;
  if (device == ScribbleDevice::mouse) rate = 60, pixel = uniform(rng, 0.002, 0.006), noise = 0;
  if (device == ScribbleDevice::shaky) rate = 120, tremor = uniform(rng, 0.001, 0.003), noise = 0.0005;
  double f1 = uniform(rng, 4, 9), f2 = uniform(rng, 4, 9), p1 = uniform(rng, 0, 6.3), p2 = uniform(rng, 0, 6.3);
  std::normal_distribution<double> gauss(0.0, 1.0);
  TimedStroke stroke;
  size_t j = 0;
  double end = knots.back().t;
  for (int k = 0;; ++k) {
    double t = std::min(end, k / rate);
    while (j + 1 < knots.size() && knots[j + 1].t <= t) ++j;
    Vec2 p = knots[j].p;
    if (j + 1 < knots.size() && knots[j + 1].t > knots[j].t)
      p += (knots[j + 1].p - knots[j].p) * ((t - knots[j].t) / (knots[j + 1].t - knots[j].t));
    p += tremor * Vec2{std::sin(2 * kPi * f1 * t + p1), std::sin(2 * kPi * f2 * t + p2)};
    p += noise * Vec2{gauss(rng), gauss(rng)};
    if (pixel > 0) p = {std::round(p.x / pixel) * pixel, std::round(p.y / pixel) * pixel};
    p.y = std::max(0.0, p.y);
    stroke.push_back({p.x, p.y, t});
    if (t >= end) break;
  }
  scribble.motion.push_back(std::move(stroke));
  return scribble;
}

std::vector<Scribble> scribble_corpus(uint64_t seed, int count) {
  Rng rng(seed);
  std::vector<Scribble> corpus;
  for (int i = 0; i < count; ++i)
    corpus.push_back(draw_scribble(rng, kScribbleKinds[size_t(i) % kScribbleKinds.size()],
                                   kScribbleDevices[size_t(i / kScribbleKinds.size()) % kScribbleDevices.size()]));
  return corpus;
}

}  // namespace doodle::test
