#pragma once
/// @file
/// The lock of a run folder (docs/batch.md, "Locks"): a process that writes a run folder holds
/// it, so that a second process on the same folder fails at once (InputError, exit status 2)
/// naming the folder and the first process, instead of running every trial a second time.
///
/// Each writer holds an open file description lock (fcntl F_OFD_SETLK, a write lock; the kernel
/// drops it when the process exits, however it dies: SIGKILL leaves no stale lock) on its own
/// file <dir>/.grasp-lock/<resource>.<role>, holding its pid, host and command. The role is `run`
/// for a writer of the whole folder and `shard-<i>-of-<N>` for shard i/N. Two writers are
/// compatible only when both are shards of one count N with different indices: a whole-folder
/// writer excludes every other writer, two identical shards exclude each other, and so do shards
/// of different counts (their keys overlap). A writer takes its own file first, then tests every
/// other role's file of the resource (F_OFD_GETLK, which takes nothing), so of two incompatible
/// writers starting at once at least one sees the other.

#include <filesystem>
#include <string>

#include "batch/batch_runner.h"

namespace grasp::cli {

/// A held lock; released when destroyed (or when the process dies).
class RunFolderLock {
 public:
  /// Locks `resource` ("folder" for the whole folder, or a file's name) of `dir` for a writer of
  /// `shard` (count 1: everything), described in the lock file as `command`.
  /// @throws InputError "<dir>: locked by pid <pid> on <host> (<command>), which is writing it..."
  ///         when a live process holds an incompatible lock, or when the lock file cannot be made.
  static RunFolderLock Acquire(const std::filesystem::path& dir, const std::string& resource,
                               const ShardSpec& shard, const std::string& command);

  RunFolderLock(RunFolderLock&& other) noexcept;
  RunFolderLock& operator=(RunFolderLock&& other) noexcept;
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;
  ~RunFolderLock();

  /// The file this lock holds.
  const std::filesystem::path& path() const { return path_; }

 private:
  RunFolderLock(int fd, std::filesystem::path path) : fd_(fd), path_(std::move(path)) {}
  int fd_{-1};
  std::filesystem::path path_;
};

/// This process's command line (/proc/self/cmdline, arguments joined by spaces; the program's
/// base name first), or `fallback` where it cannot be read.
std::string CurrentCommandLine(const std::string& fallback);

}  // namespace grasp::cli
