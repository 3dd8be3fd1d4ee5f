// A plugin built for another ABI major: the host must refuse it before calling init.
#include <doodle/plugin.h>
#include <cstdlib>
static int init(const doodle_host*) { std::abort(); }
extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry = {DOODLE_PLUGIN_ABI_MAJOR + 1, "wrong_abi", "1", "", init, 0, nullptr};
  return &entry;
}
