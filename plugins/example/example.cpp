// The template for plugin authors: one motion, "kick", drawn as a straight stroke up followed by
// a curved fall ("gb"). Copy this folder, rename, and list the plugin in a vocabulary.json.
//
// A plugin includes only <doodle/plugin.h> (plain C). It exports one symbol,
// doodle_plugin_entry(), returning a static description whose ABI version (major.minor) the host
// checks before calling anything else. init() registers motions through the host and returns 0;
// deinit(), optional, runs once when the vocabulary is unloaded.
#include <doodle/plugin.h>

namespace {

// Identification: the host found a word whose tokens match the expression and measured it
// (doodle_gesture). Return 1 to claim it. Read thresholds by name, never hard-code them: the
// vocabulary author tunes them in vocabulary.json or in the editor's inspector.
// Every field of doodle_gesture and doodle_identification without a "since 2.N" mark is always
// there; one that is marked is read only where DOODLE_HAS_FIELD(gesture, doodle_gesture, field)
// says so, because an older doodle's struct ends before it.
int identify_kick(void* /*user*/, const doodle_gesture* gesture, const doodle_thresholds* thresholds,
                  doodle_identification* out) {
  double jump_line = thresholds->get(thresholds->context, "h_walk", DOODLE_NO_FALLBACK);
  if (gesture->height > jump_line) {
    out->refusal = "it rises above the jump line";  // shown when nothing else takes the word
    return 0;                                       // tall ones belong to the jumps
  }
  out->height = gesture->height;              // how high the kicking foot goes
  return 1;
}

// Capabilities beyond the doodle_host struct are asked for by id; an older doodle answers NULL.
void log_warning(const doodle_host* host, const char* message) {
  const void* extension = host->get_extension(host, DOODLE_EXTENSION_LOG);
  if (extension) static_cast<const doodle_host_log*>(extension)->log(host, DOODLE_LOG_WARNING, message);
  else host->log(host->host_data, message);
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
  if (host->register_motion(host->host_data, &kick) != 0) {
    // The host lists why it refused; this says what it costs. A message is one line, shown on
    // stderr by the command line ("doodle: plugin example: ...") and in the editor's log panel.
    log_warning(host, "the kick was refused, so this plugin adds nothing");
    return 1;
  }
  return 0;
}

}  // namespace

// DOODLE_PLUGIN_DESCRIPTOR declares the ABI of the header it is built with. The last argument is
// deinit, which frees what init allocated; this plugin allocates nothing, so it has none.
extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry =
      DOODLE_PLUGIN_DESCRIPTOR("example", "1.0", "template plugin: a kick", init, nullptr);
  return &entry;
}
