// Generated character sketches: a random skeleton (pose and proportions), each link drawn as a
// noisy outline around its bone, links shuffled, annotations after them; and the failure cases.
#include "character_generator.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace doodle::test {

namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
bool chance(std::mt19937_64& rng, double p) { return uniform(rng, 0, 1) < p; }
double gaussian(std::mt19937_64& rng, double sigma) { return std::normal_distribution<double>(0, sigma)(rng); }
Vec2 direction(double degrees) { return {std::cos(degrees * kPi / 180), std::sin(degrees * kPi / 180)}; }
Vec2 left_of(Vec2 d) { return {-d.y, d.x}; }

// A bump of surface detail (nose, thumb, belly): pushed out of the outline near a point given in
// the link's frame (x along a->b from the centre, y to the left), Gaussian along the outline.
struct Bump {
  Vec2 local_target;
  double amplitude;  // fraction of the half-width
  double sigma;      // fraction of the outline's length
};

struct LinkPlan {
  LinkLabel label;
  Vec2 a, b;  // the outline reaches from a to b along the bone
  double half_width;
  int shape;
  std::vector<Bump> bumps;
};

struct Figure {
  CharacterKind kind;
  std::vector<LinkPlan> links;  // in label order: head, torso, [upper_arm, lower_arm,] upper_leg, lower_leg, foot
  std::map<std::string, Vec2> joints;
  double height = 0, hip_height = 0;
  std::string description;
};

// A point of the unit-parameter outline (u in [0, 1) once around) in the link frame, and the
// outward direction there.
void shape_point(int shape, double h, double w, double u, Vec2* point, Vec2* outward) {
  double theta = 2 * kPi * u;
  double c = std::cos(theta), s = std::sin(theta);
  if (shape == 1 && h > w) {
    // Capsule by arc length: top side, front cap, bottom side, back cap.
    double side = 2 * (h - w), cap = kPi * w, perimeter = 2 * side + 2 * cap;
    double t = std::fmod(u, 1.0) * perimeter;
    if (t < cap / 2 + 0) {  // first half of the front cap, starting at its tip
      double a = t / w;
      *point = {h - w + w * std::cos(a), w * std::sin(a)};
      *outward = {std::cos(a), std::sin(a)};
    } else if (t < cap / 2 + side) {
      double x = (h - w) - (t - cap / 2);
      *point = {x, w};
      *outward = {0, 1};
    } else if (t < cap / 2 + side + cap) {
      double a = kPi / 2 + (t - cap / 2 - side) / w;
      *point = {-(h - w) + w * std::cos(a), w * std::sin(a)};
      *outward = {std::cos(a), std::sin(a)};
    } else if (t < cap / 2 + 2 * side + cap) {
      double x = -(h - w) + (t - cap / 2 - side - cap);
      *point = {x, -w};
      *outward = {0, -1};
    } else {
      double a = -kPi / 2 + (t - cap / 2 - 2 * side - cap) / w;
      *point = {h - w + w * std::cos(a), w * std::sin(a)};
      *outward = {std::cos(a), std::sin(a)};
    }
    return;
  }
  if (shape == 2) {  // box-like superellipse, exponent 4
    auto signed_root = [](double v) { return v < 0 ? -std::sqrt(-v) : std::sqrt(v); };
    *point = {h * signed_root(c), w * signed_root(s)};
  } else {
    *point = {h * c, w * s};
  }
  Vec2 n{point->x / (h * h), point->y / (w * w)};
  *outward = glm::length(n) > 0 ? glm::normalize(n) : Vec2{1, 0};
}

Polyline draw_outline(std::mt19937_64& rng, const LinkPlan& plan, int points, double jitter, double wobble) {
  Vec2 centre = 0.5 * (plan.a + plan.b);
  Vec2 axis = plan.b - plan.a;
  double h = 0.5 * glm::length(axis);
  Vec2 along = h > 0 ? axis / (2 * h) : Vec2{1, 0};
  Vec2 side = left_of(along);
  double w = plan.half_width;
  // Where each bump sits on the outline: the parameter nearest its target.
  std::vector<double> bump_u;
  for (const Bump& bump : plan.bumps) {
    double best = 0, best_d = 1e300;
    for (int k = 0; k < 400; ++k) {
      Vec2 p, n;
      shape_point(plan.shape, h, w, k / 400.0, &p, &n);
      double d = glm::length(p - bump.local_target);
      if (d < best_d) {
        best_d = d;
        best = k / 400.0;
      }
    }
    bump_u.push_back(best);
  }
  double start = uniform(rng, 0, 1);
  double span = uniform(rng, 0.94, 1.04);  // closed-ish: a small gap or overlap where it ends
  double sense = chance(rng, 0.5) ? 1 : -1;
  double wobble_phase = uniform(rng, 0, 2 * kPi), wobble_cycles = chance(rng, 0.5) ? 2 : 3;
  Polyline outline;
  for (int i = 0; i < points; ++i) {
    double u = start + sense * span * i / (points - 1);
    u -= std::floor(u);
    Vec2 p, n;
    shape_point(plan.shape, h, w, u, &p, &n);
    double push = w * wobble * std::sin(2 * kPi * wobble_cycles * u + wobble_phase);
    for (size_t k = 0; k < plan.bumps.size(); ++k) {
      double du = std::abs(u - bump_u[k]);
      du = std::min(du, 1 - du);
      push += w * plan.bumps[k].amplitude * std::exp(-0.5 * std::pow(du / plan.bumps[k].sigma, 2));
    }
    p += push * n;
    Vec2 world = centre + p.x * along + p.y * side;
    outline.push_back(world + Vec2{gaussian(rng, jitter), gaussian(rng, jitter)});
  }
  return outline;
}

// Extension of a link's outline past one of its joints: negative leaves a gap.
double joint_extension(std::mt19937_64& rng, const CharacterGeneratorOptions& o, double height) {
  return uniform(rng, -0.5 * o.max_gap_fraction, o.max_overlap_fraction) * height;
}

int pick_shape(std::mt19937_64& rng, const CharacterGeneratorOptions& o) {
  if (chance(rng, o.box_probability)) return 2;
  return chance(rng, o.capsule_probability) ? 1 : 0;
}

// Standing proportions: the five lengths stacked from the ground to the top of the head, each
// drawn from its range of fractions and scaled to a random height (short legs, long torsos...).
struct Stature {
  double foot_half, lower_leg, upper_leg, torso, head, height;
};
struct StatureRanges {
  double foot_half[2], lower_leg[2], upper_leg[2], torso[2], head[2];
};
Stature sample_stature(std::mt19937_64& rng, const StatureRanges& r) {
  Stature s{uniform(rng, r.foot_half[0], r.foot_half[1]), uniform(rng, r.lower_leg[0], r.lower_leg[1]),
            uniform(rng, r.upper_leg[0], r.upper_leg[1]), uniform(rng, r.torso[0], r.torso[1]),
            uniform(rng, r.head[0], r.head[1]), uniform(rng, 0.8, 2.4)};
  double k = s.height / (s.foot_half + s.lower_leg + s.upper_leg + s.torso + s.head);
  s.foot_half *= k, s.lower_leg *= k, s.upper_leg *= k, s.torso *= k, s.head *= k;
  return s;
}

// A link's outline reaching from a (ext_a before it) to b (ext_b past it) along the bone.
LinkPlan plan_link(std::mt19937_64& rng, const CharacterGeneratorOptions& o, LinkLabel label, Vec2 a, Vec2 b,
                   double ext_a, double ext_b, double half_width) {
  Vec2 d = glm::normalize(b - a);
  return LinkPlan{label, a - ext_a * d, b + ext_b * d, half_width, pick_shape(rng, o), {}};
}

enum class ArmMode { raised, parallel, hand_on_head };

Figure build_human(std::mt19937_64& rng, const CharacterGeneratorOptions& o, ArmMode arm_mode) {
  Figure f;
  f.kind = CharacterKind::human;
  const Stature st = sample_stature(rng, {{0.025, 0.04}, {0.20, 0.27}, {0.20, 0.28}, {0.25, 0.36}, {0.12, 0.16}});
  const double H = st.height, foot_half = st.foot_half, lower_leg = st.lower_leg, upper_leg = st.upper_leg,
               torso = st.torso, head = st.head;
  double upper_arm = uniform(rng, 0.15, 0.19) * H, lower_arm = uniform(rng, 0.14, 0.18) * H;
  double foot = uniform(rng, 0.10, 0.14) * H, heel = uniform(rng, 0.02, 0.035) * H;
  f.height = H;
  f.hip_height = foot_half + lower_leg + upper_leg;

  double torso_deg = 90 + uniform(rng, -20, 20);
  double head_deg = torso_deg + uniform(rng, -25, 25);
  // A human knee bends backwards; an ankle keeps the foot roughly across the shin, toes forward.
  double thigh_deg = 0, shin_deg = 0, foot_deg = 0;
  do {
    thigh_deg = -90 + uniform(rng, -35, 35);
    shin_deg = thigh_deg - uniform(rng, 0, 60);
    foot_deg = uniform(rng, -15, 20);
  } while (foot_deg - shin_deg < 60 || foot_deg - shin_deg > 130);
  double upper_arm_deg = 0, lower_arm_deg = 0;
  double shoulder_fraction = uniform(rng, 0.80, 0.92);
  Vec2 hip{0, 0};
  Vec2 dt = direction(torso_deg);
  Vec2 neck = hip + torso * dt, shoulder = hip + shoulder_fraction * torso * dt;
  Vec2 head_top = neck + head * direction(head_deg);
  double head_w = uniform(rng, 0.045, 0.055) * H;
  std::string arm_text;
  if (arm_mode == ArmMode::raised) {
    // Raised away from the torso: forward (mostly) or backward, the elbow bending forward.
    double down = torso_deg - 180;
    bool backward = chance(rng, 0.2);
    upper_arm_deg = backward ? down - uniform(rng, 45, 90) : down + uniform(rng, 50, 150);
    lower_arm_deg = upper_arm_deg + uniform(rng, 0, backward ? 60 : 100);
    arm_text = backward ? "arm raised backward" : "arm raised forward";
  } else if (arm_mode == ArmMode::parallel) {
    upper_arm_deg = torso_deg - 180 + uniform(rng, -8, 8);
    lower_arm_deg = upper_arm_deg + uniform(rng, 0, 10);
    arm_text = "arm hanging along the torso";
  } else {
    // The hand reaches a point of the head: two-link reach with the elbow out in front.
    Vec2 head_centre = 0.5 * (neck + head_top);
    Vec2 target = head_centre + uniform(rng, 0.0, 0.6) * head_w * direction(head_deg - 90) +
                  uniform(rng, -0.3, 0.3) * head * direction(head_deg);
    Vec2 to_target = target - shoulder;
    double d = glm::length(to_target);
    double reach = upper_arm + lower_arm;
    if (d > 0.95 * reach) {  // stretch the arm so that it can touch
      double s = d / (0.8 * reach);
      upper_arm *= s, lower_arm *= s;
    } else if (d < std::abs(upper_arm - lower_arm) * 1.1) {
      lower_arm = upper_arm * 0.9;
    }
    double cos_shoulder = std::clamp((upper_arm * upper_arm + d * d - lower_arm * lower_arm) / (2 * upper_arm * d), -1.0, 1.0);
    double base = std::atan2(to_target.y, to_target.x) * 180 / kPi;
    double bend = std::acos(cos_shoulder) * 180 / kPi;
    // Of the two elbow positions, the one farther forward (+x).
    double option_a = base + bend, option_b = base - bend;
    upper_arm_deg = direction(option_a).x >= direction(option_b).x ? option_a : option_b;
    Vec2 elbow = shoulder + upper_arm * direction(upper_arm_deg);
    Vec2 to_hand = target - elbow;
    lower_arm_deg = std::atan2(to_hand.y, to_hand.x) * 180 / kPi;
    lower_arm = glm::length(to_hand);
    arm_text = "hand touching the head";
  }
  Vec2 elbow = shoulder + upper_arm * direction(upper_arm_deg);
  Vec2 wrist = elbow + lower_arm * direction(lower_arm_deg);
  Vec2 knee = hip + upper_leg * direction(thigh_deg);
  Vec2 ankle = knee + lower_leg * direction(shin_deg);
  Vec2 toe = ankle + foot * direction(foot_deg);
  Vec2 heel_point = ankle - heel * direction(foot_deg);

  auto ext = [&] { return joint_extension(rng, o, H); };
  auto link = [&](LinkLabel label, Vec2 a, Vec2 b, double ext_a, double ext_b, double w) {
    return plan_link(rng, o, label, a, b, ext_a, ext_b, w);
  };
  LinkPlan head_link = link(LinkLabel::head, neck, head_top, ext(), 0, head_w);
  LinkPlan torso_link = link(LinkLabel::torso, hip, neck, ext(), ext(), uniform(rng, 0.06, 0.085) * H);
  LinkPlan upper_arm_link = link(LinkLabel::upper_arm, shoulder, elbow, ext(), ext(), uniform(rng, 0.025, 0.035) * H);
  LinkPlan lower_arm_link = link(LinkLabel::lower_arm, elbow, wrist, ext(), 0, uniform(rng, 0.021, 0.028) * H);
  LinkPlan upper_leg_link = link(LinkLabel::upper_leg, hip, knee, ext(), ext(), uniform(rng, 0.035, 0.05) * H);
  // The shin may reach into the foot but not through its sole.
  double shin_ankle_ext = std::min(ext(), 0.6 * foot_half);
  LinkPlan lower_leg_link = link(LinkLabel::lower_leg, knee, ankle, ext(), shin_ankle_ext, uniform(rng, 0.028, 0.04) * H);
  LinkPlan foot_link = link(LinkLabel::foot, heel_point, toe, 0, 0, foot_half);
  std::ostringstream text;
  text.precision(3);
  if (chance(rng, o.detail_probability)) {
    double h = 0.5 * glm::length(head_link.b - head_link.a);
    head_link.bumps.push_back({{0.1 * h, -head_w}, uniform(rng, 0.25, 0.45), 0.03});
    text << "nose, ";
  }
  if (chance(rng, o.detail_probability)) {
    double h = 0.5 * glm::length(lower_arm_link.b - lower_arm_link.a);
    lower_arm_link.bumps.push_back({{0.7 * h, lower_arm_link.half_width}, uniform(rng, 0.4, 0.6), 0.02});
    text << "thumb, ";
  }
  if (chance(rng, o.detail_probability)) {
    double h = 0.5 * glm::length(torso_link.b - torso_link.a);
    torso_link.bumps.push_back({{-0.25 * h, -torso_link.half_width}, uniform(rng, 0.25, 0.4), 0.08});
    text << "belly, ";
  }
  f.links = {head_link, torso_link, upper_arm_link, lower_arm_link, upper_leg_link, lower_leg_link, foot_link};
  f.joints = {{"neck", neck}, {"shoulder", shoulder}, {"elbow", elbow},   {"hip", hip},   {"knee", knee},
              {"ankle", ankle}, {"head_top", head_top}, {"wrist", wrist}, {"toe", toe}};
  text << "human H=" << H << " torso " << torso_deg << " deg, head " << head_deg << ", " << arm_text << " (upper "
       << upper_arm_deg << ", lower " << lower_arm_deg << "), thigh " << thigh_deg << ", shin " << shin_deg
       << ", foot " << foot_deg;
  f.description = text.str();
  return f;
}

Figure build_mechbot(std::mt19937_64& rng, const CharacterGeneratorOptions& o) {
  Figure f;
  f.kind = CharacterKind::mechbot;
  const Stature st = sample_stature(rng, {{0.025, 0.04}, {0.20, 0.28}, {0.20, 0.28}, {0.24, 0.32}, {0.17, 0.22}});
  const double H = st.height, foot_half = st.foot_half, lower_leg = st.lower_leg, upper_leg = st.upper_leg,
               torso = st.torso, head = st.head;
  double foot = uniform(rng, 0.12, 0.17) * H, heel = uniform(rng, 0.03, 0.05) * H;
  f.height = H;
  f.hip_height = foot_half + lower_leg + upper_leg;
  double torso_deg = 90 + uniform(rng, -12, 12);
  double head_deg = torso_deg + uniform(rng, -15, 15);
  double thigh_deg = 0, shin_deg = 0, foot_deg = 0;
  do {
    thigh_deg = -90 - uniform(rng, 5, 35);        // knee behind the hip ...
    shin_deg = thigh_deg + uniform(rng, 15, 70);  // ... bending the other way
    foot_deg = uniform(rng, -10, 15);
  } while (foot_deg - shin_deg < 55 || foot_deg - shin_deg > 130);
  Vec2 hip{0, 0};
  Vec2 neck = hip + torso * direction(torso_deg);
  Vec2 head_top = neck + head * direction(head_deg);
  Vec2 knee = hip + upper_leg * direction(thigh_deg);
  Vec2 ankle = knee + lower_leg * direction(shin_deg);
  Vec2 toe = ankle + foot * direction(foot_deg);
  Vec2 heel_point = ankle - heel * direction(foot_deg);
  auto ext = [&] { return joint_extension(rng, o, H); };
  auto link = [&](LinkLabel label, Vec2 a, Vec2 b, double ext_a, double ext_b, double w) {
    return plan_link(rng, o, label, a, b, ext_a, ext_b, w);
  };
  double shin_ankle_ext = std::min(ext(), 0.6 * foot_half);
  f.links = {link(LinkLabel::head, neck, head_top, ext(), 0, uniform(rng, 0.05, 0.062) * H),
             link(LinkLabel::torso, hip, neck, ext(), ext(), uniform(rng, 0.075, 0.095) * H),
             link(LinkLabel::upper_leg, hip, knee, ext(), ext(), uniform(rng, 0.035, 0.05) * H),
             link(LinkLabel::lower_leg, knee, ankle, ext(), shin_ankle_ext, uniform(rng, 0.03, 0.045) * H),
             link(LinkLabel::foot, heel_point, toe, 0, 0, foot_half)};
  f.joints = {{"neck", neck}, {"hip", hip}, {"knee", knee}, {"ankle", ankle}, {"head_top", head_top}, {"toe", toe}};
  std::ostringstream text;
  text.precision(3);
  text << "mechbot H=" << H << " torso " << torso_deg << " deg, head " << head_deg << ", thigh " << thigh_deg
       << ", shin " << shin_deg << ", foot " << foot_deg;
  f.description = text.str();
  return f;
}

bool adjacent(LinkLabel a, LinkLabel b) {
  auto pair_is = [&](LinkLabel x, LinkLabel y) { return (a == x && b == y) || (a == y && b == x); };
  return pair_is(LinkLabel::head, LinkLabel::torso) || pair_is(LinkLabel::torso, LinkLabel::upper_arm) ||
         pair_is(LinkLabel::upper_arm, LinkLabel::lower_arm) || pair_is(LinkLabel::torso, LinkLabel::upper_leg) ||
         pair_is(LinkLabel::upper_leg, LinkLabel::lower_leg) || pair_is(LinkLabel::lower_leg, LinkLabel::foot);
}

// Links hanging from the same link (head, upper arm, upper leg from the torso) meet near it.
bool siblings(LinkLabel a, LinkLabel b) {
  auto on_torso = [](LinkLabel x) {
    return x == LinkLabel::head || x == LinkLabel::upper_arm || x == LinkLabel::upper_leg;
  };
  return a != b && on_torso(a) && on_torso(b);
}

// Whether two outlines' bounding boxes come within `margin` of each other: a cheap test that
// spares most pairs the point-by-point distance.
bool boxes_within(const Polyline& a, const Polyline& b, double margin) {
  Vec2 lo_a{1e300}, hi_a{-1e300}, lo_b{1e300}, hi_b{-1e300};
  for (Vec2 p : a) lo_a = glm::min(lo_a, p), hi_a = glm::max(hi_a, p);
  for (Vec2 p : b) lo_b = glm::min(lo_b, p), hi_b = glm::max(hi_b, p);
  return lo_a.x - margin <= hi_b.x && lo_b.x - margin <= hi_a.x && lo_a.y - margin <= hi_b.y &&
         lo_b.y - margin <= hi_a.y;
}

double outline_gap(const Polyline& from, const Polyline& to) {
  double gap = 1e300;
  for (Vec2 p : from) gap = std::min(gap, distance_to_outline(to, p).signed_distance);
  return gap;
}

// The drawing rule of a well-drawn character (see CharacterGeneratorOptions).
bool well_separated(const Figure& f, const std::vector<Polyline>& outlines, const CharacterGeneratorOptions& o) {
  const double clearance = o.clearance_fraction * f.height, free_clearance = o.free_end_clearance_fraction * f.height;
  for (size_t i = 0; i < outlines.size(); ++i)
    for (size_t j = 0; j < outlines.size(); ++j) {
      LinkLabel a = f.links[i].label, b = f.links[j].label;
      if (i == j || adjacent(a, b)) continue;
      // Siblings meet near the torso: they may come close but not overlap.
      if (!boxes_within(outlines[i], outlines[j], std::max(clearance, free_clearance))) continue;
      double needed = siblings(a, b) ? 0.0 : clearance;
      if (j > i && std::min(outline_gap(outlines[i], outlines[j]), outline_gap(outlines[j], outlines[i])) < needed)
        return false;
      bool free_end = a == LinkLabel::head || a == LinkLabel::lower_arm || a == LinkLabel::foot;
      if (free_end && distance_to_outline(outlines[j], f.links[i].b).signed_distance < free_clearance) return false;
    }
  return true;
}

void add_annotations(std::mt19937_64& rng, const Figure& f, const CharacterGeneratorOptions& o,
                     GeneratedCharacter* out) {
  const double H = f.height, jitter = o.jitter_fraction * H;
  const LinkPlan& head = f.links[0];
  const LinkPlan& torso = f.links[1];
  auto frame = [](const LinkPlan& plan, Vec2* centre, Vec2* along, double* h) {
    *centre = 0.5 * (plan.a + plan.b);
    *along = glm::normalize(plan.b - plan.a);
    *h = 0.5 * glm::length(plan.b - plan.a);
  };
  auto noisy = [&](Vec2 p) { return p + Vec2{gaussian(rng, jitter * 0.5), gaussian(rng, jitter * 0.5)}; };
  std::vector<std::pair<Polyline, LinkLabel>> notes;
  Vec2 c, d;
  double h;
  frame(head, &c, &d, &h);
  Vec2 front = -left_of(d);  // the head faces +x: its front is to the right of neck->top
  if (chance(rng, o.annotation_probability)) {
    Vec2 eye = c + 0.15 * h * d + 0.5 * head.half_width * front;
    Polyline circle = ellipse_points(eye, 0.012 * H, 0.010 * H, 0, 12, uniform(rng, 0, 2 * kPi));
    for (Vec2& p : circle) p = noisy(p);
    notes.push_back({circle, LinkLabel::head});
  }
  if (chance(rng, o.annotation_probability)) {
    Vec2 top = c + 0.9 * h * d;
    Polyline hat = {top - 1.3 * head.half_width * front, top + 1.3 * head.half_width * front,
                    top + 0.6 * head.half_width * front + 0.06 * H * d,
                    top - 0.6 * head.half_width * front + 0.06 * H * d, top - 1.3 * head.half_width * front};
    for (Vec2& p : hat) p = noisy(p);
    notes.push_back({hat, LinkLabel::head});
  }
  if (chance(rng, o.annotation_probability)) {
    frame(torso, &c, &d, &h);
    Vec2 at = c - 0.35 * h * d;
    Vec2 across = left_of(d) * 1.1 * torso.half_width;
    Polyline belt;
    for (int k = 0; k <= 8; ++k) belt.push_back(noisy(at - across + (2.0 * k / 8) * across));
    notes.push_back({belt, LinkLabel::torso});
  }
  std::shuffle(notes.begin(), notes.end(), rng);
  for (auto& [stroke, label] : notes) {
    out->strokes.push_back(stroke);
    out->annotation_links.push_back(label);
  }
}

GeneratedCharacter draw_figure(std::mt19937_64& rng, const Figure& f, const CharacterGeneratorOptions& o,
                               std::vector<Polyline>* outlines_in_label_order) {
  GeneratedCharacter out;
  out.kind = f.kind;
  out.height = f.height;
  out.hip_height = f.hip_height;
  out.description = f.description;
  std::vector<Polyline> outlines;
  for (const LinkPlan& plan : f.links) {
    int points = std::uniform_int_distribution<int>(o.min_points, o.max_points)(rng);
    outlines.push_back(draw_outline(rng, plan, points, o.jitter_fraction * f.height, o.wobble_fraction));
  }
  std::vector<size_t> order(outlines.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  for (size_t i : order) {
    out.strokes.push_back(outlines[i]);
    out.labels.push_back(f.links[i].label);
  }
  out.joints = f.joints;
  if (outlines_in_label_order) *outlines_in_label_order = std::move(outlines);
  return out;
}

// Moves the character somewhere on the page: sketches are not drawn at the origin.
void place(std::mt19937_64& rng, GeneratedCharacter* c) {
  Vec2 offset{uniform(rng, -2, 2), uniform(rng, -0.5, 1.5) + c->hip_height};
  for (Polyline& stroke : c->strokes)
    for (Vec2& p : stroke) p += offset;
  for (auto& [name, p] : c->joints) p += offset;
}

}  // namespace

Polyline ellipse_points(Vec2 centre, double semi_major, double semi_minor, double angle, int points, double phase) {
  Polyline out;
  Vec2 u{std::cos(angle), std::sin(angle)}, v{-u.y, u.x};
  for (int i = 0; i < points; ++i) {
    double t = phase + 2 * kPi * i / points;
    out.push_back(centre + semi_major * std::cos(t) * u + semi_minor * std::sin(t) * v);
  }
  return out;
}

Polyline link_outline(std::mt19937_64& rng, Vec2 a, Vec2 b, double half_width, int shape, int points, double jitter,
                      double wobble) {
  return draw_outline(rng, LinkPlan{LinkLabel::torso, a, b, half_width, shape, {}}, points, jitter, wobble);
}

GeneratedCharacter generate_character(std::mt19937_64& rng, CharacterKind kind, const CharacterGeneratorOptions& options) {
  for (int attempt = 0;; ++attempt) {
    Figure f = kind == CharacterKind::human ? build_human(rng, options, ArmMode::raised) : build_mechbot(rng, options);
    std::vector<Polyline> outlines;
    GeneratedCharacter c = draw_figure(rng, f, options, &outlines);
    if (!well_separated(f, outlines, options) && attempt < 1000) continue;
    add_annotations(rng, f, options, &c);
    place(rng, &c);
    return c;
  }
}

GeneratedCharacter generate_arms_parallel_case(std::mt19937_64& rng, const CharacterGeneratorOptions& options) {
  GeneratedCharacter c = draw_figure(rng, build_human(rng, options, ArmMode::parallel), options, nullptr);
  place(rng, &c);
  return c;
}

GeneratedCharacter generate_hand_on_head_case(std::mt19937_64& rng, const CharacterGeneratorOptions& options) {
  GeneratedCharacter c = draw_figure(rng, build_human(rng, options, ArmMode::hand_on_head), options, nullptr);
  place(rng, &c);
  return c;
}

std::map<std::string, double> joint_errors(const GeneratedCharacter& truth, const Skeleton& skeleton) {
  static const std::pair<const char*, JointId> names[] = {
      {"neck", JointId::neck},         {"shoulder", JointId::right_shoulder}, {"elbow", JointId::right_elbow},
      {"hip", JointId::hip},           {"knee", JointId::right_knee},         {"ankle", JointId::right_ankle},
      {"head_top", JointId::head_top}, {"wrist", JointId::right_wrist},       {"toe", JointId::right_toe}};
  std::map<std::string, double> errors;
  for (auto [name, id] : names) {
    auto it = truth.joints.find(name);
    if (it == truth.joints.end() || !skeleton.has_joint[size_t(id)]) continue;
    errors[name] = glm::length(skeleton.sketched_joints[size_t(id)] - it->second) / truth.height;
  }
  return errors;
}

}  // namespace doodle::test
