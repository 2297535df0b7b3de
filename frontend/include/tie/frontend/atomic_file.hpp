#pragma once
// Files that are either absent, the previous version or the complete new version, never
// half-written: the text goes to a temporary file in the same folder (a rename is atomic only
// within one file system), is flushed to disk, and is renamed over the target. The temporary is
// created exclusively and never through a symbolic link (O_CREAT | O_EXCL | O_NOFOLLOW), so an
// entry planted under its name is neither written through nor truncated. Every failure (open,
// write, flush, rename, the folder's flush) is an InputError naming the file and the reason:
// nothing is reported written that is not on disk.
#include <filesystem>
#include <string>

namespace tie::frontend {

void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

// Appends `text` to the regular file `path` (created if missing, never through a symbolic link)
// and flushes it to disk. A failed or short write is undone (the file is cut back to its old
// length), so the file holds either all of `text` or none of it unless the process is killed in
// the middle; InputError naming the file and the reason.
void appendToFile(const std::filesystem::path& path, const std::string& text);

// Temporary files of writeFileAtomically left by a killed process ("<name>.tmp.<pid>").
bool isAtomicTemporary(const std::filesystem::path& path);

}  // namespace tie::frontend
