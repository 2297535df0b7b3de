#include "plan_outputs.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "cli_common.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/frontend/atomic_file.hpp"
#include "tie/frontend/subprocess.hpp"
#include "tie/planners/propagator.hpp"

namespace tie::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPython = "/usr/bin/python3";  // Debian's, the one with matplotlib
// What matplotlib's savefig writes, by file name extension.
constexpr std::array<const char*, 12> kImageTypes = {".eps",  ".jpeg", ".jpg",  ".pdf",
                                                     ".pgf",  ".png",  ".ps",   ".svg",
                                                     ".svgz", ".tif",  ".tiff", ".webp"};

std::string lastLine(const std::string& text) {
  std::string trimmed = text.substr(0, text.find_last_not_of("\r\n") + 1);
  const std::size_t newline = trimmed.find_last_of('\n');
  return newline == std::string::npos ? trimmed : trimmed.substr(newline + 1);
}

// A private folder for the plot document: made by mkdtemp (mode 0700, a name nobody can guess or
// plant a link at), removed with its file when done.
class PrivateFolder {
 public:
  PrivateFolder() {
    std::string pattern = (fs::temp_directory_path() / "tie-plot-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw EngineError("cannot make a temporary folder for the plot document in " +
                        fs::temp_directory_path().string() + " (" + std::strerror(errno) + ")");
    path_ = pattern;
  }
  ~PrivateFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  PrivateFolder(const PrivateFolder&) = delete;
  PrivateFolder& operator=(const PrivateFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Writes `text` to a new file (O_EXCL | O_NOFOLLOW: never through a link or over a file).
void writeNewFile(const fs::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) throw EngineError(path.string() + ": cannot create (" + std::strerror(errno) + ")");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      throw EngineError(path.string() + ": cannot write (" + std::strerror(err) + ")");
    }
    done += std::size_t(n);
  }
  if (::close(fd) != 0)
    throw EngineError(path.string() + ": cannot write (" + std::strerror(errno) + ")");
}

}  // namespace

void checkOutputFile(const std::string& flag, const std::string& path) {
  const auto refuse = [&](const std::string& why) {
    throw InputError(flag + ": " + (path.empty() ? "''" : path) + ": " + why);
  };
  if (path.empty()) refuse("an empty path");
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) refuse("is a folder");
  if (fs::exists(status) && !fs::is_regular_file(status)) refuse("is not a regular file");
  const fs::path folder = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : ".";
  if (!fs::is_directory(folder, ec)) refuse("the folder " + folder.string() + " does not exist");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    refuse("cannot write into " + folder.string() + " (" + std::strerror(errno) + ")");
  if (fs::exists(status) && ::access(path.c_str(), W_OK) != 0)
    refuse("cannot write (" + std::string(std::strerror(errno)) + ")");
}

void checkPlotFile(const std::string& path) {
  checkOutputFile("--plot", path);
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (std::find(kImageTypes.begin(), kImageTypes.end(), extension) == kImageTypes.end()) {
    std::string types;
    for (const char* t : kImageTypes) types += (types.empty() ? "" : ", ") + std::string(t + 1);
    throw InputError("--plot: " + path + ": not an image type the plot can be written as (" +
                     types + ")");
  }
  if (::access(kPython, X_OK) != 0)
    throw InputError("--plot: needs " + std::string(kPython) + " with matplotlib (" +
                     std::strerror(errno) + ")");
  const std::string script = scriptsDir() + "/plot_plan.py";
  std::error_code ec;
  if (!fs::is_regular_file(script, ec))
    throw InputError("--plot: the plotting script " + script + " is missing");
}

nlohmann::ordered_json plotDocument(const Problem& p, double step,
                                    const nlohmann::ordered_json& plan, const BatchSST& sst) {
  const SearchTree& tree = sst.tree();
  const LinearPropagator prop(p.system, step);
  nlohmann::ordered_json edges = nlohmann::ordered_json::array();
  Eigen::VectorXd a(p.dimension()), b(p.dimension());
  for (VertexId v = 0; v < tree.capacity(); ++v) {
    if (!tree.alive(v) || tree.parent(v) == kNoVertex) continue;
    a = tree.state(tree.parent(v));
    nlohmann::ordered_json line = nlohmann::ordered_json::array({toJson(a)});
    for (int s = 0; s < tree.steps(v); ++s) {
      prop.step(a, tree.control(v), b);
      std::swap(a, b);
      line.push_back(toJson(a));
    }
    edges.push_back({{"active", tree.active(v)}, {"points", line}});
  }
  nlohmann::ordered_json doc = plan;
  doc["tree"] = std::move(edges);
  nlohmann::ordered_json boxes = nlohmann::ordered_json::array();
  for (const auto& box : p.obstacles.state_boxes)
    boxes.push_back({toJson(box.lower), toJson(box.upper)});
  doc["problem_geometry"] = {
      {"state_bounds", {toJson(p.state_bounds.lower), toJson(p.state_bounds.upper)}},
      {"state_boxes", boxes},
      {"start", toJson(p.start)},
      {"goal", {{"center", toJson(p.goal.center)}, {"radius", p.goal.radius}}}};
  if (p.goal.partial()) doc["problem_geometry"]["goal"]["indices"] = p.goal.indices;
  return doc;
}

std::optional<std::string> saveTree(const std::string& path, const nlohmann::ordered_json& doc) {
  try {
    writeFileAtomically(path, doc.dump());
  } catch (const std::exception& e) {
    return "--save-tree: " + std::string(e.what());
  }
  return std::nullopt;
}

std::optional<std::string> drawPlot(const std::string& path, const nlohmann::ordered_json& doc) {
  const std::string script = scriptsDir() + "/plot_plan.py";
  ProgramOutput r;
  try {
    const PrivateFolder folder;
    const fs::path document = folder.path() / "plan.json";
    writeNewFile(document, doc.dump());
    // No shell: an argument vector, so no character of the paths is interpreted.
    r = runProgram(kPython, {script, document.string(), "--out", path});
  } catch (const std::exception& e) {
    return "--plot: " + path + " not drawn: " + e.what();
  }
  if (r.status == 0) {
    // The script's own messages, never on stdout (that is the plan's).
    std::fputs(r.out.c_str(), stderr);
    std::fputs(r.err.c_str(), stderr);
    return std::nullopt;
  }
  const std::string reason = lastLine(r.err.empty() ? r.out : r.err);
  return "--plot: " + path + " not drawn: " + script + " exited with status " +
         std::to_string(r.status) + (reason.empty() ? "" : ": " + reason);
}

}  // namespace tie::cli
