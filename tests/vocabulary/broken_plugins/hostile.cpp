// Plugins that crash, hang or quit, built from this one file into five test-only modules
// (tests/CMakeLists.txt defines HOSTILE_<WAY> and the module's name, test-plugins/<name>.so):
//   crash_init      its init dereferences null          crash_identify  its identify does
//   hang_identify   its identify never returns          exit_init       its init calls _exit(0)
//   fragile         its identify crashes only on an arc higher than 2.5 m (no trial gesture is),
//                   so it passes its trial run and crashes later, on that gesture.
// Each registers one motion named as the module, asked before every bundled one.
#include <doodle/plugin.h>

#include <unistd.h>

namespace {

[[maybe_unused]] void crash() {
  volatile int* nowhere = nullptr;
  *nowhere = 1;
}

int identify(void*, const doodle_gesture* gesture, const doodle_thresholds*, doodle_identification*) {
#if defined(HOSTILE_CRASH_IDENTIFY)
  crash();
#elif defined(HOSTILE_HANG_IDENTIFY)
  for (volatile bool forever = true; forever;) {
  }
#elif defined(HOSTILE_FRAGILE)
  if (gesture->height > 2.5) crash();
#endif
  (void)gesture;
  return 0;
}

int init(const doodle_host* host) {
#if defined(HOSTILE_CRASH_INIT)
  crash();
#elif defined(HOSTILE_EXIT_INIT)
  _exit(0);
#endif
  doodle_motion_desc d = {};
  d.struct_size = sizeof(d);
  d.name = HOSTILE_NAME;
  d.expression = "[abefgh]+";
  d.priority = 1000;
  d.identify = identify;
  return host->register_motion(host->host_data, &d);
}

}  // namespace

extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry = DOODLE_PLUGIN_DESCRIPTOR(HOSTILE_NAME, "1", "", init, nullptr);
  return &entry;
}
