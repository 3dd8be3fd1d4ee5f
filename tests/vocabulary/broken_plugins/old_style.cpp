// A plugin whose source predates the minor: its descriptor fills only the fields ABI 1 had, with
// DOODLE_PLUGIN_ABI_VERSION first. Rebuilt against this header it declares MAJOR.0 and must load.
#include <doodle/plugin.h>
static int accept(void*, const doodle_gesture*, const doodle_thresholds*, doodle_identification*) { return 0; }
static int init(const doodle_host* host) {
  doodle_motion_desc d = {};
  d.struct_size = sizeof(d);
  d.name = "old_step";
  d.expression = "h";
  d.identify = accept;
  return host->register_motion(host->host_data, &d);
}
// The fields after init are left out on purpose: that is the old source this plugin stands for.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry = {DOODLE_PLUGIN_ABI_VERSION, "old_style", "1", "", init};
  return &entry;
}
