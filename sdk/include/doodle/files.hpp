// Writing files so that no reader ever sees half of one: the one atomic writer of the SDK.
#pragma once
#include <doodle/diagnostics.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace doodle {

// Writes `bytes` to a temporary with a unique name in the target's folder, fsyncs it, renames it
// over `path` and fsyncs the folder. On any failure (full disk, read-only folder, a directory in
// the way) the temporary is removed, an earlier file at `path` is untouched, and the error says
// what failed. A file that is replaced keeps its permission bits.
Result<bool> write_file_atomically(const std::string& path, std::string_view bytes);

// Whether `path` may be replaced by a file doodle writes: it is absent, or a regular file (a link
// to one counts). A directory, a device (/dev/full), a FIFO or a socket in the way is refused
// ("cannot write: it is not a regular file"), so that it is left as it was: a rename over it would
// put a file where the device or the pipe was. Outputs check before the work, and again just
// before they move into place.
Result<bool> check_replaceable_file(const std::string& path);

// The bytes of a regular file of at most max_bytes; a folder, a pipe or a device is refused
// before it is opened ("is a folder, not a <what>"). Errors are located at `path`.
Result<std::string> read_text_file(const std::string& path, size_t max_bytes, const std::string& what);

// Asks for 2 MB pages (transparent huge pages) for the whole huge pages inside a buffer that is
// reserved and not yet written: a long doodle's text and points otherwise cost a page fault every
// 4 KB, a quarter of `recognize` on a 30 MB file. A kernel that refuses changes nothing.
void prefer_huge_pages(const void* buffer, size_t bytes);

}  // namespace doodle
