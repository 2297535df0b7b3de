#pragma once
// SHA-256 (FIPS 180-4) of a byte string, as lowercase hex: what `sha256sum` prints for a file
// with those bytes. A study records it for every problem file, so that a trial run on one version
// of a file is never counted as a trial of another.
#include <string>
#include <string_view>

namespace tie::study {

std::string sha256Hex(std::string_view bytes);

}  // namespace tie::study
