#include "batch/run_lock.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <thread>
#include <utility>

#include "grasp/common/error.h"

namespace grasp::cli {
namespace fs = std::filesystem;
namespace {

constexpr const char* kLockDir = ".grasp-lock";

// The writer a lock file stands for: the whole folder, or shard index/count.
struct LockRole {
  bool whole{true};
  int index{0};
  int count{1};
};

std::string RoleName(const LockRole& role) {
  if (role.whole) return "run";
  return "shard-" + std::to_string(role.index) + "-of-" + std::to_string(role.count);
}

// The role of a lock file's name after "<resource>.", or nullopt for a name that is not one.
std::optional<LockRole> ParseRoleName(const std::string& name) {
  if (name == "run") return LockRole{.whole = true, .index = 0, .count = 1};
  int index = 0;
  int count = 0;
  int used = 0;
  if (std::sscanf(name.c_str(), "shard-%d-of-%d%n", &index, &count, &used) != 2 ||
      used != static_cast<int>(name.size()) || count < 2 || index < 0 || index >= count) {
    return std::nullopt;
  }
  return LockRole{.whole = false, .index = index, .count = count};
}

// Two shards of one count with different indices: the only writers that may share a folder.
bool Compatible(const LockRole& a, const LockRole& b) {
  return !a.whole && !b.whole && a.count == b.count && a.index != b.index;
}

struct flock WholeFileWriteLock() {
  struct flock lock {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  lock.l_start = 0;
  lock.l_len = 0;  // to the end of the file, however long
  lock.l_pid = 0;  // required by the OFD commands
  return lock;
}

// True when some open file description holds a lock on `file` (F_OFD_GETLK takes nothing).
bool IsHeld(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct flock lock = WholeFileWriteLock();
  const bool held = ::fcntl(fd, F_OFD_GETLK, &lock) == 0 && lock.l_type != F_UNLCK;
  ::close(fd);
  return held;
}

// The holder's line of a lock file ("pid 123 on host (grasp ...)"). A holder writes it just after
// taking the lock, so an empty file is read again for a moment.
std::string DescribeHolder(const fs::path& file) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    if (!line.empty()) return line;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return "another process (its pid not yet written in " + file.string() + ")";
}

std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "an unknown host";
  return name;
}

[[noreturn]] void ThrowLocked(const fs::path& dir, const std::string& resource,
                              const fs::path& holder_file) {
  const std::string what =
      resource == "folder" ? dir.string() + ": run folder" : (dir / resource).string();
  throw InputError(what + " is locked by " + DescribeHolder(holder_file) +
                   ", which is writing it; wait for it to finish or use another --out (lock " +
                   holder_file.string() + ")");
}

}  // namespace

RunFolderLock RunFolderLock::Acquire(const fs::path& dir, const std::string& resource,
                                     const ShardSpec& shard, const std::string& command) {
  const LockRole role{.whole = shard.count <= 1, .index = shard.index, .count = shard.count};
  const fs::path lock_dir = dir / kLockDir;
  std::error_code error;
  fs::create_directories(lock_dir, error);
  if (error) {
    throw InputError(lock_dir.string() + ": cannot create the lock folder: " + error.message());
  }
  const fs::path own = lock_dir / (resource + "." + RoleName(role));
  const int fd = ::open(own.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(own.string() + ": cannot open the lock file: " + std::strerror(errno));
  }
  struct flock lock = WholeFileWriteLock();
  if (::fcntl(fd, F_OFD_SETLK, &lock) != 0) {
    const int code = errno;
    if (code == EAGAIN || code == EACCES) {
      ::close(fd);
      ThrowLocked(dir, resource, own);
    }
    // A file system without locks: run as before the lock existed, but say so.
    std::fprintf(stderr,
                 "grasp: warning: %s: cannot lock (%s): not protected against a second "
                 "writer\n",
                 own.c_str(), std::strerror(code));
    ::close(fd);
    return RunFolderLock(-1, own);
  }
  RunFolderLock held(fd, own);  // from here on, an exception releases the lock
  // The other writers of the resource: any incompatible one still holding its file is a conflict.
  for (const fs::directory_entry& entry : fs::directory_iterator(lock_dir, error)) {
    const std::string name = entry.path().filename().string();
    if (entry.path() == own || name.rfind(resource + ".", 0) != 0) continue;
    const std::optional<LockRole> other = ParseRoleName(name.substr(resource.size() + 1));
    if (!other || Compatible(role, *other)) continue;
    if (IsHeld(entry.path())) ThrowLocked(dir, resource, entry.path());
  }
  const std::string line =
      "pid " + std::to_string(::getpid()) + " on " + HostName() + " (" + command + ")\n";
  if (::ftruncate(fd, 0) != 0 ||
      ::pwrite(fd, line.data(), line.size(), 0) != static_cast<ssize_t>(line.size())) {
    throw InputError(own.string() + ": cannot write the lock file: " + std::strerror(errno));
  }
  return held;
}

RunFolderLock::RunFolderLock(RunFolderLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), path_(std::move(other.path_)) {}

RunFolderLock& RunFolderLock::operator=(RunFolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    path_ = std::move(other.path_);
  }
  return *this;
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the description releases its lock
}

std::string CurrentCommandLine(const std::string& fallback) {
  std::string raw;
  const int fd = ::open("/proc/self/cmdline", O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    char buffer[4096];
    ssize_t n = 0;
    while ((n = ::read(fd, buffer, sizeof(buffer))) > 0)
      raw.append(buffer, static_cast<std::size_t>(n));
    ::close(fd);
  }
  if (raw.empty()) return fallback;
  std::string line;
  std::stringstream parts(raw);
  std::string part;
  bool first = true;
  while (std::getline(parts, part, '\0')) {
    if (first) part = fs::path(part).filename().string();
    line += (first ? "" : " ") + part;
    first = false;
  }
  constexpr std::size_t kMaxLength = 400;
  if (line.size() > kMaxLength) line = line.substr(0, kMaxLength) + "...";
  return line;
}

}  // namespace grasp::cli
