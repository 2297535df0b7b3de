// tie inside PROBLEM --cost T --points FILE: Algorithm 2 (vertex inclusion, sound tau grid) for
// every row of a CSV file (or stdin for "-"). A row is "t,x1,...,xn": the cost-to-come t, then
// the state. Blank lines and lines starting with '#' are skipped; any other bad row is an error
// naming the file and line.
//
//   {"problem", "cost", "inside": [bool, ...]}
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <vector>

#include "cli_common.hpp"
#include "points_file.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/text_file.hpp"
#include "tie/engine/vertex_inclusion.hpp"

namespace tie::cli {
namespace {

struct InsideArgs {
  std::string problem;
  std::string cost;
  std::string points;
};

// The whole file (or stdin for "-"); `name` is how messages refer to it.
std::string readAll(const std::string& path, const std::string& name) {
  const auto fail = [&](const char* what, int err) {
    throw InputError(name + ": " + what + ": " + std::strerror(err));
  };
  std::FILE* file = stdin;
  if (path != "-") {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail("cannot open", EISDIR);
    file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) fail("cannot open", errno);
  }
  const FileText in = tie::readAll(file, std::size_t(limits::kPointsFileBytes));
  if (file != stdin) std::fclose(file);
  if (in.read_errno != 0) fail("cannot read", in.read_errno);
  if (in.too_large) throw InputError(name + ": larger than 1 GiB; not a points file");
  std::string text = in.text;
  return text;
}

void runInside(const InsideArgs& args) {
  const double cost = parseCost(args.cost);
  const auto [problem, config] = loadProblemArgument(args.problem);
  const std::string name = args.points == "-" ? "<stdin>" : args.points;
  const std::vector<Point> points =
      parsePoints(readAll(args.points, name), name, problem.dimension());

  const ReachLibrary library = ReachLibrary::build(problem, ReachOptions::fromParams(config.tie));
  const VertexInclusion inclusion(library);
  nlohmann::ordered_json inside = nlohmann::ordered_json::array();
  for (const Point& p : points) inside.push_back(inclusion.include(p.x, p.t, cost));

  nlohmann::ordered_json document;
  document["problem"] = problem.name;
  document["cost"] = cost;
  document["inside"] = std::move(inside);
  printJson(document);
}

}  // namespace

void addInsideCommand(CLI::App& app) {
  auto args = std::make_shared<InsideArgs>();
  CLI::App* cmd = app.add_subcommand(
      "inside", "Algorithm 2 (vertex inclusion) for each row t,x1..xn of a CSV file, as JSON");
  addProblemArgument(*cmd, args->problem);
  cmd->add_option("--cost", args->cost, "Current best cost T (> 0, finite)")->required();
  cmd->add_option("--points", args->points,
                  "CSV file of rows t,x1,...,xn ('-' for stdin); '#' lines and blank lines "
                  "are skipped")
      ->required();
  cmd->callback([args] { runInside(*args); });
}

}  // namespace tie::cli
