#include "tie/engine/text_file.hpp"

#include <cerrno>

namespace tie {

FileText readAll(std::FILE* file, std::size_t max_bytes) {
  FileText out;
  char buf[1 << 16];
  for (;;) {
    const std::size_t got = std::fread(buf, 1, sizeof buf, file);
    out.text.append(buf, got);
    if (out.text.size() > max_bytes) {
      out.too_large = true;
      break;
    }
    if (got < sizeof buf) {
      if (std::ferror(file)) out.read_errno = errno != 0 ? errno : EIO;
      break;
    }
  }
  return out;
}

}  // namespace tie
