// The ISAs the kernels' tests sweep (isa_sweep.hpp).
#include "tie/bench/isa_sweep.hpp"

#include <cstdlib>

#include "tie/kernels/isa.hpp"

namespace tie::bench {

std::vector<std::string> sweepIsas() {
  if (const char* forced = std::getenv("TIE_ISA"); forced && *forced) return {forced};
  std::vector<std::string> isas;
  for (const std::string_view isa : kernels::supportedIsas()) isas.emplace_back(isa);
  return isas;
}

ForcedIsa::ForcedIsa(const std::string& isa) : previous_(kernels::activeIsa()) {
  kernels::forceIsa(isa);
}

ForcedIsa::~ForcedIsa() {
  kernels::forceIsa(previous_);
}

}  // namespace tie::bench
