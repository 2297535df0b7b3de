#include "tie/frontend/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tie/engine/input_error.hpp"

namespace tie::frontend {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError(path.string() + ": cannot write (" + what + ")");
}

// What a failed open, write or flush left in errno, as text.
std::string lastError() {
  return std::strerror(errno);
}

// Writes all of `text`; false with errno set on failure (ENOSPC for a short write that made no
// progress).
bool writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) return false;
    if (w == 0) {
      errno = ENOSPC;
      return false;
    }
    done += std::size_t(w);
  }
  return true;
}

// The temporary, created exclusively. Its name holds our pid, so an entry already there is a
// leftover of a killed process that had our pid, or planted: it is removed (unlink removes a
// link, not what it points to) and the creation tried once more.
int createTemporary(const std::filesystem::path& tmp) {
  const int flags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  int fd = ::open(tmp.c_str(), flags, 0644);
  if (fd < 0 && errno == EEXIST && ::unlink(tmp.c_str()) == 0)
    fd = ::open(tmp.c_str(), flags, 0644);
  return fd;
}

// The folder's entry of a rename is durable once the folder is flushed. File systems that cannot
// flush a folder say EINVAL; there is nothing more to do on those.
void syncFolder(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) fail(path, "cannot open its folder to flush it: " + lastError());
  const bool synced = ::fsync(dfd) == 0 || errno == EINVAL;
  const std::string what = lastError();
  ::close(dfd);
  if (!synced) fail(path, "cannot flush its folder: " + what);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  const int fd = createTemporary(tmp);
  if (fd < 0) fail(path, "cannot create " + tmp.string() + ": " + lastError());
  // Durable before it becomes visible: a crash after the rename never exposes an empty file.
  if (!writeAll(fd, text) || ::fsync(fd) != 0) {
    const std::string what = lastError();
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(path, what);
  }
  if (::close(fd) != 0 || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string what = lastError();
    ::unlink(tmp.c_str());
    fail(path, what);
  }
  syncFolder(path);
}

void appendToFile(const std::filesystem::path& path, const std::string& text) {
  // O_NONBLOCK: a FIFO in the file's place is refused at once instead of waiting for a reader
  // (it makes no difference to a regular file).
  const int fd = ::open(path.c_str(),
                        O_WRONLY | O_APPEND | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, lastError());
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const std::string what = lastError();
    ::close(fd);
    fail(path, what);
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    fail(path, "not a regular file");
  }
  if (!writeAll(fd, text) || ::fsync(fd) != 0) {
    const std::string what = lastError();
    // All or nothing: what a short write added is cut off again.
    const bool undone = ::ftruncate(fd, st.st_size) == 0;
    ::close(fd);
    fail(path, what + (undone ? "" : "; and it could not be cut back to its old length"));
  }
  if (::close(fd) != 0) fail(path, lastError());
}

bool isAtomicTemporary(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  const auto pos = name.rfind(".tmp.");
  if (pos == std::string::npos || pos + 5 >= name.size()) return false;
  return name.find_first_not_of("0123456789", pos + 5) == std::string::npos;
}

}  // namespace tie::frontend
