#include "cli_common.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "tie/engine/input_error.hpp"
#include "tie/engine/problem_file.hpp"

namespace tie::cli {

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

double parseCost(const std::string& text) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || ptr != last) {
    throw InputError("--cost: '" + text + "' is not a number");
  }
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw InputError("--cost: must be > 0 and finite, got '" + text + "'");
  }
  return value;
}

void printJson(const nlohmann::ordered_json& document) {
  const std::string text = document.dump() + "\n";
  std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
  std::cout.flush();
}

}  // namespace tie::cli
