// A shared module without the entry point.
extern "C" __attribute__((visibility("default"))) int not_a_doodle_plugin(void) { return 42; }
