#pragma once
/// @file
/// The generic batch runner: runs many independent trials on a thread pool, appends each
/// finished trial to a durable JSONL log, resumes from that log after a kill, splits the work
/// into shards for a cluster, and writes a canonical results file that does not depend on the
/// number of threads or on interruptions. docs/batch.md describes the files and the rules.

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/progress.h"

namespace grasp::cli {

/// One trial to run: which object, which seed index, and the stable string key that names it
/// in every file (unique within a batch).
struct TrialKey {
  std::string object;  ///< Object id, e.g. "035_power_drill".
  int seed_index{0};   ///< Index of the seed for this object (0-based).
  std::string key;     ///< Stable key, e.g. "035_power_drill#003" (see MakeTrialKey).
};

/// "<object>#<seed index, zero-padded to 3 digits>": sorting these keys sorts by object, then
/// seed index (for fewer than 1000 seeds).
std::string MakeTrialKey(const std::string& object, int seed_index);

/// Every (object, seed index) pair for seed indices 0 .. num_seeds-1, in key order.
/// @throws InputError if num_seeds < 0 or an object id is empty or repeated.
std::vector<TrialKey> MakeTrialKeys(const std::vector<std::string>& objects, int num_seeds);

/// Shard `index` of `count` (0 <= index < count).
struct ShardSpec {
  int index{0};  ///< 0-based shard index (a Slurm array task id with --array=0-(N-1)).
  int count{1};  ///< Number of shards.
};

/// Parses "i/N" with 0 <= i < N.
/// @throws InputError naming the text otherwise.
ShardSpec ParseShard(const std::string& text);

/// The stable shard rule: a key belongs to shard HashString(key) mod N (FNV-1a 64-bit). It
/// depends on the key alone, so shards never overlap and together cover every key, whatever
/// the order or the length of the key list.
bool InShard(const std::string& key, const ShardSpec& shard);

/// The trial function: thread-safe, deterministic per key, returns a JSON object. Any
/// run-dependent data (wall-clock times) must go under the object's "timing" field, which the
/// canonical writer drops. An exception stops the batch (see RunBatch); expected outcomes such
/// as a simulation fault must be returned as a status in the object instead.
using TrialFunction = std::function<nlohmann::json(const TrialKey&)>;

/// Options of a batch.
struct BatchOptions {
  int jobs{0};                                   ///< Worker threads; 0 = all cores.
  ShardSpec shard;                               ///< Which shard of the keys to run.
  std::filesystem::path log_path;                ///< The append-only JSONL log (required).
  std::filesystem::path canonical_path;          ///< Canonical results file; empty = none.
  std::string config_hash;                       ///< If set, stamped on lines; resume checks it.
  ProgressStyle progress{ProgressStyle::kAuto};  ///< Progress display on stderr.
  /// fsync the log after every line (survives power loss, costs a few ms a trial). A killed
  /// process loses no written line either way.
  bool sync_each_line{true};
};

/// What a batch did.
struct BatchReport {
  int selected{0};       ///< Keys in this shard.
  int already_done{0};   ///< Of those, found finished in the log and skipped.
  int ran{0};            ///< Trials run and logged by this call.
  int foreign_lines{0};  ///< Log lines whose key is not in this shard's keys (left alone).
};

/// Runs the trials of `keys` that fall in `options.shard` and are not yet in the log, on
/// `options.jobs` threads. Each finished trial is appended to the log at once (durably, with its
/// key, the config hash if set and `timing.wall_s`). When all selected keys are done the
/// canonical file is written from the log: the selected keys' lines without `timing`, sorted
/// by key. If the trial function throws, no new trials are started, the running ones finish and
/// are logged, and the exception of the first throwing trial in the order of `keys` is rethrown
/// (rerun to resume).
/// While it runs it holds the log's RunFolderLock (resource: the log's file name, as a writer of
/// `options.shard`), so that no other process appends the same keys to the log at once.
/// @throws InputError for duplicate keys, a malformed log, a log line of another config hash,
///         a trial result that is not an object or carries a different key, or a log that another
///         live process holds (a second writer, not a shard of the same count: run_lock.h).
BatchReport RunBatch(const std::vector<TrialKey>& keys, const TrialFunction& trial,
                     const BatchOptions& options);

/// The number of threads of `jobs` (BatchOptions::jobs): itself when >= 1, 0 = all cores. The
/// serial stages (prototype learning, training) use as many threads as the batches.
/// @throws InputError for jobs < 0.
int ResolveJobs(int jobs);

}  // namespace grasp::cli
