/* A plugin in plain C that goes through its whole life: init writes "init" to $DOODLE_TEST_MARKER,
 * logs (plainly and through the "doodle.log" extension), asks for an extension no host has and
 * says what it got; deinit writes "deinit" (or what went wrong) and logs once more. Written in C
 * so that plugin.h is compiled as the C it claims to be. */
#include <doodle/plugin.h>

#include <stdio.h>
#include <stdlib.h>

static const doodle_host* kept_host = NULL;

static void mark(const char* line) {
  const char* marker = getenv("DOODLE_TEST_MARKER");
  FILE* file = marker ? fopen(marker, "a") : NULL;
  if (!file) return;
  fprintf(file, "%s\n", line);
  fclose(file);
}

static int never(void* user, const doodle_gesture* gesture, const doodle_thresholds* thresholds,
                 doodle_identification* out) {
  (void)user, (void)gesture, (void)thresholds, (void)out;
  return 0;
}

static int init(const doodle_host* host) {
  char line[200];
  const doodle_host_log* log;
  doodle_motion_desc step = {0};
  mark("init");
  kept_host = host;
  host->log(host->host_data, "hello from init");
  snprintf(line, sizeof line, "host ABI %u.%u, struct_size %u", (unsigned)host->abi_version, (unsigned)host->abi_minor,
           (unsigned)host->struct_size);
  host->log(host->host_data, line);
  log = (const doodle_host_log*)host->get_extension(host, DOODLE_EXTENSION_LOG);
  if (!log || !DOODLE_HAS_FIELD(log, doodle_host_log, log)) return 6;
  log->log(host, DOODLE_LOG_WARNING, "a warning from init");
  if (host->get_extension(host, "doodle.no_such_extension") || host->get_extension(host, NULL)) {
    host->log(host->host_data, "doodle.no_such_extension: not NULL");
    return 5;
  }
  host->log(host->host_data, "doodle.no_such_extension: NULL");
  step.struct_size = sizeof step;
  step.name = "lifecycle_step";
  step.expression = "h";
  step.identify = never;
  return host->register_motion(host->host_data, &step);
}

static void deinit(const doodle_host* host) {
  mark(host == kept_host ? "deinit" : "deinit with another host");
  host->log(host->host_data, "goodbye from deinit");
}

DOODLE_PLUGIN_EXPORT const doodle_plugin_descriptor* doodle_plugin_entry(void) {
  static const doodle_plugin_descriptor entry =
      DOODLE_PLUGIN_DESCRIPTOR("lifecycle", "1", "init, log, extensions, deinit", init, deinit);
  return &entry;
}
