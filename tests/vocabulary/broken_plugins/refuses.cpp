// A plugin whose init refuses to load: none of what it registered may stay.
#include <doodle/plugin.h>
static int accept(void*, const doodle_gesture*, const doodle_thresholds*, doodle_identification*) { return 1; }
static int init(const doodle_host* host) {
  doodle_motion_desc d = {};
  d.struct_size = sizeof(d);
  d.name = "ghost";
  d.expression = "h";
  d.identify = accept;
  host->register_motion(host->host_data, &d);
  return 7;
}
extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry = DOODLE_PLUGIN_DESCRIPTOR("refuses", "1", "", init, nullptr);
  return &entry;
}
