// libFuzzer target: the points CSV reader of `tie inside` on arbitrary bytes. The first byte
// picks the problem's dimension ('1' to '8' for 1 to 8, the shipped problems' range; any other
// byte some dimension in that range), the rest is the file. A bad row must end in InputError; any
// other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "points_file.hpp"
#include "tie/engine/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int dimension = 1 + static_cast<std::uint8_t>(data[0] - '1') % 8;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    tie::cli::parsePoints(text, "points.csv", dimension);
  } catch (const tie::InputError&) {
  }
  return 0;
}
