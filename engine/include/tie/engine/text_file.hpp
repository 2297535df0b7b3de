#pragma once
// Reading a whole input file (or stdin) with a size cap, reporting what went wrong instead of
// throwing, so that each caller words its own message (problem files, points files).
#include <cstdio>
#include <string>

namespace tie {

struct FileText {
  std::string text;
  bool too_large = false;  // more than max_bytes: reading stopped
  int read_errno = 0;      // non-zero: a read error (errno value)
};

// Reads `file` to its end (or past max_bytes); does not close it.
FileText readAll(std::FILE* file, std::size_t max_bytes);

}  // namespace tie
