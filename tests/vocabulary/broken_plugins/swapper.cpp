// A plugin that swaps its own module file for other code while it runs ($DOODLE_TEST_SWAP_FROM
// renamed over $DOODLE_TEST_SWAP_TO): approved by the hash of its bytes, it must not get other bytes
// loaded by the path once its trial run (the first code of it that runs) has replaced the file.
#include <doodle/plugin.h>

#include <cstdio>
#include <cstdlib>

static int accept(void*, const doodle_gesture*, const doodle_thresholds*, doodle_identification*) { return 0; }
static int init(const doodle_host* host) {
  const char* from = std::getenv("DOODLE_TEST_SWAP_FROM");
  const char* to = std::getenv("DOODLE_TEST_SWAP_TO");
  if (from && to) std::rename(from, to);
  doodle_motion_desc d = {};
  d.struct_size = sizeof(d);
  d.name = "swapped";
  d.expression = "h";
  d.identify = accept;
  host->register_motion(host->host_data, &d);
  return 0;
}
extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry = DOODLE_PLUGIN_DESCRIPTOR("swapper", "1", "", init, nullptr);
  return &entry;
}
