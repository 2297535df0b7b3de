#include "tie/frontend/input_files.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tie/engine/input_error.hpp"
#include "tie/engine/problem_file.hpp"

namespace tie::frontend {

std::string readTextFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot read");
  std::ostringstream o;
  o << f.rdbuf();
  return o.str();
}

std::string dataDir(const char* env, const char* installed, const char* probe,
                    const char* build_tree) {
  if (const char* value = std::getenv(env)) return value;
  if (installed) {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      const std::filesystem::path dir = (exe.parent_path() / installed).lexically_normal();
      if (std::filesystem::exists(dir / probe, ec)) return dir.string();
    }
  }
  return build_tree;
}

Problem loadProblemArgument(const std::string& path) {
  return loadProblem(path);
}

}  // namespace tie::frontend
