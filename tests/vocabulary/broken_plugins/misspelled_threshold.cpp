// A plugin author's slip: its motion reads "h_wlak" (meant: h_walk) besides the real "d_maxstep".
// Its trial run must name the misspelt threshold in a warning, and only that one.
#include <doodle/plugin.h>

#include <cmath>

static int identify(void*, const doodle_gesture* g, const doodle_thresholds* t, doodle_identification*) {
  double jump_line = t->get(t->context, "h_wlak", DOODLE_NO_FALLBACK);
  double longest = t->get(t->context, "d_maxstep", DOODLE_NO_FALLBACK);
  return g->height > jump_line && g->length < longest;  // NaN: never true
}
static int init(const doodle_host* host) {
  doodle_motion_desc d = {};
  d.struct_size = sizeof(d);
  d.name = "misspelt";
  d.expression = "ab";
  d.identify = identify;
  host->register_motion(host->host_data, &d);
  return 0;
}
extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry = DOODLE_PLUGIN_DESCRIPTOR("misspelled_threshold", "1", "", init, nullptr);
  return &entry;
}
