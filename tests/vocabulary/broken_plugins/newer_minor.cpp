// A plugin built for a newer minor than this doodle's: it may use what this host lacks, so the host
// must refuse it before calling init (and a host of that minor loads it).
#include <doodle/plugin.h>
static int accept(void*, const doodle_gesture*, const doodle_thresholds*, doodle_identification*) { return 0; }
static int init(const doodle_host* host) {
  doodle_motion_desc d = {};
  d.struct_size = sizeof(d);
  d.name = "from_the_future";
  d.expression = "h";
  d.identify = accept;
  return host->register_motion(host->host_data, &d);
}
extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry = {DOODLE_PLUGIN_ABI_MAJOR,     "newer_minor", "1", "", init,
                                                 DOODLE_PLUGIN_ABI_MINOR + 1, nullptr};
  return &entry;
}
