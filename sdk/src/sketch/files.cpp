// The atomic writer: mkstemp beside the target (two processes never share a temporary), write
// everything, fsync, rename, fsync the folder so that the rename itself survives a power cut.
#include <doodle/files.hpp>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace doodle {

Result<bool> check_replaceable_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  auto status = fs::status(path, error);
  if (fs::is_directory(status)) return make_error(path, "cannot write: it is a directory");
  // A device, FIFO or socket is not a file to replace (rename would remove /dev/full itself).
  if (fs::exists(status) && !fs::is_regular_file(status))
    return make_error(path, "cannot write: it is not a regular file");
  return true;
}

Result<bool> write_file_atomically(const std::string& path, std::string_view bytes) {
  namespace fs = std::filesystem;
  if (auto replaceable = check_replaceable_file(path); !replaceable) return replaceable;
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  std::string pattern = (folder / ("." + fs::path(path).filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  int fd = ::mkstemp(name.data());
  if (fd < 0) return make_error(path, std::string("cannot write: ") + std::strerror(errno));
  // A file that is replaced keeps its permissions (a private 0600 export stays private); a new
  // one gets 0644.
  struct stat existing {};
  ::fchmod(fd, ::stat(path.c_str(), &existing) == 0 ? existing.st_mode & 07777 : 0644);
  auto fail = [&](const char* what, int code) -> Result<bool> {
    ::unlink(name.data());
    return make_error(path, std::string("cannot write (") + what + "): " + std::strerror(code));
  };
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      int code = n < 0 ? errno : ENOSPC;
      ::close(fd);
      return fail("writing", code);
    }
    done += size_t(n);
  }
  if (::fsync(fd) != 0) {
    int code = errno;
    ::close(fd);
    return fail("flushing to disk", code);
  }
  if (::close(fd) != 0) return fail("closing", errno);
  if (auto replaceable = check_replaceable_file(path); !replaceable) {  // it may have come since
    ::unlink(name.data());
    return replaceable;
  }
  if (::rename(name.data(), path.c_str()) != 0) return fail("replacing the file", errno);
  if (int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY); dir >= 0) {
    ::fsync(dir);  // best effort: some file systems refuse fsync on a folder
    ::close(dir);
  }
  return true;
}

void prefer_huge_pages(const void* buffer, size_t bytes) {
  constexpr uintptr_t kHugePage = uintptr_t(2) << 20;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(buffer) + kHugePage - 1) & ~(kHugePage - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(buffer) + bytes) & ~(kHugePage - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

Result<std::string> read_text_file(const std::string& path, size_t max_bytes, const std::string& what) {
  // Only regular files are read: a directory reads as a huge size and a FIFO blocks forever. The
  // file is opened without blocking and judged by what was opened, so a FIFO put in its place
  // after a look at the path cannot hang the read.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    if (errno == EISDIR) return make_error(path, "is a folder, not a " + what);
    return make_error(path, "cannot open file");
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) return make_error(path, "cannot read file");
  if (S_ISDIR(info.st_mode)) return make_error(path, "is a folder, not a " + what);
  if (!S_ISREG(info.st_mode)) return make_error(path, "is not a regular file (a pipe or a device?)");
  if (size_t(info.st_size) > max_bytes)
    return make_error(path, "file too large (" + std::to_string(info.st_size) + " bytes)");
  std::string text;
  text.reserve(size_t(info.st_size));
  prefer_huge_pages(text.data(), size_t(info.st_size));
  text.resize(size_t(info.st_size));
  size_t done = 0;
  while (done < text.size()) {
    ssize_t got = ::read(fd, text.data() + done, text.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return make_error(path, std::string("cannot read file: ") + std::strerror(errno));
    if (got == 0) break;  // it shrank while read: what is there
    done += size_t(got);
  }
  text.resize(done);
  return text;
}

}  // namespace doodle
