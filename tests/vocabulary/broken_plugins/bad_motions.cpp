// Registers one good motion and several broken ones: a bad expression, a duplicate name (walk,
// which the locomotion plugin owns), a missing callback. Only the good one may land.
#include <doodle/plugin.h>
static int accept(void*, const doodle_gesture*, const doodle_thresholds*, doodle_identification*) { return 1; }
static doodle_motion_desc make(const char* name, const char* expression, doodle_identify_fn fn) {
  doodle_motion_desc d = {};
  d.struct_size = sizeof(d);
  d.name = name;
  d.expression = expression;
  d.identify = fn;
  return d;
}
static int init(const doodle_host* host) {
  doodle_motion_desc good = make("cartwheel", "gggg", accept);
  doodle_motion_desc bad_expression = make("broken", "a(b", accept);
  doodle_motion_desc duplicate = make("walk", "ab", accept);
  doodle_motion_desc no_callback = make("lazy", "h", nullptr);
  host->register_motion(host->host_data, &good);
  host->register_motion(host->host_data, &bad_expression);
  host->register_motion(host->host_data, &duplicate);
  host->register_motion(host->host_data, &no_callback);
  return 0;
}
extern "C" DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry = DOODLE_PLUGIN_DESCRIPTOR("bad_motions", "1", "", init, nullptr);
  return &entry;
}
