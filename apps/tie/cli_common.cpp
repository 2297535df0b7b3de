#include "cli_common.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>

#include "tie/engine/input_error.hpp"

namespace tie::cli {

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

void writeStdout(std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(STDOUT_FILENO, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      // write() returns 0 only for a zero-length request; treat it as the device refusing more.
      const int err = n < 0 ? errno : ENOSPC;
      throw InputError("stdout: cannot write (" + std::string(std::strerror(err)) + ")");
    }
    text.remove_prefix(std::size_t(n));
  }
}

void closeStdout() {
  // Some file systems (NFS) report a failed write only when the file is closed.
  if (::close(STDOUT_FILENO) != 0 && errno != EINTR && errno != EBADF)
    throw InputError("stdout: cannot write (" + std::string(std::strerror(errno)) + ")");
}

void printJson(const nlohmann::ordered_json& document) {
  writeStdout(document.dump() + "\n");
}

CLI::Option* addProblemArgument(CLI::App& cmd, std::string& problem) {
  return cmd.add_option("problem", problem, "Problem file (YAML) or the name of a shipped problem")
      ->required();
}

void nameOptionValues(CLI::App& app) {
  // One name per option: the same flag means the same kind of value in every subcommand.
  static const std::map<std::string, std::string> kNames = {
      {"problem", "PROBLEM"},
      {"--method", "METHOD"},
      {"--directions", "K"},
      {"--substeps", "N"},
      {"--cost", "T"},
      {"--count", "N"},
      {"--seed", "S"},
      {"--n-s", "K"},
      {"--sampler", "SAMPLER"},
      {"--proposal", "PROPOSAL"},
      {"--points", "PATH"},
      {"--times", "T1,T2,..."},
      {"--strategy", "STRATEGY"},
      {"--tau-grid", "GRID"},
      {"--tree-recheck", "ON|OFF"},
      {"--goal-connection", "ON|OFF"},
      {"--refinement", "ON|OFF"},
      {"--directed-controls", "K"},
      {"--steer-every", "N"},
      {"--time", "SECONDS"},
      {"--iterations", "N"},
      {"--threads", "N"},
      {"--batch", "N"},
      {"--plot", "PATH"},
      {"--save-tree", "PATH"},
      {"--from", "X1,...,XN"},
      {"--step", "SECONDS"},
      {"--max-steps", "N"},
      {"--problems", "P1,P2,..."},
      {"--strategies", "S1,S2,..."},
      {"--trials", "N"},
      {"--jobs", "J"},
      {"--clock", "CLOCK"},
      {"--out", "DIR"},
      {"--verify", "DIR"},
      {"--executor", "EXECUTOR"},
      {"--slurm-partition", "NAME"},
      {"--slurm-max-running", "K"},
      {"--slurm-time", "TIME"},
      {"--slurm-trials-per-task", "N"},
      {"--slurm-sbatch-arg", "ARG"},
      {"--run-task", "K"},
  };
  for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    for (CLI::Option* option : sub->get_options()) {
      std::string name = option->get_name(false, true);  // "--time", or "problem"
      if (const auto comma = name.find(','); comma != std::string::npos) name.resize(comma);
      const auto it = kNames.find(name);
      if (it == kNames.end()) continue;
      // A comma list of a study axis names its items in the plural.
      const bool list = option->get_expected_max() > 1 && name != "--times" &&
                        name != "--problems" && name != "--strategies";
      option->type_name(list ? it->second + ",..." : it->second);
    }
  }
}

}  // namespace tie::cli
