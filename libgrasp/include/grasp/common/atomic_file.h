#pragma once
/// @file
/// Whole-file reads, and whole-file writes that never leave a half-written file behind: the
/// contents go to a temporary file in the same directory, are flushed to disk, and the temporary
/// is renamed over the target (rename is atomic on POSIX file systems). Readers see either the
/// old file or the new one. Every model, dictionary, summary and canonical results file of the
/// project is written through WriteFileAtomically.

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace grasp {

/// Writes `contents` to `path` atomically (temp file + fsync + rename + fsync of the directory,
/// so the rename itself survives a power cut). The parent directory must exist. Throws
/// InputError naming `path` when the temporary cannot be created, written or renamed; the
/// temporary is removed on failure.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// Flushes the directory entry of `path` to disk (after creating or renaming a file in it). Best
/// effort: some file systems do not allow opening a directory, and then this does nothing.
void FsyncDirectoryOf(const std::filesystem::path& path);

/// Reads a whole file into a string. Throws InputError naming `path` if it cannot be opened or
/// read.
std::string ReadWholeFile(const std::filesystem::path& path);

/// Reads and parses a whole JSON file. Throws InputError naming `path` if it cannot be read or is
/// not valid JSON (truncated, corrupt, or a number out of range such as 1e400).
nlohmann::json ReadJsonFile(const std::filesystem::path& path);

}  // namespace grasp
