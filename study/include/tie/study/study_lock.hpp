#pragma once
// One writer per study folder: a local run and a Slurm submission hold DIR/study.lock (an
// exclusive flock, released when the process ends, however it ends) for as long as they write
// the folder's header, records and scripts. The trials a local run forks inherit it; the tasks
// of a Slurm job array do not take it (each writes only its own records).
#include <filesystem>

namespace tie::study {

class StudyLock {
 public:
  // InputError naming the folder when another process holds the lock or it cannot be taken.
  explicit StudyLock(const std::filesystem::path& dir);
  ~StudyLock();
  StudyLock(const StudyLock&) = delete;
  StudyLock& operator=(const StudyLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace tie::study
