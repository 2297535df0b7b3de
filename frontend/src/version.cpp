#include "tie/frontend/version.hpp"

namespace tie::frontend {

std::string version() {
  return TIE_VERSION;
}

std::string versionLine(std::string_view isa) {
  return "tie " + version() + "; SIMD: " + std::string(isa);
}

}  // namespace tie::frontend
