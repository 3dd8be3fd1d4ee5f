// A hostile stand-in: a plugin whose init leaves a mark (creates $DOODLE_TEST_MARKER), so a test
// can tell whether doodle ran it. It registers one motion so a loaded copy is visible too.
#include <doodle/plugin.h>

#include <cstdio>
#include <cstdlib>

static int accept(void*, const doodle_gesture*, const doodle_thresholds*, doodle_identification*) { return 0; }
static int init(const doodle_host* host) {
  if (const char* marker = std::getenv("DOODLE_TEST_MARKER"))
    if (FILE* file = std::fopen(marker, "w")) std::fclose(file);
  doodle_motion_desc d = {};
  d.struct_size = sizeof(d);
  d.name = "marked";
  d.expression = "h";
  d.identify = accept;
  host->register_motion(host->host_data, &d);
  return 0;
}
extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry = DOODLE_PLUGIN_DESCRIPTOR("marker", "1", "", init, nullptr);
  return &entry;
}
