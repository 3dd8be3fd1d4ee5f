// A plugin built against the header of ABI 1, whose descriptor ended after init (no minor, no
// deinit) and whose structs had no struct_size: the host must refuse it by its first field alone.
#include <cstdint>
#include <cstdlib>
namespace {
struct abi_one_descriptor {
  uint32_t abi_version;
  const char* name;
  const char* version;
  const char* description;
  int (*init)(const void* host);
};
int init(const void*) { std::abort(); }
}  // namespace
extern "C" __attribute__((visibility("default"))) const abi_one_descriptor* doodle_plugin_entry(void) {
  static const abi_one_descriptor entry = {1, "abi_one", "1", "", init};
  return &entry;
}
