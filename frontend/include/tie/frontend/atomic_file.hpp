#pragma once
// Files that are either absent, the previous version or the complete new version, never
// half-written: the text goes to a temporary file in the same folder, is flushed to disk, and is
// renamed over the target (rename is atomic within a file system).
#include <filesystem>
#include <string>

namespace tie::frontend {

// Throws InputError naming the path when it cannot be written.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

// Temporary files of writeFileAtomically left by a killed process ("<name>.tmp.<pid>").
bool isAtomicTemporary(const std::filesystem::path& path);

}  // namespace tie::frontend
