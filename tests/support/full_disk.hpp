// A full disk for a test, in process: a forked child enters a user and mount namespace of its own
// (nothing leaks to the machine), mounts a 64 KiB tmpfs and runs the test's code against it.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace doodle::test {

// Runs `body(disk)` in a child process with `disk` a freshly mounted, nearly full 64 KiB tmpfs;
// what body returns comes back. nullopt when the namespaces or the mount are refused here (a
// container without user namespaces), with why in `why_not`. The child shares nothing with the
// caller afterwards: body must report everything it found in the string it returns.
std::optional<std::string> on_full_disk(const std::function<std::string(const std::filesystem::path& disk)>& body,
                                        std::string* why_not = nullptr);

}  // namespace doodle::test
