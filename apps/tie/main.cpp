// tie: the command-line entry point. Exit status (docs/cli.md, "General"): 0 ok, 2 bad input
// or usage or a failed write to stdout (message on stderr), 1 internal failure; `tie plan` adds 3
// (its plan is on stdout, --plot or --save-tree failed) and 128 + the signal when interrupted.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/input_reporter.hpp"
#include "tie/frontend/version.hpp"
#include "tie/kernels/isa.hpp"

namespace {

std::vector<std::string> subcommandNames(CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

// "did you mean" for the first option of the command line that `sub` does not know; empty if
// every option is known (the extra argument is something else, CLI11's message says what).
std::string unknownOptionMessage(const CLI::App& sub, int argc, char** argv) {
  std::vector<std::string> known;
  for (const CLI::Option* o : sub.get_options()) {
    for (const std::string& name : o->get_lnames()) known.push_back("--" + name);
    for (const std::string& name : o->get_snames()) known.push_back("-" + name);
  }
  for (int i = 2; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.size() < 2 || arg[0] != '-' || (arg[1] >= '0' && arg[1] <= '9') || arg[1] == '.')
      continue;  // a value (negative numbers included), not an option
    arg = arg.substr(0, arg.find('='));
    if (std::find(known.begin(), known.end(), arg) != known.end()) continue;
    const auto near = tie::input::suggestion(arg, known);
    return sub.get_name() + ": unknown option '" + arg + "' (" +
           (near ? "did you mean '" + *near + "'?" : "see tie " + sub.get_name() + " --help") + ")";
  }
  return "";
}

int run(int argc, char** argv) {
  CLI::App app{"tie: time-informed exploration for time-optimal kinodynamic planning", "tie"};
  app.require_subcommand(1, 1);
  // A function, so that the ISA is chosen (and a bad TIE_ISA refused) only when asked for.
  app.set_version_flag(
      "--version", [] { return tie::frontend::versionLine(tie::kernels::isaDescription()); },
      "Print the version and the vector ISA the kernels run with, then exit");
  tie::cli::addReachCommand(app);
  tie::cli::addSampleCommand(app);
  tie::cli::addInsideCommand(app);
  tie::cli::addTightnessCommand(app);
  tie::cli::addPlanCommand(app);
  tie::cli::addStudyCommand(app);
  tie::cli::addBoundCommand(app);
  tie::cli::nameOptionValues(app);
  if (argc == 1) {
    // A first try: what tie is and what it can do, not an error.
    tie::cli::writeStdout(app.help());
    tie::cli::closeStdout();
    return 0;
  }
  if (argv[1][0] != '-') {
    const std::vector<std::string> names = subcommandNames(app);
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      const auto near = tie::input::suggestion(argv[1], names);
      std::cerr << "tie: unknown subcommand '" << argv[1] << "' ("
                << (near ? "did you mean '" + *near + "'?"
                         : "expected one of " + tie::input::joinNames(names) + "; see tie --help")
                << ")\n";
      return tie::cli::kExitInput;
    }
  }
  try {
    app.parse(argc, argv);  // subcommand callbacks run here
  } catch (const CLI::Success& e) {
    // --help, --version: their text goes through writeStdout too (a failed write is exit 2).
    std::ostringstream out;
    const int status = app.exit(e, out, std::cerr);
    tie::cli::writeStdout(out.str());
    tie::cli::closeStdout();
    return status;
  } catch (const CLI::ExtrasError& e) {
    std::string message;
    for (const CLI::App* sub : app.get_subcommands())
      message = unknownOptionMessage(*sub, argc, argv);
    std::cerr << "tie: " << (message.empty() ? std::string(e.what()) : message) << "\n";
    return tie::cli::kExitInput;
  } catch (const CLI::ParseError& e) {
    std::cerr << "tie: " << e.what() << "\n";
    return tie::cli::kExitInput;
  } catch (const tie::cli::ExitWith& e) {
    // The subcommand has printed its result and its messages.
    tie::cli::closeStdout();
    return e.status;
  }
  tie::cli::closeStdout();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const tie::InputError& e) {
    std::cerr << "tie: error: " << e.what() << "\n";
    return tie::cli::kExitInput;
  } catch (const std::exception& e) {
    std::cerr << "tie: internal error: " << e.what() << "\n";
    return tie::cli::kExitInternal;
  }
}
