#include "tie/frontend/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tie/engine/input_error.hpp"

namespace tie::frontend {
namespace {

void fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError(path.string() + ": cannot write (" + what + ")");
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const std::string what = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      fail(path, what);
    }
    done += std::size_t(w);
  }
  // Durable before it becomes visible: a crash after the rename never exposes an empty file.
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string what = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail(path, what);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string what = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail(path, what);
  }
  // The rename itself is durable once the folder is synced.
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

bool isAtomicTemporary(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  const auto pos = name.rfind(".tmp.");
  if (pos == std::string::npos || pos + 5 >= name.size()) return false;
  return name.find_first_not_of("0123456789", pos + 5) == std::string::npos;
}

}  // namespace tie::frontend
