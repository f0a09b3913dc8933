#include "common/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <unistd.h>

#include "common/error.h"

namespace asl {
namespace {

std::string ErrnoText() { return std::strerror(errno); }

// A random suffix so that two writers of the same file never share a temporary.
std::string TemporarySuffix() {
  std::random_device device;
  std::ostringstream out;
  out << ".tmp." << ::getpid() << "." << std::hex << device();
  return out.str();
}

}  // namespace

void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  const std::filesystem::path folder =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(folder)) {
    throw InputError(path.string() + ": cannot write: folder '" + folder.string() +
                     "' does not exist (create it first)");
  }
  const std::string temporary = path.string() + TemporarySuffix();
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(path.string() + ": cannot write: " + ErrnoText() +
                     " (check that the folder is writable)");
  }
  // write everything, then flush to disk before the rename makes it visible
  const char* data = contents.data();
  size_t remaining = contents.size();
  while (remaining > 0) {
    const ssize_t written = ::write(fd, data, remaining);
    if (written < 0) {
      if (errno == EINTR) continue;
      const std::string reason = ErrnoText();
      ::close(fd);
      ::unlink(temporary.c_str());
      throw InputError(path.string() + ": write failed: " + reason + " (is the disk full?)");
    }
    data += written;
    remaining -= static_cast<size_t>(written);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string reason = ErrnoText();
    ::unlink(temporary.c_str());
    throw InputError(path.string() + ": write failed: " + reason);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = ErrnoText();
    ::unlink(temporary.c_str());
    throw InputError(path.string() + ": cannot replace the file: " + reason);
  }
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string() + ": cannot open: " +
                     (std::filesystem::exists(path) ? "permission denied" : "no such file") +
                     " (check the path)");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": read failed");
  return buffer.str();
}

}  // namespace asl
