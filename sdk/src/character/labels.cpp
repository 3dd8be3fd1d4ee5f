// Stage 3 of character inference (paper 3.1, figure 4 step 11): link labels from the joint graph
// alone, and the names of kinds, labels and joints. A graph that is not the expected figure fails.
#include <doodle/character.hpp>

#include "character/hand_rest.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <limits>
#include <set>
#include <string>

namespace doodle {

const char* to_string(CharacterKind kind) {
  switch (kind) {
    case CharacterKind::human: return "human";
    case CharacterKind::mechbot: return "mechbot";
  }
  return "?";
}

const char* to_string(LinkLabel label) {
  switch (label) {
    case LinkLabel::head: return "head";
    case LinkLabel::torso: return "torso";
    case LinkLabel::upper_arm: return "upper_arm";
    case LinkLabel::lower_arm: return "lower_arm";
    case LinkLabel::upper_leg: return "upper_leg";
    case LinkLabel::lower_leg: return "lower_leg";
    case LinkLabel::foot: return "foot";
  }
  return "?";
}

const char* to_string(JointId id) {
  static constexpr const char* names[] = {
      "hip", "waist", "upper_back", "neck", "head_top",
      "right_shoulder", "right_elbow", "right_wrist",
      "left_shoulder", "left_elbow", "left_wrist",
      "right_knee", "right_ankle", "right_ball", "right_toe",
      "left_knee", "left_ankle", "left_ball", "left_toe"};
  static_assert(std::size(names) == size_t(JointId::count));
  size_t index = size_t(id);
  return index < std::size(names) ? names[index] : "?";
}

JointId left_twin(JointId right) {
  switch (right) {
    case JointId::right_shoulder: return JointId::left_shoulder;
    case JointId::right_elbow: return JointId::left_elbow;
    case JointId::right_wrist: return JointId::left_wrist;
    case JointId::right_knee: return JointId::left_knee;
    case JointId::right_ankle: return JointId::left_ankle;
    case JointId::right_ball: return JointId::left_ball;
    case JointId::right_toe: return JointId::left_toe;
    default: return JointId::count;
  }
}

int link_count(CharacterKind kind) { return kind == CharacterKind::mechbot ? 5 : 7; }

namespace {

constexpr const char* kWhere = "character";

std::string stroke_list(const std::vector<int>& links) {
  std::string text;
  for (size_t i = 0; i < links.size(); ++i) {
    if (i) text += i + 1 == links.size() ? " and " : ", ";
    text += std::to_string(links[i]);
  }
  return text;
}

std::string stroke_where(int link) { return std::string(kWhere) + ".strokes[" + std::to_string(link) + "]"; }

using Graph = std::vector<std::set<int>>;

// The links on a cycle: what is left after leaves are stripped away one by one.
std::vector<int> links_on_loops(const Graph& graph) {
  std::vector<size_t> degree(graph.size());
  for (size_t i = 0; i < graph.size(); ++i) degree[i] = graph[i].size();
  std::vector<bool> removed(graph.size(), false);
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t i = 0; i < graph.size(); ++i) {
      if (removed[i] || degree[i] > 1) continue;
      removed[i] = true;
      changed = true;
      for (int j : graph[i])
        if (!removed[size_t(j)]) --degree[size_t(j)];
    }
  }
  std::vector<int> loop;
  for (size_t i = 0; i < graph.size(); ++i)
    if (!removed[i]) loop.push_back(int(i));
  return loop;
}

std::vector<int> component_of(const Graph& graph, int start) {
  std::vector<bool> seen(graph.size(), false);
  std::vector<int> stack{start}, found;
  seen[size_t(start)] = true;
  while (!stack.empty()) {
    int node = stack.back();
    stack.pop_back();
    found.push_back(node);
    for (int next : graph[size_t(node)])
      if (!seen[size_t(next)]) {
        seen[size_t(next)] = true;
        stack.push_back(next);
      }
  }
  std::sort(found.begin(), found.end());
  return found;
}

// The chain that leaves `from` through `first`, up to its free end (all links on it have at most
// two joints, which the caller has checked).
std::vector<int> chain_from(const Graph& graph, int from, int first) {
  std::vector<int> chain{first};
  int previous = from, current = first;
  while (true) {
    int next = -1;
    for (int j : graph[size_t(current)])
      if (j != previous) next = j;
    if (next < 0) break;
    chain.push_back(next);
    previous = current;
    current = next;
  }
  return chain;
}

double lowest_point(const LinkAxes& axes) {
  double lowest = std::numeric_limits<double>::infinity();
  for (Vec2 corner : axes.box()) lowest = std::min(lowest, corner.y);
  return lowest;
}

Result<std::vector<LinkLabel>> label_human(const Graph& graph) {
  std::vector<int> junctions;
  for (size_t i = 0; i < graph.size(); ++i)
    if (graph[i].size() >= 3) junctions.push_back(int(i));
  if (junctions.empty())
    return make_error(kWhere,
                      "could not identify the torso: no link joins three others (head, arm and leg); redraw so "
                      "that the head, the arm and the leg each touch the torso");
  if (junctions.size() > 1 || graph[size_t(junctions[0])].size() != 3)
    return make_error(kWhere, "could not identify the torso: strokes " + stroke_list(junctions) +
                                  " each join three or more links; only the torso may; redraw so that the "
                                  "arm and the leg touch only the torso and their own neighbours");
  int torso = junctions[0];
  std::vector<std::vector<int>> chains;
  for (int first : graph[size_t(torso)]) chains.push_back(chain_from(graph, torso, first));
  std::sort(chains.begin(), chains.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
  if (chains[0].size() != 1 || chains[1].size() != 2 || chains[2].size() != 3)
    return make_error(stroke_where(torso),
                      "the torso carries chains of " + std::to_string(chains[0].size()) + ", " +
                          std::to_string(chains[1].size()) + " and " + std::to_string(chains[2].size()) +
                          " links; expected the head (1 link), the arm (upper and lower arm) and the leg "
                          "(upper leg, lower leg, foot); redraw so that each link touches only its neighbours");
  std::vector<LinkLabel> labels(graph.size(), LinkLabel::torso);
  labels[size_t(chains[0][0])] = LinkLabel::head;
  labels[size_t(chains[1][0])] = LinkLabel::upper_arm;
  labels[size_t(chains[1][1])] = LinkLabel::lower_arm;
  labels[size_t(chains[2][0])] = LinkLabel::upper_leg;
  labels[size_t(chains[2][1])] = LinkLabel::lower_leg;
  labels[size_t(chains[2][2])] = LinkLabel::foot;
  return labels;
}

// A mech-bot is a path head - torso - upper leg - lower leg - foot; connectivity cannot say which
// end is which, so the end that reaches lower is the foot. A character drawn standing has its
// foot on the ground and its head on top whatever its pose; one drawn lying down is refused.
Result<std::vector<LinkLabel>> label_mechbot(const Graph& graph, std::span<const LinkAxes> axes,
                                             const CharacterThresholds& thresholds) {
  std::vector<int> ends;
  for (size_t i = 0; i < graph.size(); ++i) {
    if (graph[i].size() > 2)
      return make_error(stroke_where(int(i)),
                        "this link joins " + std::to_string(graph[i].size()) +
                            " others; a mech-bot is one chain head, torso, upper leg, lower leg, foot "
                            "(no arms): redraw so that each link touches only its neighbours");
    if (graph[i].size() == 1) ends.push_back(int(i));
  }
  std::vector<int> path = chain_from(graph, -1, ends[0]);
  double low_a = lowest_point(axes[size_t(path.front())]);
  double low_b = lowest_point(axes[size_t(path.back())]);
  double bottom = std::numeric_limits<double>::infinity(), top = -bottom;
  for (const LinkAxes& a : axes)
    for (Vec2 corner : a.box()) {
      bottom = std::min(bottom, corner.y);
      top = std::max(top, corner.y);
    }
  if (std::abs(low_a - low_b) < thresholds.head_foot_separation_fraction * (top - bottom))
    return make_error(kWhere, "could not tell the mech-bot's head from its foot (strokes " +
                                  std::to_string(path.front()) + " and " + std::to_string(path.back()) +
                                  " reach about as low); redraw it standing, the foot at the bottom");
  if (low_a < low_b) std::reverse(path.begin(), path.end());
  static constexpr LinkLabel order[] = {LinkLabel::head, LinkLabel::torso, LinkLabel::upper_leg,
                                        LinkLabel::lower_leg, LinkLabel::foot};
  std::vector<LinkLabel> labels(graph.size(), LinkLabel::torso);
  for (size_t k = 0; k < path.size(); ++k) labels[size_t(path[k])] = order[k];
  return labels;
}

// Labels of a joint graph, or why it is not a figure of `kind`.
Result<std::vector<LinkLabel>> label_graph(CharacterKind kind, int count, const Graph& graph,
                                           std::span<const LinkAxes> axes, const CharacterThresholds& thresholds) {
  if (std::all_of(graph.begin(), graph.end(), [](const std::set<int>& g) { return g.empty(); }))
    return make_error(kWhere, "could not identify the links: no two links touch; redraw each link touching "
                              "the neighbour it hangs from");
  // A loop means a link touches one that is not its neighbour: the paper's known failure cases
  // (a hand near the head, an arm hanging along the torso) end up here.
  std::vector<int> loop = links_on_loops(graph);
  if (!loop.empty())
    return make_error(kWhere,
                      "could not identify the links: strokes " + stroke_list(loop) +
                          " join in a loop, so some link touches one that is not its neighbour (a hand near "
                          "the head or the body, an arm hanging along the torso, a foot near the other "
                          "leg); redraw with the arm raised away from the body and each free end (hand, "
                          "toe, top of the head) clear of the other links");
  std::vector<int> main_part = component_of(graph, 0);
  if (main_part.size() != size_t(count)) {
    std::vector<bool> in_main(size_t(count), false);
    for (int i : main_part) in_main[size_t(i)] = true;
    std::vector<int> apart;
    for (int i = 0; i < count; ++i)
      if (!in_main[size_t(i)]) apart.push_back(i);
    if (apart.size() > main_part.size()) std::swap(apart, main_part);
    return make_error(kWhere, "could not identify the links: " + std::string(apart.size() == 1 ? "stroke " : "strokes ") +
                                  stroke_list(apart) + (apart.size() == 1 ? " is" : " are") +
                                  std::string(" not joined to the rest of the figure; redraw each link touching "
                                              "the neighbour it hangs from"));
  }
  // Connected and loop-free: a tree with count - 1 joints.
  if (kind == CharacterKind::mechbot) return label_mechbot(graph, axes, thresholds);
  return label_human(graph);
}

}  // namespace

Result<std::vector<LinkLabel>> label_links(CharacterKind kind, int count, std::span<const LinkJoint> joints,
                                           std::span<const LinkAxes> axes, const CharacterThresholds& thresholds) {
  if (count != link_count(kind))
    return make_error(kWhere, std::string("a ") + to_string(kind) + " is drawn with " +
                                  std::to_string(link_count(kind)) + " links, got " + std::to_string(count));
  if (axes.size() != size_t(count))
    return make_error(kWhere, "internal: " + std::to_string(axes.size()) + " link axes for " +
                                  std::to_string(count) + " links");
  Graph graph(static_cast<size_t>(count));
  for (const LinkJoint& joint : joints) {
    if (joint.link_a < 0 || joint.link_b < 0 || joint.link_a >= count || joint.link_b >= count ||
        joint.link_a == joint.link_b)
      return make_error(kWhere, "internal: a joint between links " + std::to_string(joint.link_a) + " and " +
                                    std::to_string(joint.link_b) + " of " + std::to_string(count));
    graph[size_t(joint.link_a)].insert(joint.link_b);
    graph[size_t(joint.link_b)].insert(joint.link_a);
  }
  // A figure that rests on secondary contacts must give a round link (one with no direction of
  // its own) the only label drawn round: the head.
  const bool any_secondary =
      std::any_of(joints.begin(), joints.end(), [](const LinkJoint& j) { return j.secondary; });
  auto secondaries_fit = [&](const std::vector<LinkLabel>& labels, const Graph&) {
    if (!any_secondary) return true;
    for (size_t k = 0; k < labels.size(); ++k)
      if (labels[k] != LinkLabel::head && axes[k].length() < thresholds.round_link_aspect * axes[k].width())
        return false;
    return true;
  };
  auto direct = label_graph(kind, count, graph, axes, thresholds);
  if (direct && secondaries_fit(*direct, graph)) return direct;
  if (direct)
    direct = make_error(kWhere, "could not identify the links: some links touch about as closely as they join "
                                "their neighbours; redraw so that each link touches only its neighbours");

  // An arm drawn from just under the neck touches the head as well as the torso: three links
  // meeting at one junction rather than a loop. An end about as close to two links joins both,
  // the second only as a secondary contact. Look for the figures that leave out such head-arm
  // and secondary contacts; one figure is the answer, none or several refuse. Any other extra
  // contact (a hand on the head or the hip, a foot near the other leg) still closes a loop.
  if (kind != CharacterKind::human) return direct;
  struct Edge {
    int a, b;
    Vec2 position;
    bool secondary;
  };
  std::vector<Edge> edges;
  for (const LinkJoint& joint : joints) {
    auto [a, b] = std::minmax(joint.link_a, joint.link_b);
    auto same = [&](const Edge& e) { return e.a == a && e.b == b; };
    auto found = std::find_if(edges.begin(), edges.end(), same);
    if (found == edges.end())
      edges.push_back({a, b, joint.position, joint.secondary});
    else
      found->secondary = found->secondary && joint.secondary;
  }
  const size_t tree_edges = size_t(count) - 1;
  if (edges.size() <= tree_edges) return direct;
  // Only a secondary contact, or one that closes a triangle (the arm under the head, the hand
  // resting on the torso), can go.
  std::vector<size_t> droppable;
  for (size_t k = 0; k < edges.size(); ++k)
    if (edges[k].secondary)
      droppable.push_back(k);
    else
      for (int c = 0; c < count; ++c)
      if (graph[size_t(edges[k].a)].count(c) && graph[size_t(edges[k].b)].count(c)) {
        droppable.push_back(k);
        break;
      }
  const size_t drop = edges.size() - tree_edges;
  if (droppable.size() < drop) return direct;

  auto position_of = [&](int a, int b) {
    for (const Edge& e : edges)
      if (e.a == std::min(a, b) && e.b == std::max(a, b)) return e.position;
    return Vec2{0, 0};
  };
  // The left-out contact is between the head and the upper arm, and it, the neck and the
  // shoulder lie close together for the size of the three links.
  auto is_neck_junction = [&](const std::vector<LinkLabel>& labels, const Edge& e) {
    auto link_labelled = [&](LinkLabel label) {
      return int(std::find(labels.begin(), labels.end(), label) - labels.begin());
    };
    const int head = link_labelled(LinkLabel::head), torso = link_labelled(LinkLabel::torso),
              arm = link_labelled(LinkLabel::upper_arm);
    if (std::min(head, arm) != e.a || std::max(head, arm) != e.b) return false;
    const double shortest =
        std::min({axes[size_t(head)].length(), axes[size_t(torso)].length(), axes[size_t(arm)].length()});
    const Vec2 neck = position_of(head, torso), shoulder = position_of(torso, arm);
    const double spread =
        std::max({glm::length(e.position - neck), glm::length(e.position - shoulder), glm::length(neck - shoulder)});
    return spread <= thresholds.junction_fraction * shortest;
  };
  // The left-out contact is the hand (the lower arm's far end) resting on the torso, the arm
  // bent away from the body and back (character_detail::hand_rests_on_body).
  auto is_hand_rest = [&](const std::vector<LinkLabel>& labels, const Edge& e) {
    auto link_labelled = [&](LinkLabel label) {
      return int(std::find(labels.begin(), labels.end(), label) - labels.begin());
    };
    const int head = link_labelled(LinkLabel::head), torso = link_labelled(LinkLabel::torso),
              upper = link_labelled(LinkLabel::upper_arm), lower = link_labelled(LinkLabel::lower_arm);
    if (std::min(torso, lower) != e.a || std::max(torso, lower) != e.b) return false;
    return character_detail::hand_rests_on_body(axes[size_t(torso)], axes[size_t(lower)], position_of(head, torso),
                                                position_of(torso, upper), position_of(upper, lower), e.position,
                                                thresholds);
  };
  std::vector<std::vector<LinkLabel>> figures;
  std::vector<bool> chosen(droppable.size(), false);
  std::fill(chosen.begin(), chosen.begin() + std::ptrdiff_t(drop), true);
  do {
    std::vector<bool> dropped(edges.size(), false);
    for (size_t k = 0; k < droppable.size(); ++k)
      if (chosen[k]) dropped[droppable[k]] = true;
    Graph tree(static_cast<size_t>(count));
    for (size_t k = 0; k < edges.size(); ++k)
      if (!dropped[k]) {
        tree[size_t(edges[k].a)].insert(edges[k].b);
        tree[size_t(edges[k].b)].insert(edges[k].a);
      }
    auto labels = label_graph(kind, count, tree, axes, thresholds);
    if (!labels) continue;
    bool explained = true;
    for (size_t k = 0; k < edges.size() && explained; ++k)
      if (dropped[k])
        explained = edges[k].secondary || is_neck_junction(*labels, edges[k]) || is_hand_rest(*labels, edges[k]);
    if (explained && secondaries_fit(*labels, tree) && std::find(figures.begin(), figures.end(), *labels) == figures.end()) figures.push_back(*labels);
  } while (std::prev_permutation(chosen.begin(), chosen.end()));
  if (figures.size() == 1) return figures[0];
  if (figures.size() > 1)
    return make_error(kWhere, "could not identify the links: the strokes touch in ways that make " +
                                  std::to_string(figures.size()) +
                                  " different figures; redraw so that each link touches only its neighbours");
  return direct;
}

}  // namespace doodle
