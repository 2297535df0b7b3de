#include "tie/frontend/input_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tie/engine/input_error.hpp"

namespace fs = std::filesystem;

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
