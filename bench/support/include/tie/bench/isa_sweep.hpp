#pragma once
// The kernels' tests run once per vector ISA the CPU supports: sweepIsas() are the ISAs to test
// (tie::kernels::supportedIsas(), or only the one TIE_ISA names when it is set), ForcedIsa makes
// one of them the ISA in use for a scope, and IsaName and ProblemIsaName name the tests'
// parameters "avx2" and (problem, isa) "toy2d_avx2".
#include <string>
#include <tuple>
#include <vector>

namespace tie::bench {

std::vector<std::string> sweepIsas();

// Forces `isa` (tie::kernels::forceIsa) until the end of the scope, then restores the ISA in use
// before.
class ForcedIsa {
 public:
  explicit ForcedIsa(const std::string& isa);
  ~ForcedIsa();
  ForcedIsa(const ForcedIsa&) = delete;
  ForcedIsa& operator=(const ForcedIsa&) = delete;

 private:
  std::string previous_;
};

// gtest parameter-name generators for an ISA and for std::tuple<std::string, std::string> =
// (problem, isa).
struct IsaName {
  template <class Info>
  std::string operator()(const Info& info) const {
    return info.param;
  }
};
struct ProblemIsaName {
  template <class Info>
  std::string operator()(const Info& info) const {
    return std::get<0>(info.param) + "_" + std::get<1>(info.param);
  }
};

}  // namespace tie::bench
