#pragma once
// Bad input (a malformed problem file, a bad CSV row, an out-of-range option) is reported
// through this one exception type, so that the CLI can map it to exit status 2 with the
// message on stderr and nothing on stdout.
#include <stdexcept>
#include <string>

namespace tie {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A failure of the engine itself on valid input (a Cholesky factorisation that fails while
// building a library, a non-finite value): exit status 1.
class EngineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tie
