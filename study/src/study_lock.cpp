#include "tie/study/study_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tie/engine/input_error.hpp"

namespace tie::study {

StudyLock::StudyLock(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "study.lock";
  // Never through a link, and never a FIFO (an open for writing would wait for a reader).
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(file.string() + ": cannot open the study's lock (" + std::strerror(errno) +
                     ")");
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(file.string() + ": cannot use it as the study's lock (not a regular file)");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    if (e == EWOULDBLOCK)
      throw InputError(dir.string() +
                       ": another tie study is running in this folder or submitting it to Slurm "
                       "(it holds " +
                       file.string() + ")");
    throw InputError(file.string() + ": cannot lock it (" + std::strerror(e) + ")");
  }
}

StudyLock::~StudyLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace tie::study
