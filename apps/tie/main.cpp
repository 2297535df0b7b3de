// tie: the command-line entry point. Exit status: 0 ok, 2 bad input or usage (message on
// stderr, nothing on stdout), 1 internal failure.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli_common.hpp"
#include "tie/engine/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tie: time-informed exploration for time-optimal kinodynamic planning", "tie"};
  app.require_subcommand(1, 1);
  tie::cli::addReachCommand(app);
  tie::cli::addSampleCommand(app);
  tie::cli::addInsideCommand(app);
  tie::cli::addTightnessCommand(app);
  tie::cli::addPlanCommand(app);
  tie::cli::addStudyCommand(app);
  tie::cli::addBoundCommand(app);
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "tie: unknown subcommand '" << argv[1] << "' (expected one of " << names
                << "; see tie --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);  // subcommand callbacks run here
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help
  } catch (const CLI::ParseError& e) {
    std::cerr << "tie: " << e.what() << "\n";
    return 2;
  } catch (const tie::InputError& e) {
    std::cerr << "tie: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tie: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
