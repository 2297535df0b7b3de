// How much of a problem's state bounds the time-informed set covers at a best cost T: the
// fraction of uniform states x over the state bounds (obstacles ignored) for which some grid time
// t = k delta <= T has x in F(t) and in B(T - t) (the sets Alg. 1 samples from). Where it is
// large, TIE can focus the search little more than IP's cost-to-come bound does (docs/planner.md,
// "Convergence, measured").
//
//   tis_coverage PROBLEM.yaml T [--samples N] [--seed S]
//
// Prints {"problem", "cost", "samples", "inside", "fraction"} on stdout.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "tie/engine/input_error.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/reach_library.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Fraction of the state bounds inside the time-informed set at cost T"};
  std::string file;
  double T = 0.0;
  std::uint64_t samples = 20000, seed = 1;
  app.add_option("problem", file, "Problem file")->required()->check(CLI::ExistingFile);
  app.add_option("cost", T, "Best cost T [s]")->required()->check(CLI::PositiveNumber);
  app.add_option("--samples", samples, "Uniform states to test")->check(CLI::Range(1, 100000000));
  app.add_option("--seed", seed, "Seed of the uniform states");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    const tie::ProblemFile f = tie::loadProblemFile(file);
    const tie::Problem& p = f.problem;
    const tie::ReachLibrary lib =
        tie::ReachLibrary::build(p, tie::ReachOptions::fromParams(f.config.tie));
    const int n = p.dimension();
    const int last = std::min(lib.lastIndex(), static_cast<int>(T / lib.delta()));
    Eigen::VectorXd x(n);
    std::uint64_t inside = 0;
    for (std::uint64_t i = 0; i < samples; ++i) {
      tie::RandomStream rng(seed, i);
      for (int d = 0; d < n; ++d)
        x[d] = rng.uniform(p.state_bounds.lower[d], p.state_bounds.upper[d]);
      for (int k = 0; k <= last; ++k) {
        if (lib.forward(k).contains(x) &&
            lib.backward(lib.nearestIndex(T - k * lib.delta())).contains(x)) {
          ++inside;
          break;
        }
      }
    }
    nlohmann::ordered_json out = {{"problem", p.name},
                                  {"cost", T},
                                  {"samples", samples},
                                  {"inside", inside},
                                  {"fraction", double(inside) / double(samples)}};
    std::cout << out.dump() << "\n";
  } catch (const tie::InputError& e) {
    std::cerr << "tis_coverage: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
