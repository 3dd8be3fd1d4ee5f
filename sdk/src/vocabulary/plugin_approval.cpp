// The user's plugin approvals (approved-plugins.json in the config folder): a module is approved
// as the file it was when approved (canonical path, size and the SHA-256 of its bytes), so
// replacing an approved module with other code asks again, whatever its size and times say (a
// probe replaced one with code of the same size and put its old modification time back). The
// bytes hashed are read from the descriptor the module is then loaded from (ModuleFile).
#include <doodle/files.hpp>
#include <doodle/json_text.hpp>
#include <doodle/vocabulary.hpp>

#include <openssl/evp.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include "vocabulary/plugin_host.hpp"

namespace doodle {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

fs::path approvals_file() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && fs::path(xdg).is_absolute()) return fs::path(xdg) / "doodle/approved-plugins.json";
  const char* home = std::getenv("HOME");
  if (home && fs::path(home).is_absolute()) return fs::path(home) / ".config/doodle/approved-plugins.json";
  return {};
}

// The SHA-256 of the bytes of the file open as `fd` in hex (read from its start with pread, so the
// descriptor can be loaded from after), or empty when it cannot be read.
std::string sha256_of_descriptor(int fd) {
  EVP_MD_CTX* context = EVP_MD_CTX_new();
  if (!context) return {};
  bool ok = EVP_DigestInit_ex(context, EVP_sha256(), nullptr) == 1;
  std::array<char, 1 << 16> buffer;
  for (off_t offset = 0; ok;) {
    ssize_t n = ::pread(fd, buffer.data(), buffer.size(), offset);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = n == 0;
      break;
    }
    ok = EVP_DigestUpdate(context, buffer.data(), static_cast<size_t>(n)) == 1;
    offset += n;
  }
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  ok = ok && EVP_DigestFinal_ex(context, digest.data(), &length) == 1;
  EVP_MD_CTX_free(context);
  if (!ok) return {};
  static const char* hex = "0123456789abcdef";
  std::string text;
  for (unsigned int i = 0; i < length; ++i) text += {hex[digest[i] >> 4], hex[digest[i] & 15]};
  return text;
}

// The identity of a module file as approved, its bytes those of `fd`: empty when it cannot be read.
json module_identity(const std::string& module_path, int fd) {
  std::error_code error;
  fs::path canonical = fs::canonical(module_path, error);
  struct stat info {};
  if (error || ::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) return json();
  std::string digest = sha256_of_descriptor(fd);
  if (digest.empty()) return json();
  return {{"path", canonical.string()}, {"size", static_cast<long long>(info.st_size)}, {"sha256", digest}};
}

// The identity of the module file at `module_path` as it is now.
json module_identity(const std::string& module_path) {
  auto file = ModuleFile::open(module_path);
  return file ? module_identity(module_path, file->fd()) : json();
}

json read_approvals() {
  fs::path file = approvals_file();
  if (file.empty()) return json::array();
  std::ifstream in(file, std::ios::binary);
  if (!in) return json::array();
  std::stringstream text;
  text << in.rdbuf();
  // A broken store approves nothing: the user is asked again, which is the safe side.
  json root = json::parse(text.str(), nullptr, false);
  if (!root.is_object() || !root.contains("approved") || !root["approved"].is_array()) return json::array();
  return root["approved"];
}

}  // namespace

bool plugin_is_approved(const std::string& module_path) {
  auto file = ModuleFile::open(module_path);
  return file && module_is_approved(module_path, file->fd());
}

bool module_is_approved(const std::string& module_path, int fd) {
  json identity = module_identity(module_path, fd);
  if (identity.is_null()) return false;
  for (const auto& entry : read_approvals())
    if (entry == identity) return true;
  return false;
}

Result<bool> approve_plugin(const std::string& module_path) {
  json identity = module_identity(module_path);
  if (identity.is_null()) return make_error(module_path, "cannot approve: not a readable file");
  fs::path file = approvals_file();
  if (file.empty()) return make_error("approved-plugins.json", "no HOME or XDG_CONFIG_HOME to keep approvals in");
  json approved = json::array();
  for (const auto& entry : read_approvals())
    if (!entry.is_object() || entry.value("path", "") != identity["path"]) approved.push_back(entry);
  approved.push_back(identity);
  std::error_code error;
  fs::create_directories(file.parent_path(), error);
  if (error) return make_error(file.parent_path().string(), "cannot create: " + error.message());
  return write_file_atomically(file.string(), dump_json(json{{"approved", approved}}, 2) + "\n");
}

}  // namespace doodle
