#pragma once
/// @file
/// Whole-file writes that never leave a half-written file behind: the contents go to a temporary
/// file in the same directory, are flushed to disk, and the temporary is renamed over the target
/// (rename is atomic on POSIX file systems). Readers see either the old file or the new one.

#include <filesystem>
#include <string>
#include <string_view>

namespace grasp {

/// Writes `contents` to `path` atomically (temp file + fsync + rename). The parent directory must
/// exist. Throws InputError naming `path` when the temporary cannot be created, written or renamed;
/// the temporary is removed on failure.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// Reads a whole file into a string. Throws InputError naming `path` if it cannot be opened or read.
std::string ReadWholeFile(const std::filesystem::path& path);

}  // namespace grasp
