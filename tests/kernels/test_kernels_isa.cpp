// The kernels' vector ISA (tie/kernels/isa.hpp): a forced ISA is really the one whose kernels run,
// TIE_ISA chooses one at start-up (and without it the best the CPU supports runs), and an ISA
// that is unknown, not in this binary or not supported by this CPU is refused with a message
// that says which.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "../../kernels/src/kernel_table.hpp"
#include "tie/bench/isa_sweep.hpp"
#include "tie/bench/peak.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/kernels/isa.hpp"

namespace tie {
namespace {

bool carried(std::string_view isa) {
  const auto isas = kernels::compiledIsas();
  return std::find(isas.begin(), isas.end(), isa) != isas.end();
}

TEST(KernelIsa, TheForcedIsaIsTheOneWhoseKernelsRun) {
  for (const std::string_view isa : kernels::supportedIsas()) {
    bench::ForcedIsa forced{std::string(isa)};
    EXPECT_EQ(kernels::activeIsa(), isa);
    // The table in use is the one compiled in that ISA's region (its name and vector width are
    // constants of that translation unit), and the benchmarks' FMA peak follows it.
    const kernels::detail::KernelTable& table = kernels::detail::activeKernels();
    EXPECT_EQ(std::string_view(table.isa), isa);
    if (isa == "avx512") {
      EXPECT_EQ(table.width, 8);
    } else if (isa == "avx2") {
      EXPECT_EQ(table.width, 4);
    } else {
      EXPECT_LE(table.width, 2);  // SSE2, or one lane with TIE_KERNELS_SIMD=OFF
    }
    EXPECT_EQ(bench::simdWidth(), table.width) << isa;
  }
}

TEST(KernelIsa, TheBaselineIsAlwaysCarriedAndSupported) {
  EXPECT_TRUE(carried("baseline"));
  const std::vector<std::string_view> supported = kernels::supportedIsas();
  ASSERT_FALSE(supported.empty());
  EXPECT_EQ(supported.back(), "baseline");
  for (const std::string_view isa : supported) EXPECT_TRUE(carried(isa)) << isa;
}

TEST(KernelIsa, RefusesWhatItCannotRun) {
  try {
    kernels::forceIsa("sse9");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("ISA 'sse9': unknown ISA 'sse9' (expected "), 0u)
        << e.what();
  }
  const std::vector<std::string_view> supported = kernels::supportedIsas();
  for (const std::string_view isa : kernels::compiledIsas()) {
    if (std::find(supported.begin(), supported.end(), isa) != supported.end()) continue;
    try {  // carried, but this CPU lacks it
      kernels::forceIsa(isa);
      ADD_FAILURE() << isa << ": no exception";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("this CPU does not support " + std::string(isa)),
                std::string::npos)
          << e.what();
    }
  }
}

// Run in a child process by the test below (TIE_ISA_TEST_CHILD set): prints the choice the
// process made at its first kernel call, or the error. DISABLED_: not a test of its own (CTest
// does not list it), only the child's entry point.
TEST(KernelIsa, DISABLED_ChildPrintsItsChoice) {
  if (!std::getenv("TIE_ISA_TEST_CHILD")) GTEST_SKIP() << "run by TieIsaChoosesAtStartUp";
  try {
    std::printf("\nactive=%s\n", std::string(kernels::activeIsa()).c_str());
  } catch (const InputError& e) {
    std::printf("\nerror=%s\n", e.what());
  }
}

// What a fresh process (this test binary) chooses with TIE_ISA=`value` (unset when empty): the
// line DISABLED_ChildPrintsItsChoice printed.
std::string childChoice(const std::string& value) {
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string command =
      "TIE_ISA_TEST_CHILD=1 " + (value.empty() ? "env -u TIE_ISA" : "TIE_ISA=" + value) + " '" +
      self +
      "' --gtest_also_run_disabled_tests --gtest_filter=KernelIsa.DISABLED_ChildPrintsItsChoice";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return "popen failed";
  std::string line, choice;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) {
    line = buffer;
    if (line.starts_with("active=") || line.starts_with("error=")) choice = line;
  }
  pclose(pipe);
  if (!choice.empty() && choice.back() == '\n') choice.pop_back();
  return choice;
}

TEST(KernelIsa, TieIsaChoosesAtStartUp) {
  const std::vector<std::string_view> supported = kernels::supportedIsas();
  EXPECT_EQ(childChoice(""), "active=" + std::string(supported.front())) << "the best one";
  for (const std::string_view isa : supported) {
    EXPECT_EQ(childChoice(std::string(isa)), "active=" + std::string(isa));
  }
  EXPECT_EQ(childChoice("avx3").find("error=TIE_ISA=avx3: unknown ISA 'avx3' (expected "), 0u);
}

}  // namespace
}  // namespace tie
