// Stage 2 of character inference (paper 3.1, figure 4 steps 3-10): a joint for every major-axis
// endpoint and its closest other link, then one joint per pair of links.
#include <doodle/character.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace doodle {

namespace {

struct JointCandidate {
  Vec2 position;
  double gap;          // signed distance from the endpoint to the other link: how well they touch
  bool from_round_end; // the endpoint of a round link's untrustworthy axis
  bool secondary;      // the endpoint joined another link first (see LinkJoint::secondary)
};

// The size the merge tolerance is measured against: the larger side of the links' bounding box,
// so that it does not depend on the pose the character is drawn in.
double sketch_extent(std::span<const Polyline> links) {
  Vec2 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
  for (const Polyline& link : links)
    for (Vec2 p : link) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  if (!(hi.x >= lo.x)) return 0;
  return std::max(hi.x - lo.x, hi.y - lo.y);
}

// Where the lines through a (direction u) and b (direction v) cross; false when parallel.
bool line_intersection(Vec2 a, Vec2 u, Vec2 b, Vec2 v, Vec2* out) {
  double denom = u.x * v.y - u.y * v.x;
  if (std::abs(denom) < 1e-12) return false;
  Vec2 d = b - a;
  double s = (d.x * v.y - d.y * v.x) / denom;
  *out = a + s * u;
  return true;
}

// Where two outlines meet: the centre of the points of each that lie inside the other, or the
// middle of their closest pair of points when they do not overlap.
Vec2 contact_point(const Polyline& a, const Polyline& b) {
  Vec2 inside_sum{0, 0};
  int inside = 0;
  Vec2 best_mid{0, 0};
  double best = std::numeric_limits<double>::infinity();
  auto scan = [&](const Polyline& from, const Polyline& to) {
    for (Vec2 p : from) {
      OutlineDistance d = distance_to_outline(to, p);
      if (d.signed_distance < 0) {
        inside_sum += p;
        ++inside;
      } else if (d.signed_distance < best) {
        best = d.signed_distance;
        best_mid = 0.5 * (p + d.closest);
      }
    }
  };
  scan(a, b);
  scan(b, a);
  return inside > 0 ? inside_sum / double(inside) : best_mid;
}

}  // namespace

std::vector<LinkJoint> find_joints(std::span<const Polyline> links, std::span<const LinkAxes> axes,
                                   const CharacterThresholds& thresholds) {
  const size_t n = std::min(links.size(), axes.size());
  const double extent = sketch_extent(links.first(n));
  const double merge_tolerance = thresholds.joint_merge_fraction * extent;
  const double free_end_gap = thresholds.free_end_fraction * extent;
  const double tie_tolerance = thresholds.contact_tie_fraction * extent;

  auto is_round = [&](size_t k) { return axes[k].length() < thresholds.round_link_aspect * axes[k].width(); };
  std::map<std::pair<int, int>, std::vector<JointCandidate>> by_pair;
  auto add_candidate = [&](size_t i, Vec2 endpoint, size_t j, const OutlineDistance& nearest, bool secondary) {
    const LinkAxes& other = axes[j];
    const bool round_i = is_round(i), round_j = is_round(j);
    std::pair<int, int> key = std::minmax(int(i), int(j));
    if (round_i || round_j) {
      by_pair[key].push_back({contact_point(links[i], links[j]), nearest.signed_distance, round_i, secondary});
      return;
    }
    // How far a joint may plausibly lie from the endpoint that produced it.
    const double reach = std::max(nearest.signed_distance, 0.0) +
                         thresholds.intersection_reach_fraction * std::min(axes[i].length(), other.length());
    // The paper joins near-parallel links at the midpoint of the segment between their
    // major-axis endpoints: for links drawn end to end that is the middle of their overlap
    // (or gap), which the closest outline point is not when one end lies inside the other.
    Vec2 other_end = glm::length(other.major_end_a() - endpoint) <= glm::length(other.major_end_b() - endpoint)
                         ? other.major_end_a()
                         : other.major_end_b();
    Vec2 midpoint = glm::length(other_end - endpoint) <= reach ? 0.5 * (endpoint + other_end)
                                                               : 0.5 * (endpoint + nearest.closest);
    double angle_deg = std::acos(std::min(1.0, std::abs(glm::dot(axes[i].major, other.major)))) * 180 / kPi;
    double toward_crossing =
        std::clamp((angle_deg - thresholds.parallel_axes_deg) /
                       std::max(thresholds.blend_axes_deg - thresholds.parallel_axes_deg, 1e-9),
                   0.0, 1.0);
    Vec2 position = midpoint, crossing;
    if (toward_crossing > 0 && line_intersection(axes[i].mean, axes[i].major, other.mean, other.major, &crossing) &&
        glm::length(crossing - endpoint) <= reach)
      position = midpoint + toward_crossing * (crossing - midpoint);
    by_pair[key].push_back({position, nearest.signed_distance, false, secondary});
  };
  for (size_t i = 0; i < n; ++i) {
    for (Vec2 endpoint : {axes[i].major_end_a(), axes[i].major_end_b()}) {
      std::vector<OutlineDistance> to_link(n);
      double best = std::numeric_limits<double>::infinity();
      for (size_t j = 0; j < n; ++j) {
        to_link[j] = j == i ? OutlineDistance{std::numeric_limits<double>::infinity(), {0, 0}}
                            : distance_to_outline(links[j], endpoint);
        best = std::min(best, to_link[j].signed_distance);
      }
      if (!(best <= free_end_gap)) continue;
      // Overlap counts as touching however deep: an arm's end drawn into the head still touches
      // the torso beside it.
      const double best_touch = std::max(best, 0.0);
      auto tied = [&](size_t j) {
        return j != i && std::max(to_link[j].signed_distance, 0.0) <= std::min(best_touch + tie_tolerance, free_end_gap);
      };
      // Of the links tied, the one with an end near this link in return. A round link (a head)
      // has no ends to reach back with: it is chosen only when no other link ties.
      int closest = -1;
      double closest_back = std::numeric_limits<double>::infinity();
      for (size_t j = 0; j < n; ++j) {
        if (!tied(j)) continue;
        double back = is_round(j) ? std::numeric_limits<double>::max()
                                  : std::min(distance_to_outline(links[i], axes[j].major_end_a()).signed_distance,
                                             distance_to_outline(links[i], axes[j].major_end_b()).signed_distance);
        if (closest < 0 || back < closest_back) {
          closest = int(j);
          closest_back = back;
        }
      }
      if (closest < 0) continue;
      add_candidate(i, endpoint, size_t(closest), to_link[size_t(closest)], false);
      // The other links the end is about as close to: a crowded junction (the arm starting just
      // under the head, all three touching) or a contact labelling may leave out.
      for (size_t j = 0; j < n; ++j)
        if (int(j) != closest && tied(j)) add_candidate(i, endpoint, j, to_link[j], true);
    }
  }

  // Duplicates: a free end (the toe, the top of the head) finds its own neighbour across the
  // whole link, so its candidate is far from the contact. Only the candidates that touch about
  // as well as the best one are averaged.
  // A round link's endpoints still say which links touch, but where they join is better told by
  // the other link's endpoints when it has some.
  std::vector<LinkJoint> joints;
  for (const auto& [pair, all_candidates] : by_pair) {
    // A pair that some end joined first is placed by those ends alone.
    const bool any_primary = std::any_of(all_candidates.begin(), all_candidates.end(),
                                         [](const JointCandidate& c) { return !c.secondary; });
    std::vector<JointCandidate> candidates;
    for (const JointCandidate& c : all_candidates)
      if (!(any_primary && c.secondary)) candidates.push_back(c);
    bool any_trusted = std::any_of(candidates.begin(), candidates.end(),
                                   [](const JointCandidate& c) { return !c.from_round_end; });
    double best_gap = std::numeric_limits<double>::infinity();
    for (const JointCandidate& c : candidates)
      if (!(any_trusted && c.from_round_end)) best_gap = std::min(best_gap, c.gap);
    Vec2 sum{0, 0};
    int count = 0;
    for (const JointCandidate& c : candidates) {
      if ((any_trusted && c.from_round_end) || c.gap > best_gap + merge_tolerance) continue;
      sum += c.position;
      ++count;
    }
    joints.push_back(LinkJoint{sum / double(count), pair.first, pair.second, !any_primary});
  }
  return joints;
}

}  // namespace doodle
