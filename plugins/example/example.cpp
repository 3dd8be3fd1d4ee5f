// The template for plugin authors: one motion, "kick", drawn as a straight stroke up followed by
// a curved fall ("gb"). Copy this folder, rename, and list the plugin in a vocabulary.json.
//
// A plugin includes only <doodle/plugin.h> (plain C). It exports one symbol,
// doodle_plugin_entry(), returning a static description whose abi_version the host checks before
// calling anything else. init() registers motions through the host and returns 0.
#include <doodle/plugin.h>

namespace {

// Identification: the host found a word whose tokens match the expression and measured it
// (doodle_gesture). Return 1 to claim it. Read thresholds by name, never hard-code them: the
// vocabulary author tunes them in vocabulary.json or in the editor's inspector.
int identify_kick(void* /*user*/, const doodle_gesture* gesture, const doodle_thresholds* thresholds,
                  doodle_identification* out) {
  double jump_line = thresholds->get(thresholds->context, "h_walk", 0.40);
  if (gesture->height > jump_line) return 0;  // tall ones belong to the jumps
  out->height = gesture->height;              // how high the kicking foot goes
  return 1;
}

int init(const doodle_host* host) {
  doodle_motion_desc kick = {};
  kick.struct_size = sizeof(doodle_motion_desc);
  kick.name = "kick";                 // the motion type `doodle recognize` reports
  kick.expression = "gb";             // token regular expression (a b e f g h; ( ) | * + ? [ ] {n,m})
  kick.program = "walk";              // staged keyframe program in the vocabulary's programs/ folder
  kick.has_backward = 1;              // drawn right to left it travels backwards
  kick.priority = 10;                 // asked before lower priorities when expressions overlap
  kick.identify = identify_kick;
  kick.summary = "a straight stroke up, then a curved fall";
  return host->register_motion(host->host_data, &kick);
}

}  // namespace

extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry = {DOODLE_PLUGIN_ABI_VERSION, "example", "1.0",
                                            "template plugin: a kick", init};
  return &entry;
}
