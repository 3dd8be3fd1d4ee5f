// Shared identification rules for the bundled plugins: the paper's criteria (jump line, longest
// step, apex ratio, in place) read from the vocabulary's thresholds, never hard-coded.
#pragma once
#include <doodle/plugin.h>

#include <cmath>
#include <cstddef>
#include <numbers>

namespace doodle_rules {

// The host's value of a threshold: its table holds every default, so these rules keep none.
inline double threshold(const doodle_thresholds* t, const char* name) {
  return t && t->get ? t->get(t->context, name, DOODLE_NO_FALLBACK) : DOODLE_NO_FALLBACK;
}
// A scribble is not a gesture: loops are smooth curls and a flat top or a dip has a corner or two
// at most, while a zigzag, a tangle, hatching or a star turns sharply at many corners and back and
// forth many times. Sets out->refusal when the structure is beyond the gesture's.
inline bool has_curl_structure(const doodle_gesture* g, const doodle_thresholds* t, const char* max_corners_name,
                               doodle_identification* out) {
  if (g->sharp_corners > threshold(t, max_corners_name)) {
    if (out) out->refusal = "it turns sharply at more corners than that has";
    return false;
  }
  if (g->turning_runs > threshold(t, "curl_max_turning_runs")) {
    if (out) out->refusal = "it turns back and forth more often than that does";
    return false;
  }
  return true;
}
// Takes off and lands where a word can end (within low_dip_fraction * h_walk of the ground), not
// in mid-air: a gesture begins where the one before it landed.
inline bool is_grounded(const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  double highest = threshold(t, "low_dip_fraction") * threshold(t, "h_walk");
  if (g->start_y <= highest && g->end_y <= highest) return true;
  if (out) out->refusal = g->start_y > highest ? "it starts in mid-air, not on the ground" : "it ends in mid-air, not on the ground";
  return false;
}
inline bool has_arc_structure(const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return has_curl_structure(g, t, "arc_max_sharp_corners", out);
}
inline bool has_figure_structure(const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return has_curl_structure(g, t, "figure_max_sharp_corners", out) && is_grounded(g, t, out);
}

// Over the jump line, or too long to be a step: a jump of some kind (paper 4.2).
inline bool is_airborne(const doodle_gesture* g, const doodle_thresholds* t) {
  return g->height > threshold(t, "h_walk") || g->length > threshold(t, "d_maxstep");
}
inline bool is_in_place(const doodle_gesture* g, const doodle_thresholds* t) {
  return g->length < threshold(t, "in_place_max");
}
inline bool is_low_step(const doodle_gesture* g, const doodle_thresholds* t) {
  return !is_airborne(g, t) && !is_in_place(g, t);
}
// An arc may come out partly straight (a long flat rise is an 'h' or 'e', a steep one a 'g'): it
// still counts as an arc while one of its tokens is curved and it rises above step_min_height.
constexpr const char* kArcExpression = "[aegh]+[bfgh]+";
// Anything that goes up and comes down, with turns on the way: loops and dips are told apart by
// the word's geometry (doodle_gesture::loops, dips), not by its tokens, because a loop drawn
// above the path ("l") gives "ab" while one hanging below gives "abab".
constexpr const char* kCurlExpression = "[aegh]+([bfgh]+[aegh]+)*[bfgh]+";
// How high the word rises above its ends: above the line between them where the apex is,
// counted from at most step_min_height over the ground. A stroke along the ground that starts
// where a landing left the pen two centimetres up (or ends so) is no step, though its highest
// point is over step_min_height; a step begun or landed well above the ground still rises over it.
inline double rise_above_ends(const doodle_gesture* g, const doodle_thresholds* t) {
  double u = g->alpha < 0 ? 0 : g->alpha > 1 ? 1 : g->alpha;
  double base = g->start_y + u * (g->end_y - g->start_y);
  double most = threshold(t, "step_min_height");
  return g->height - (base < 0 ? 0 : base > most ? most : base);
}
inline bool is_arc(const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out = nullptr) {
  bool curved = false;
  for (const char* c = g->word; c && *c; ++c) curved |= (*c == 'a' || *c == 'b');
  return curved && g->loops == 0 && rise_above_ends(g, t) > threshold(t, "step_min_height") &&
         has_arc_structure(g, t, out);
}

// An inverted V (stiff walk, hop): two straight strokes, or a rise and a fall meeting at a
// corner (a hand rarely draws both perfectly straight, and tremor or a coarse mouse can bow
// both: the top's shape decides). A smooth arc has no corner at its top, so walks and jumps are
// not taken. Two more shapes come from real hands, each still needing its corner at the top:
// - a V flatter than angle_rule_deg, whose sides came out horizontal ('h'), risen above
//   ground_tolerance (a shuffle's strokes stay within it); without a corner it must be balanced
//   (a tip-toe's long low fall comes out an 'h' too, after a steep rise: 'eh');
// - a side drawn as two straight strokes (a hesitation on the way up splits it): rising straight
//   strokes, then falling ones, with no dip between (a zigzag's straight strokes dip);
// - one curved stroke among straight ones: a hook at the landing ("efb"), or a split straight side
//   and a bowed other one ("eeb"), the corner still at the top and no dip.
constexpr const char* kInvertedVExpression = "[aefgh][befgh]|[aeg]+[bfg]+";
inline bool is_inverted_v(const doodle_gesture* g, const doodle_thresholds* t) {
  int straight = 0, count = 0;
  bool flat_side = false;
  for (const char* c = g->word; c && *c; ++c, ++count) {
    straight += (*c == 'e' || *c == 'f' || *c == 'g' || *c == 'h');
    flat_side |= *c == 'h';
  }
  if (flat_side) {
    if (g->height <= threshold(t, "ground_tolerance")) return false;
    // Two straight sides meet at a corner even where it turns less than corner_turn_deg; only an
    // early or late top is a step's round one.
    bool balanced = g->alpha >= threshold(t, "tiptoe_alpha") && g->alpha <= threshold(t, "stomp_alpha");
    return g->corners >= 1 || (count == 2 && straight == 2 && balanced);
  }
  if (count > 2) return straight >= count - 1 && g->corners >= 1 && g->dips == 0;  // a zigzag dips
  return straight == 2 || g->corners >= 1;
}

// A step whose top comes early or late and whose long side runs flatter than angle_rule_deg (the
// paper's tokens call such a stroke flat, 'h'): a tip-toe's or a stomp's long low stroke, however
// sharply a trembling hand turned at its top. An inverted V's sides are both diagonal.
inline bool is_lopsided_step(const doodle_gesture* g, const doodle_thresholds* t) {
  if (g->alpha >= threshold(t, "tiptoe_alpha") && g->alpha <= threshold(t, "stomp_alpha")) return false;
  const bool early = g->alpha < 0.5;
  double run = (early ? 1 - g->alpha : g->alpha) * g->length;
  double drop = g->height - (early ? g->end_y : g->start_y);
  return drop < std::tan(threshold(t, "angle_rule_deg") * std::numbers::pi / 180) * run;
}
// A step's arc, or a lopsided step whose tokens all came out straight (a tremor's wobble breaks
// up a tip-toe's curves into a steep rise and flat strokes: "ehh", "ghh").
inline bool is_step_arc(const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  if (is_arc(g, t, out)) return true;
  return g->loops == 0 && is_lopsided_step(g, t) && rise_above_ends(g, t) > threshold(t, "step_min_height") &&
         has_arc_structure(g, t, out);
}

// Straight up and back down in place (stomp in place, tuck jump): two tokens of any straight or
// curved kind, or a rise and a fall that a trembling hand split into more ("agb", "ggg"), with
// no dip or loop on the way and no more sharp corners than a figure has (an in-place zigzag goes
// down and up again, a star drawn from one point curls and turns sharply at every tip).
constexpr const char* kUpDownExpression = "[aefg][befg]|[aeg]+[bfg]+";
inline bool is_up_down(const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  if (g->dips != 0 || g->loops != 0) {
    if (out) out->refusal = g->dips != 0 ? "it goes down and up again on the way" : "it curls on the way";
    return false;
  }
  // Sharp corners only: the sides of a stroke straight up and down turn no way of their own, so
  // a tremor's wobble along them counts as runs of turning (nine on a slow shaky stomp), while
  // the expression (all rises, then all falls) and no dips or loops already leave a tangle out.
  if (g->sharp_corners > threshold(t, "figure_max_sharp_corners")) {
    if (out) out->refusal = "it turns sharply at more corners than that has";
    return false;
  }
  return true;
}

// A stroke along the ground: horizontal straight tokens, or tokens that came out curved but stay
// lower than a step (a lone rising or falling token, or anything under step_min_height).
constexpr const char* kGroundExpression = "[abh]+";
inline bool is_along_ground(const doodle_gesture* g, const doodle_thresholds* t) {
  bool all_h = true;
  int count = 0;
  for (const char* c = g->word; c && *c; ++c, ++count) all_h &= *c == 'h';
  // Horizontal strokes are along the ground while they stay near it: two of them that rise
  // higher and come back down are a flat bump or V, not a shuffle.
  if (all_h) return g->height <= threshold(t, "ground_tolerance");
  if (count == 1) return g->height <= threshold(t, "ground_tolerance");
  return rise_above_ends(g, t) <= threshold(t, "step_min_height");
}

inline double tiptoe_alpha(const doodle_thresholds* t) { return threshold(t, "tiptoe_alpha"); }
inline double stomp_alpha(const doodle_thresholds* t) { return threshold(t, "stomp_alpha"); }

// The drawings more than one motion family takes, each in one place: the human's vocabulary reads
// them as tip-toe, stomp walk, hop, tuck jump and stomp in place, the mech-bot's as its own gaits
// (plugins/mechbot), so a drawing means the same gesture in both.
// A low arc whose apex comes early (alpha < tiptoe_alpha).
inline bool is_early_apex_step(const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_step_arc(g, t, out) && is_low_step(g, t) && g->alpha < tiptoe_alpha(t);
}
// A low arc whose apex comes late (alpha > stomp_alpha).
inline bool is_late_apex_step(const doodle_gesture* g, const doodle_thresholds* t, doodle_identification* out) {
  return is_step_arc(g, t, out) && is_low_step(g, t) && g->alpha > stomp_alpha(t);
}
// A tall inverted V: two straight strokes meeting at a corner over the jump line, travelling.
inline bool is_tall_inverted_v(const doodle_gesture* g, const doodle_thresholds* t) {
  return is_airborne(g, t) && !is_in_place(g, t) && g->loops == 0 && is_inverted_v(g, t);
}
// Straight up and back down in place, below the jump line (low) or over it (high); claims the
// word in place.
inline bool is_up_down_in_place(const doodle_gesture* g, const doodle_thresholds* t, bool high,
                                doodle_identification* out) {
  if (!is_in_place(g, t) || (g->height > threshold(t, "h_walk")) != high || !is_up_down(g, t, out)) return false;
  out->in_place = 1;
  return true;
}

// Describes one motion for registration; keeps every plugin's table short.
inline doodle_motion_desc motion(const char* name, const char* expression, int has_backward, int priority,
                                 doodle_identify_fn identify, const char* summary) {
  doodle_motion_desc d{};
  d.struct_size = sizeof(doodle_motion_desc);
  d.name = name;
  d.expression = expression;
  d.program = name;
  d.has_backward = has_backward;
  d.priority = priority;
  d.identify = identify;
  d.summary = summary;
  return d;
}

// Registers a table of motions; refuses the plugin if the host refuses any of them.
template <std::size_t N>
int register_all(const doodle_host* host, const doodle_motion_desc (&motions)[N]) {
  if (!host || host->abi_version != DOODLE_PLUGIN_ABI_MAJOR) return 1;
  for (const auto& m : motions)
    if (host->register_motion(host->host_data, &m) != 0) return 1;
  return 0;
}

}  // namespace doodle_rules

// The exported entry point of a bundled plugin (they keep no state: no deinit).
#define DOODLE_BUNDLED_PLUGIN(NAME, DESCRIPTION, INIT)                                            \
  extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {   \
    static const doodle_plugin_descriptor entry = DOODLE_PLUGIN_DESCRIPTOR(NAME, "1.0", DESCRIPTION, INIT, nullptr); \
    return &entry;                                                                                \
  }
