#include "tie/frontend/input_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "tie/engine/input_error.hpp"

namespace fs = std::filesystem;

namespace tie::frontend {

namespace {

const char* fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string readRegularFile(const std::string& path, std::int64_t max_bytes) {
  const auto refuse = [&](const std::string& why) -> std::string {
    throw InputError(path + ": cannot read: " + why);
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    struct stat st {};
    if (e == ELOOP && ::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
      return refuse("a symbolic link (not followed)");
    return refuse(std::strerror(e));
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return refuse(std::strerror(errno));
  if (!S_ISREG(st.st_mode)) return refuse(fileKind(st.st_mode));
  const std::string limit = "larger than " + std::to_string(max_bytes) + " bytes";
  if (st.st_size > max_bytes) return refuse(limit);
  // Read to the end, but never past the limit: the file may grow while it is read.
  std::string text(std::size_t(st.st_size), '\0');
  std::size_t done = 0;
  for (;;) {
    if (done == text.size()) {
      if (std::int64_t(text.size()) > max_bytes) return refuse(limit);
      text.resize(text.size() + 4096);
    }
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return refuse(std::strerror(errno));
    if (n == 0) break;
    done += std::size_t(n);
  }
  text.resize(done);
  if (std::int64_t(done) > max_bytes) return refuse(limit);
  return text;
}

std::string dataDir(const char* env, const char* installed, const char* probe,
                    const char* build_tree) {
  if (const char* value = std::getenv(env)) return value;
  if (installed) {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      const fs::path dir = (exe.parent_path() / installed).lexically_normal();
      if (fs::exists(dir / probe, ec)) return dir.string();
    }
  }
  return build_tree;
}

std::string shippedProblemsDir() {
  return dataDir("TIE_PROBLEMS_DIR", TIE_INSTALLED_PROBLEMS_DIR, "toy2d.yaml", TIE_PROBLEMS_DIR);
}

std::string scriptsDir() {
  return dataDir("TIE_SCRIPTS_DIR", TIE_INSTALLED_SCRIPTS_DIR, "plot_plan.py", TIE_SCRIPTS_DIR);
}

std::vector<std::string> shippedProblemNames() {
  std::vector<std::string> names;
  std::error_code ec;
  const std::string dir = shippedProblemsDir();
  if (!fs::is_directory(dir, ec)) return names;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolveProblem(const std::string& arg, const std::string& what) {
  std::error_code ec;
  if (fs::is_regular_file(arg, ec)) return arg;
  const bool bare = !arg.empty() && arg.find('/') == std::string::npos &&
                    fs::path(arg).extension() != ".yaml" && arg != "." && arg != "..";
  if (!bare) return arg;  // a path: the reader says why it cannot be read
  const fs::path shipped = fs::path(shippedProblemsDir()) / (arg + ".yaml");
  if (fs::is_regular_file(shipped, ec)) return shipped.string();
  std::string names;
  for (const std::string& n : shippedProblemNames()) names += (names.empty() ? "" : ", ") + n;
  throw InputError(what + ": '" + arg + "' is neither a problem file nor a shipped problem (" +
                   names + ")");
}

ProblemFile loadProblemArgument(const std::string& arg, const std::string& what) {
  return loadProblemFile(resolveProblem(arg, what));
}

}  // namespace tie::frontend
