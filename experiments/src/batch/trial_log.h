#pragma once
/// @file
/// The trial log: one JSON object per line (JSONL), each carrying its trial's string key.
///
/// Crash safety: a line is appended with a single write() followed by fsync(), so a trial counts
/// as finished only once its whole line is on disk. A kill can leave at most one partial last
/// line (no trailing newline); `ReadTrialLog` drops it and `TrialLogWriter` truncates it away
/// before appending, so a resumed run loses and repeats nothing that had finished.
///
/// Canonical form: every field of a line except the `timing` object (wall-clock times, host
/// names: anything that differs between runs of the same trial) is deterministic. The canonical
/// results file holds the lines without `timing`, sorted by key, one `nlohmann::json::dump()`
/// per line (keys sorted, shortest round-trip doubles), so equal results give equal bytes.

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace grasp::cli {

/// Name of the per-line field that holds run-dependent data (timings); the canonical writer
/// drops it.
inline constexpr const char* kTimingField = "timing";
/// Name of the per-line field that holds the trial's stable string key.
inline constexpr const char* kKeyField = "key";

/// What `ReadTrialLog` found in a log file.
struct TrialLogContents {
  /// The complete lines by key (the full line, `timing` included).
  std::map<std::string, nlohmann::json> trials;
  /// Byte length of the file up to and including the last complete line.
  std::uintmax_t valid_bytes{0};
  /// True when a partial last line (no trailing newline) was found and dropped.
  bool dropped_partial_line{false};
};

/// Reads a trial log. A missing file is an empty log. A final segment without a newline is a
/// write cut by a kill and is dropped. Duplicate keys are accepted only when their canonical
/// forms agree (a line may have been logged twice by concurrent runs).
/// @throws InputError naming the file and line for a complete line that is not a JSON object,
///         has no string "key", or disagrees with an earlier line of the same key.
TrialLogContents ReadTrialLog(const std::filesystem::path& path);

/// The canonical form of a trial line: the line without its `timing` field.
nlohmann::json CanonicalTrial(const nlohmann::json& line);

/// Writes `trials` (by key; `timing` is dropped from each) as a canonical JSONL file, atomically:
/// a temporary file beside `path` is written, fsync'ed and renamed over `path`.
/// @throws InputError if the file cannot be written.
void WriteCanonicalFile(const std::filesystem::path& path,
                        const std::map<std::string, nlohmann::json>& trials);

/// Writes `trials` (by key) as a merged log: the lines with their `timing`, sorted by key,
/// atomically (`grasp merge --keep-timing`: a cluster run's accounting, docs/performance.md).
/// @throws InputError if the file cannot be written.
void WriteMergedLog(const std::filesystem::path& path,
                    const std::map<std::string, nlohmann::json>& trials);

/// Merges trial files (logs or canonical files, e.g. one per shard) into one map by key.
/// Identical duplicates are kept once.
/// @throws InputError naming both files and the key when two lines of the same key disagree
///         (ignoring `timing`), or when a file is missing or malformed.
std::map<std::string, nlohmann::json> MergeTrialFiles(
    const std::vector<std::filesystem::path>& paths);

/// Reads a trials JSONL file (a log or a canonical file) into lines sorted by key.
/// @throws InputError for a missing or malformed file (see ReadTrialLog) or one that ends in a
///         partial line (an unfinished run).
std::vector<nlohmann::json> ReadTrialLines(const std::filesystem::path& path);

/// Appends trial lines to a log, durably. Thread-safe: `Append` may be called from any thread.
class TrialLogWriter {
 public:
  /// Opens (creating if needed) `path` for appending after truncating it to `valid_bytes`
  /// (from `ReadTrialLog`, to cut a partial last line away). With `sync` false, `Append` skips
  /// the fsync (lines still survive a killed process, not a power loss).
  /// @throws InputError if the file cannot be opened or truncated.
  TrialLogWriter(const std::filesystem::path& path, std::uintmax_t valid_bytes, bool sync = true);
  ~TrialLogWriter();
  TrialLogWriter(const TrialLogWriter&) = delete;
  TrialLogWriter& operator=(const TrialLogWriter&) = delete;

  /// Writes `line.dump()` and a newline in one write() and (if syncing) fsyncs the file before
  /// returning.
  /// @throws InputError (naming the file) if the write or fsync fails.
  void Append(const nlohmann::json& line);

 private:
  std::filesystem::path path_;
  int fd_{-1};
  bool sync_{true};
  std::mutex mutex_;
};

}  // namespace grasp::cli
