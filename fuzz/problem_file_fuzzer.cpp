// libFuzzer target: the problem-file reader (parse + validate) on arbitrary bytes. A bad file must
// end in InputError (exit 2 in the CLI); any other exception, a crash or a sanitizer report is a
// finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tie/engine/input_error.hpp"
#include "tie/engine/problem_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    tie::parseProblemFile(text, "fuzz.yaml");
  } catch (const tie::InputError&) {
  }
  return 0;
}
