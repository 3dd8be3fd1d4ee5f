// Doodle generator: each gesture is built as an ideal dense path, timed by a human-like speed law
// (slower where the path bends and at junctions), then sampled by a device and disturbed.
#include "doodle_generator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace doodle::test {
namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
double log_uniform(Rng& rng, double lo, double hi) { return std::exp(uniform(rng, std::log(lo), std::log(hi))); }
bool chance(Rng& rng, double p) { return uniform(rng, 0, 1) < p; }
double deg(double radians) { return radians * 180.0 / kPi; }
double rad(double degrees) { return degrees * kPi / 180.0; }

// Points spaced about `step` apart along a dense polyline.
std::vector<Vec2> resample(const std::vector<Vec2>& in, double step = 0.002) {
  std::vector<Vec2> out;
  if (in.empty()) return out;
  out.push_back(in.front());
  double carry = 0;
  for (size_t i = 1; i < in.size(); ++i) {
    Vec2 a = in[i - 1], b = in[i];
    double len = glm::length(b - a);
    double s = step - carry;
    while (s <= len) {
      out.push_back(a + (b - a) * (s / len));
      s += step;
    }
    carry = len - (s - step);
  }
  if (glm::length(out.back() - in.back()) > 1e-9) out.push_back(in.back());
  return out;
}

// y rising from y0 to the apex height at fraction alpha of the length, then down to y1;
// gamma < 1 makes the take-off and landing steeper.
std::vector<Vec2> arc(double length, double height, double alpha, double gamma, double y0, double y1) {
  std::vector<Vec2> out;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    double u = double(i) / n;
    double v = u < alpha ? 0.5 * u / alpha : 0.5 + 0.5 * (u - alpha) / (1 - alpha);
    double base = y0 + (y1 - y0) * u;
    double s = std::pow(std::max(0.0, std::sin(kPi * v)), gamma);
    out.push_back({length * u, base + (height - base) * s});
  }
  return out;
}

void append_line(std::vector<Vec2>& path, Vec2 to, double step = 0.001) {
  Vec2 from = path.back();
  int n = std::max(1, int(glm::length(to - from) / step));
  for (int i = 1; i <= n; ++i) path.push_back(from + (to - from) * (double(i) / n));
}

// Full loops inserted into `base` at index `entry`, each turning the given way (true: clockwise),
// the loops advancing `advance` metres each in +x; the rest of the base is shifted by the advance.
std::vector<Vec2> with_loops(const std::vector<Vec2>& base, size_t entry, const std::vector<bool>& clockwise,
                             double radius, double advance) {
  std::vector<Vec2> out(base.begin(), base.begin() + entry + 1);
  Vec2 e = base[entry];
  Vec2 tangent = glm::normalize(base[entry + 1] - base[entry - 1]);
  Vec2 left{-tangent.y, tangent.x};
  double shift = 0;
  for (bool cw : clockwise) {
    Vec2 start = e + Vec2{shift, 0};
    Vec2 centre = cw ? start - radius * left : start + radius * left;
    Vec2 r0 = start - centre;
    const int n = 720;
    for (int i = 1; i <= n; ++i) {
      double phi = 2 * kPi * i / n * (cw ? -1 : 1);
      Vec2 r{r0.x * std::cos(phi) - r0.y * std::sin(phi), r0.x * std::sin(phi) + r0.y * std::cos(phi)};
      out.push_back(centre + r + Vec2{advance * double(i) / n, 0});
    }
    shift += advance;
  }
  for (size_t i = entry + 1; i < base.size(); ++i) out.push_back(base[i] + Vec2{shift, 0});
  return out;
}

// A quadratic Bezier from p0 leaving at angle a0 and arriving at p1 at angle a1 (degrees).
bool bezier(std::vector<Vec2>& path, Vec2 p0, double a0, Vec2 p1, double a1) {
  Vec2 d0{std::cos(rad(a0)), std::sin(rad(a0))}, d1{std::cos(rad(a1)), std::sin(rad(a1))};
  // p0 + s d0 = p1 - u d1, i.e. s d0 + u d1 = p1 - p0
  double det = d0.x * d1.y - d1.x * d0.y;
  if (std::abs(det) < 1e-9) return false;
  Vec2 r = p1 - p0;
  double s = (r.x * d1.y - d1.x * r.y) / det;
  double u = (d0.x * r.y - d0.y * r.x) / det;
  if (s <= 0 || u <= 0) return false;
  Vec2 c = p0 + s * d0;
  const int n = 1000;
  for (int i = path.empty() ? 0 : 1; i <= n; ++i) {
    double q = double(i) / n;
    path.push_back((1 - q) * (1 - q) * p0 + 2 * q * (1 - q) * c + q * q * p1);
  }
  return true;
}

char straight_symbol(Vec2 d) {
  double angle = deg(std::atan2(std::abs(d.y), std::abs(d.x)));
  if (angle >= 60) return 'g';
  if (angle <= 30) return 'h';
  return d.x * d.y > 0 ? 'e' : 'f';
}

// A leg angle whose token is unambiguous: clear of the 30 and 60 degree borders.
bool clear_leg(double angle_deg) { return (angle_deg >= 36 && angle_deg <= 54) || (angle_deg >= 66 && angle_deg <= 86); }

// The ideal shape of one gesture, drawn forward from (0, y0) to (x_end, y1).
struct Shape {
  std::vector<Vec2> path;  // dense, 1-2 mm apart
  std::string word;        // the tokens it should give, drawn forward
  int rotations = 0, loops = 0;
};

Shape make_shape(Rng& rng, GestureKind kind, bool backward, double y0, double y1, const DoodleOptions& opt,
                 bool steep_ends) {
  const HumanScale& sc = opt.scale;
  Shape s;
  double gamma = steep_ends ? uniform(rng, 0.45, 0.55) : uniform(rng, 0.55, 0.9);
  auto walk_arc = [&](double alpha_lo, double alpha_hi) {
    double length = uniform(rng, 0.3, std::min(0.9, 0.9 * sc.d_maxstep));
    double height = uniform(rng, 0.08, std::min(0.3, sc.h_walk - 0.08));
    s.path = arc(length, height, uniform(rng, alpha_lo, alpha_hi), gamma, y0, y1);
    s.word = "ab";
  };
  auto jump_arc = [&](double lo_h, double hi_h, double lo_l, double hi_l) {
    double length = uniform(rng, lo_l, hi_l);
    double height = uniform(rng, std::max(lo_h, sc.h_walk + 0.1), hi_h);
    return arc(length, height, uniform(rng, 0.4, 0.6), gamma, y0, y1);
  };
  auto inverted_v = [&](double lo_h, double hi_h, double lo_l, double hi_l) {
    for (;;) {
      double length = uniform(rng, lo_l, hi_l), alpha = uniform(rng, 0.35, 0.65);
      double height = uniform(rng, lo_h, hi_h);
      double up = deg(std::atan2(height - y0, alpha * length)), down = deg(std::atan2(height - y1, (1 - alpha) * length));
      if (!clear_leg(up) || !clear_leg(down)) continue;
      Vec2 top{alpha * length, height}, end{length, y1};
      // A slightly rounded corner: the pen turns on a few millimetres.
      double round = uniform(rng, 0.0, 0.008);
      s.path = {{0, y0}};
      Vec2 d_up = glm::normalize(top - Vec2{0, y0}), d_down = glm::normalize(end - top);
      append_line(s.path, top - d_up * round);
      append_line(s.path, top + (d_down - d_up) * (round * 0.3));
      append_line(s.path, top + d_down * round);
      append_line(s.path, end);
      s.word = {straight_symbol(top - Vec2{0, y0}), straight_symbol(end - top)};
      return;
    }
  };
  auto up_down = [&](double lo_h, double hi_h) {
    double height = uniform(rng, lo_h, hi_h), cap = uniform(rng, 0.003, 0.006);
    double drift = uniform(rng, 0.0, 0.015);
    s.path = {{0, y0}};
    append_line(s.path, {0, height - cap});
    for (int i = 1; i <= 60; ++i) {
      double a = kPi - kPi * i / 60;
      s.path.push_back(Vec2{cap, height - cap} + cap * Vec2{std::cos(a), std::sin(a)});
    }
    append_line(s.path, {2 * cap + drift, y1});
    s.word = "gg";
  };
  auto ground = [&](double lo, double hi) {
    double length = uniform(rng, lo, hi), sag = uniform(rng, -0.004, 0.004);
    s.path.clear();
    for (int i = 0; i <= 1000; ++i) {
      double u = i / 1000.0;
      s.path.push_back({length * u, y0 + (y1 - y0) * u + sag * std::sin(kPi * u)});
    }
    s.word = "h";
  };
  auto flip = [&](std::vector<bool> clockwise_world, double lo_h, double hi_h, double lo_l, double hi_l, double lo_r,
                  double hi_r) {
    std::vector<Vec2> base = jump_arc(lo_h, hi_h, lo_l, hi_l);
    double height = 0;
    for (const Vec2& p : base) height = std::max(height, p.y);
    double radius = uniform(rng, lo_r, std::min(hi_r, 0.3 * height));
    double advance = uniform(rng, 0.2, 0.6) * radius;
    // The loops start on the rising side, in its upper half, so that the pen rises again after
    // them (the loop top is the highest point).
    double entry_y = y0 + uniform(rng, 0.5, 0.7) * (height - y0);
    size_t entry = 1;
    while (entry + 2 < base.size() && base[entry].y < entry_y) ++entry;
    std::vector<bool> clockwise;
    for (bool cw : clockwise_world) clockwise.push_back(backward ? !cw : cw);  // mirrored later
    s.path = with_loops(base, entry, clockwise, radius, advance);
    s.loops = int(clockwise.size());
    s.word = "a";
    for (size_t i = 0; i < clockwise.size(); ++i) s.word += "ba";
    s.word += "b";
  };
  int loops = opt.loops > 0 ? opt.loops : std::uniform_int_distribution<int>(1, 3)(rng);
  switch (kind) {
    case GestureKind::walk: walk_arc(0.42, 0.58); break;
    case GestureKind::tiptoe: walk_arc(0.15, 0.27); break;
    case GestureKind::stomp_walk: walk_arc(0.73, 0.85); break;
    case GestureKind::stiff_walk: inverted_v(0.08, std::min(0.3, sc.h_walk - 0.08), 0.3, 0.9 * sc.d_maxstep); break;
    case GestureKind::hop: inverted_v(sc.h_walk + 0.12, 1.3, 0.3, 1.5); break;
    case GestureKind::moonwalk: {
      std::vector<Vec2> base = arc(uniform(rng, 0.35, 0.9), uniform(rng, 0.12, 0.2), uniform(rng, 0.4, 0.6), gamma, y0, y1);
      double radius = uniform(rng, 0.035, 0.06);
      double height = 0;
      for (const Vec2& p : base) height = std::max(height, p.y);
      double entry_y = y0 + uniform(rng, 0.4, 0.6) * (height - y0);
      size_t entry = 1;
      while (entry + 2 < base.size() && base[entry].y < entry_y) ++entry;
      s.path = with_loops(base, entry, {chance(rng, 0.5)}, radius, uniform(rng, 0.2, 0.6) * radius);
      s.loops = 1;
      s.word = "abab";
      break;
    }
    case GestureKind::shuffle: ground(0.2, 0.85 * sc.d_maxstep); break;
    case GestureKind::slide: ground(1.15 * sc.d_maxstep, 2.5); break;
    case GestureKind::stomp_in_place: up_down(0.1, std::min(0.3, sc.h_walk - 0.08)); break;
    case GestureKind::tuck_jump: up_down(sc.h_walk + 0.15, 1.3); break;
    case GestureKind::jump:
    case GestureKind::leap:
      s.path = jump_arc(0.5, 1.5, 0.5, 2.5);
      s.word = "ab";
      break;
    case GestureKind::front_flip:
    case GestureKind::back_flip:
      flip(std::vector<bool>(size_t(loops), kind == GestureKind::front_flip), 0.6, 1.5, 0.8, 2.5, 0.12, 0.3);
      s.rotations = loops;
      break;
    case GestureKind::flip_twist: {
      bool first_cw = chance(rng, 0.5);
      flip({first_cw, !first_cw}, 0.7, 1.5, 0.9, 2.5, 0.12, 0.25);
      s.rotations = 1;
      break;
    }
    case GestureKind::butterfly: {
      for (;;) {
        double height = uniform(rng, std::max(0.6, sc.h_walk + 0.2), 1.4);
        // The flat top covers 45-60 % of the length (docs/vocabulary.md: at least flat_top_fraction).
        double rise = uniform(rng, 0.25, 0.6), fall = uniform(rng, 0.25, 0.6);
        double top = (rise + fall) * uniform(rng, 0.82, 1.5);
        double chord_up = deg(std::atan2(height - y0, rise)), chord_down = deg(std::atan2(height - y1, fall));
        double leave = std::min(88.0, chord_up + uniform(rng, 12, 25)), arrive = chord_up - uniform(rng, 15, 30);
        double leave2 = chord_down - uniform(rng, 15, 30), land = std::min(88.0, chord_down + uniform(rng, 12, 25));
        if (arrive < 45 || leave2 < 45) continue;
        s.path.clear();
        if (!bezier(s.path, {0, y0}, leave, {rise, height}, arrive)) continue;
        append_line(s.path, {rise + top, height});
        std::vector<Vec2> down;
        if (!bezier(down, {rise + top, height}, -leave2, {rise + top + fall, y1}, -land)) continue;
        s.path.insert(s.path.end(), down.begin() + 1, down.end());
        s.word = "ahb";
        break;
      }
      break;
    }
    case GestureKind::front_handspring: {
      // An "m": two arcs meeting at a dip well above the ground, the hands' place.
      double length = uniform(rng, 0.8, 2.2), split = uniform(rng, 0.42, 0.58);
      double h1 = uniform(rng, std::max(0.6, sc.h_walk + 0.2), 1.4), h2 = h1 * uniform(rng, 0.85, 1.15);
      double dip = std::min(h1, h2) * uniform(rng, 0.5, 0.8);
      s.path = arc(split * length, h1, uniform(rng, 0.45, 0.6), gamma, y0, dip);
      std::vector<Vec2> second = arc((1 - split) * length, h2, uniform(rng, 0.4, 0.55), gamma, dip, y1);
      for (size_t i = 1; i < second.size(); ++i) s.path.push_back(second[i] + Vec2{split * length, 0});
      s.word = "abab";
      s.rotations = 1;
      break;
    }
    case GestureKind::stand: break;
  }
  return s;
}

// One pen position at one time.
struct Knot {
  Vec2 p;
  double t;
};

struct Noise {
  double a1, f1, p1, a2, f2, p2, q1, q2;  // wobble: two sinusoids per axis
};

}  // namespace

const char* gesture_name(GestureKind kind) {
  switch (kind) {
    case GestureKind::walk: return "walk";
    case GestureKind::tiptoe: return "tiptoe";
    case GestureKind::stomp_walk: return "stomp_walk";
    case GestureKind::stiff_walk: return "stiff_walk";
    case GestureKind::moonwalk: return "moonwalk";
    case GestureKind::shuffle: return "shuffle";
    case GestureKind::slide: return "slide";
    case GestureKind::stomp_in_place: return "stomp_in_place";
    case GestureKind::tuck_jump: return "tuck_jump";
    case GestureKind::hop: return "hop";
    case GestureKind::jump: return "jump";
    case GestureKind::leap: return "leap";
    case GestureKind::front_flip: return "front_flip";
    case GestureKind::back_flip: return "back_flip";
    case GestureKind::flip_twist: return "flip_twist";
    case GestureKind::butterfly: return "butterfly";
    case GestureKind::front_handspring: return "front_handspring";
    case GestureKind::stand: return "stand";
  }
  return "?";
}

bool has_backward_variant(GestureKind kind) {
  switch (kind) {
    case GestureKind::stomp_in_place:
    case GestureKind::tuck_jump:
    case GestureKind::flip_twist:
    case GestureKind::butterfly:
    case GestureKind::stand: return false;
    default: return true;
  }
}

bool is_walking_step(GestureKind kind) {
  return kind == GestureKind::walk || kind == GestureKind::tiptoe || kind == GestureKind::stomp_walk ||
         kind == GestureKind::stiff_walk || kind == GestureKind::moonwalk;
}

const char* profile_name(InputProfile profile) {
  switch (profile) {
    case InputProfile::tablet: return "tablet";
    case InputProfile::mouse: return "mouse";
    case InputProfile::shaky: return "shaky";
    case InputProfile::hesitant: return "hesitant";
    case InputProfile::hovering: return "hovering";
    case InputProfile::lifted: return "lifted";
    case InputProfile::everything: return "everything";
  }
  return "?";
}

InputConditions conditions_for(InputProfile profile) {
  InputConditions c;
  switch (profile) {
    case InputProfile::tablet: c.rate_hz = 200; c.jitter = 0.0002; break;
    case InputProfile::mouse: c.rate_hz = 60; c.pixel = 0.003; c.pixel_max = 0.006; break;
    case InputProfile::shaky: c.rate_hz = 120; c.wobble = 0.003; c.jitter = 0.0007; break;
    case InputProfile::hesitant: c.rate_hz = 120; c.jitter = 0.0003; c.hesitation_probability = 0.7; break;
    case InputProfile::hovering: c.rate_hz = 120; c.jitter = 0.0003; c.hover_max = 0.05; break;
    case InputProfile::lifted: c.rate_hz = 120; c.jitter = 0.0003; c.lift_probability = 0.5; break;
    case InputProfile::everything:
      c.rate_hz = 60; c.pixel = 0.003; c.pixel_max = 0.005; c.wobble = 0.002; c.hesitation_probability = 0.3;
      c.hover_max = 0.05; c.lift_probability = 0.25;
      break;
  }
  return c;
}

std::string GeneratedDoodle::words() const {
  std::string out;
  for (const auto& g : gestures) {
    if (!out.empty()) out += ' ';
    out += g.word.empty() ? "." : g.word;
  }
  return out;
}

GeneratedDoodle draw_gestures(Rng& rng, const std::vector<std::pair<GestureKind, Direction>>& list,
                              const DoodleOptions& options) {
  InputConditions in = options.conditions ? *options.conditions : conditions_for(options.profile);
  GeneratedDoodle doodle;
  doodle.profile = options.profile;
  auto junction_y = [&] { return in.hover_max > 0 ? uniform(rng, 0.01, in.hover_max) : 0.0; };
  auto is_ground = [](GestureKind k) { return k == GestureKind::shuffle || k == GestureKind::slide; };
  auto is_straight_start = [&](GestureKind k) {
    return is_ground(k);
  };

  std::vector<std::vector<Knot>> strokes(1);
  double t = 0, x = 0, y = junction_y();
  strokes.back().push_back({{x, y}, t});
  std::optional<GestureKind> previous;  // the last drawn gesture (not stand)
  bool after_stand = true;

  auto stop = [&](double seconds) {  // the pen rests where it is
    t += seconds;
    strokes.back().push_back({{x, y}, t});
  };
  auto lift = [&](double seconds, double new_y) {
    t += seconds;
    x += uniform(rng, -0.004, 0.004);
    y = new_y;
    strokes.emplace_back();
    strokes.back().push_back({{x, y}, t});
  };

  for (size_t gi = 0; gi < list.size(); ++gi) {
    GestureKind kind = list[gi].first;
    Direction dir = list[gi].second == Direction::backward && has_backward_variant(kind) ? Direction::backward
                                                                                          : Direction::forward;
    ExpectedGesture g;
    g.kind = kind;
    if (kind == GestureKind::stand) {
      double seconds = uniform(rng, options.scale.stand_pause + 0.1, options.scale.stand_pause + 0.7);
      g.type = "stand";
      g.direction = Direction::none;
      g.t0 = t;
      if (in.lift_probability > 0 && chance(rng, 0.5)) lift(seconds, junction_y());
      else stop(seconds);
      g.t1 = t;
      g.start = g.end = {x, 0};
      doodle.gestures.push_back(g);
      after_stand = true;
      continue;
    }
    // The junction before this gesture.
    if (!doodle.gestures.empty() && doodle.gestures.back().kind != GestureKind::stand) {
      bool ground_after_ground = previous && is_ground(*previous) && is_ground(kind);
      if (in.lift_probability > 0 && chance(rng, in.lift_probability)) {
        lift(uniform(rng, 0.06, 0.35), y);
      } else if (ground_after_ground) {
        stop(uniform(rng, 0.18, 0.4));  // two strokes along the ground need a pause between them
      } else if (chance(rng, in.hesitation_probability)) {
        stop(uniform(rng, 0.05, 0.3));
      }
    }
    bool next_ground = gi + 1 < list.size() && is_ground(list[gi + 1].first);
    bool steep = (previous && is_straight_start(*previous)) || next_ground;
    double y1 = junction_y();
    bool backward = dir == Direction::backward;
    Shape shape = make_shape(rng, kind, backward, y, y1, options, steep);

    // Type and direction as recognition should report them.
    if (kind == GestureKind::jump || kind == GestureKind::leap)
      g.type = (!after_stand && previous && (is_walking_step(*previous) || *previous == GestureKind::leap)) ? "leap" : "jump";
    else
      g.type = gesture_name(kind);
    g.direction = (kind == GestureKind::stomp_in_place || kind == GestureKind::tuck_jump) ? Direction::none : dir;
    g.rotations = shape.rotations;
    g.loops = shape.loops;
    g.word = shape.word;
    if (backward) {
      for (char& c : g.word) c = c == 'e' ? 'f' : c == 'f' ? 'e' : c;
    }

    // Place, mirror and time the path.
    std::vector<Vec2> path = resample(shape.path);
    for (Vec2& p : path) p = {x + (backward ? -p.x : p.x), p.y};
    path.front() = {x, y};
    double length = 0;
    std::vector<double> s(path.size(), 0.0);
    for (size_t i = 1; i < path.size(); ++i) s[i] = length += glm::length(path[i] - path[i - 1]);
    double peak = std::min(log_uniform(rng, 0.5, 4.0), length / 0.2);
    // The speed law: v ~ R^(1/3) (slower where the path bends, so at the top of arcs), much
    // slower into and out of corners, and slower near the junctions.
    const size_t w = 5;  // +-1 cm of the 2 mm path
    std::vector<double> v(path.size()), turn(path.size(), 0.0);
    for (size_t i = w; i + w < path.size(); ++i) {
      Vec2 d0 = path[i] - path[i - w], d1 = path[i + w] - path[i];
      turn[i] = std::abs(std::atan2(d0.x * d1.y - d0.y * d1.x, glm::dot(d0, d1)));
    }
    std::vector<double> corner_distance(path.size(), 1e9);
    for (size_t i = 1; i + 1 < path.size(); ++i) {
      if (turn[i] < rad(25) || turn[i] < turn[i - 1] || turn[i] < turn[i + 1]) continue;
      for (size_t j = 0; j < path.size(); ++j) corner_distance[j] = std::min(corner_distance[j], std::abs(s[j] - s[i]));
    }
    for (size_t i = 0; i < path.size(); ++i) {
      size_t a = i >= w ? i - w : 0, b = std::min(path.size() - 1, i + w);
      double radius = turn[i] > 1e-6 ? (s[b] - s[a]) / turn[i] : 1e9;
      double bend = std::clamp(std::cbrt(radius / 0.6), 0.2, 1.0);
      double corner = 0.12 + 0.88 * std::clamp(corner_distance[i] / 0.05, 0.0, 1.0);
      double edge = std::min(s[i], length - s[i]);
      double ends = 0.25 + 0.75 * std::clamp(edge / 0.06, 0.0, 1.0);
      v[i] = peak * bend * std::min(corner, ends);
    }
    g.t0 = t;
    g.start = {x, 0};
    double height = 0;
    for (size_t i = 1; i < path.size(); ++i) {
      t += (s[i] - s[i - 1]) / (0.5 * (v[i] + v[i - 1]));
      strokes.back().push_back({path[i], t});
      height = std::max(height, path[i].y);
    }
    x = path.back().x;
    y = path.back().y;
    g.t1 = t;
    g.end = {x, 0};
    g.height = height;
    doodle.gestures.push_back(g);
    previous = kind;
    after_stand = false;
  }

  // Sample each stroke at the device rate and disturb it.
  double pixel = in.pixel_max > in.pixel ? uniform(rng, in.pixel, in.pixel_max) : in.pixel;
  Noise noise{uniform(rng, 0.5, 0.7), uniform(rng, 3, 7), uniform(rng, 0, 6.3), uniform(rng, 0.3, 0.5),
              uniform(rng, 3, 7), uniform(rng, 0, 6.3), uniform(rng, 0, 6.3), uniform(rng, 0, 6.3)};
  std::normal_distribution<double> gauss(0.0, 1.0);
  double period = 1.0 / in.rate_hz;
  double last_t = 0;
  for (const auto& knots : strokes) {
    if (knots.empty()) continue;
    TimedStroke stroke;
    double t0 = knots.front().t, t1 = knots.back().t;
    size_t j = 0;
    auto emit = [&](double ts) {
      while (j + 1 < knots.size() && knots[j + 1].t <= ts) ++j;
      Vec2 p = knots[j].p;
      if (j + 1 < knots.size() && knots[j + 1].t > knots[j].t)
        p += (knots[j + 1].p - knots[j].p) * ((ts - knots[j].t) / (knots[j + 1].t - knots[j].t));
      if (in.wobble > 0) {
        double w = in.wobble;
        p.x += w * (noise.a1 * std::sin(2 * kPi * noise.f1 * ts + noise.p1) + noise.a2 * std::sin(2 * kPi * noise.f2 * ts + noise.p2));
        p.y += w * (noise.a1 * std::sin(2 * kPi * noise.f2 * ts + noise.q1) + noise.a2 * std::sin(2 * kPi * noise.f1 * ts + noise.q2));
      }
      if (in.jitter > 0) p += in.jitter * Vec2{gauss(rng), gauss(rng)};
      if (pixel > 0) p = {std::round(p.x / pixel) * pixel, std::round(p.y / pixel) * pixel};
      ts = std::max(ts, last_t);
      last_t = ts;
      stroke.push_back({p.x, p.y, ts});
    };
    for (double ts = t0; ts < t1; ts += period) emit(ts);
    emit(t1);
    doodle.motion.push_back(std::move(stroke));
  }
  return doodle;
}

GeneratedDoodle generate_doodle(Rng& rng, const DoodleOptions& options) {
  std::vector<GestureKind> kinds = options.kinds;
  if (kinds.empty()) kinds.assign(kGestureKinds.begin(), kGestureKinds.end());
  std::vector<std::pair<GestureKind, Direction>> list;
  while (list.size() < options.gestures) {
    GestureKind k = kinds[std::uniform_int_distribution<size_t>(0, kinds.size() - 1)(rng)];
    if (k == GestureKind::stand && (list.empty() || list.back().first == GestureKind::stand)) {
      if (kinds.size() == 1) { list.push_back({k, Direction::none}); continue; }
      continue;  // a stand follows something drawn
    }
    Direction d = has_backward_variant(k) && chance(rng, options.backward_probability) ? Direction::backward
                                                                                        : Direction::forward;
    list.push_back({k, k == GestureKind::stand ? Direction::none : d});
  }
  return draw_gestures(rng, list, options);
}

GeneratedDoodle draw_gesture(Rng& rng, GestureKind kind, Direction direction, const DoodleOptions& options) {
  return draw_gestures(rng, {{kind, direction}}, options);
}

std::vector<std::string> words_by_gesture(const GeneratedDoodle& doodle, const std::vector<Token>& tokens) {
  std::vector<std::string> words(doodle.gestures.size());
  if (doodle.gestures.empty()) return words;
  for (const Token& token : tokens) {
    double mid = 0.5 * (token.t0 + token.t1);
    size_t best = 0;
    double best_distance = 1e300;
    for (size_t i = 0; i < doodle.gestures.size(); ++i) {
      const auto& g = doodle.gestures[i];
      double d = mid < g.t0 ? g.t0 - mid : mid > g.t1 ? mid - g.t1 : 0.0;
      if (g.kind == GestureKind::stand) d += 1e-3;  // a token inside a stand still belongs to a drawing
      if (d < best_distance) { best_distance = d; best = i; }
    }
    words[best] += token.symbol;
  }
  return words;
}

}  // namespace doodle::test
