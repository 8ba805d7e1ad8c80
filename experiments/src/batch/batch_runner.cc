#include "batch/batch_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <map>
#include <set>

#include "batch/integer_text.h"
#include "batch/run_lock.h"
#include "batch/trial_log.h"
#include "grasp/common/error.h"
#include "grasp/common/parallel_for.h"
#include "grasp/common/random.h"

namespace grasp::cli {

int ResolveJobs(int jobs) {
  if (jobs < 0)
    throw InputError("--jobs: must be >= 0 (0 = all cores), got " + std::to_string(jobs));
  return ResolveThreads(jobs);
}

namespace {

void CheckUniqueKeys(const std::vector<TrialKey>& keys) {
  std::set<std::string> seen;
  for (const TrialKey& key : keys) {
    if (key.key.empty())
      throw InputError("batch: trial key for object '" + key.object + "' is empty");
    if (!seen.insert(key.key).second)
      throw InputError("batch: duplicate trial key '" + key.key + "'");
  }
}

void CheckConfigHash(const TrialLogContents& log, const BatchOptions& options) {
  if (options.config_hash.empty()) return;
  for (const auto& [key, line] : log.trials) {
    if (!line.contains("config_hash")) continue;
    const nlohmann::json& hash = line.at("config_hash");
    if (!hash.is_string() || hash.get_ref<const std::string&>() != options.config_hash) {
      throw InputError(options.log_path.string() + ": trial '" + key + "' was run with config " +
                       hash.dump() + ", this run has \"" + options.config_hash +
                       "\"; use another output folder or delete the log");
    }
  }
}

// CPU time of the calling thread [s].
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Runs one trial and completes its line: key, config hash, wall and CPU time.
nlohmann::json RunOne(const TrialKey& key, const TrialFunction& trial,
                      const BatchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu0 = ThreadCpuSeconds();
  nlohmann::json line = trial(key);
  const double cpu_s = ThreadCpuSeconds() - cpu0;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!line.is_object())
    throw InputError("batch: trial '" + key.key + "' did not return a JSON object");
  if (line.contains(kKeyField)) {
    const nlohmann::json& existing = line.at(kKeyField);
    if (!existing.is_string() || existing.get_ref<const std::string&>() != key.key) {
      throw InputError("batch: trial '" + key.key + "' returned a line with key " +
                       existing.dump());
    }
  }
  line[kKeyField] = key.key;
  if (!options.config_hash.empty() && !line.contains("config_hash"))
    line["config_hash"] = options.config_hash;
  if (!line.contains(kTimingField)) line[kTimingField] = nlohmann::json::object();
  line[kTimingField]["wall_s"] = wall_s;
  line[kTimingField]["cpu_s"] = cpu_s;
  return line;
}

// The pending trials on the batch's threads (ParallelFor): each thread pulls the next trial until
// none is left or one has thrown; the trials already started finish and are logged. Returns the
// error of the throwing trial that comes first in `pending`, or null.
std::exception_ptr RunPending(const std::vector<TrialKey>& pending, const TrialFunction& trial,
                              const BatchOptions& options, TrialLogWriter& writer,
                              ProgressReporter& progress, int& ran) {
  const int threads = ResolveJobs(options.jobs);
  std::atomic<int> ran_count{0};
  std::exception_ptr error;
  try {
    ParallelFor(static_cast<int>(pending.size()), threads, [&](int i) {
      writer.Append(RunOne(pending[static_cast<std::size_t>(i)], trial, options));
      ++ran_count;
      progress.Tick();
    });
  } catch (...) {
    error = std::current_exception();
  }
  ran = ran_count.load();
  return error;
}

}  // namespace

std::string MakeTrialKey(const std::string& object, int seed_index) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "#%03d", seed_index);
  return object + buffer;
}

std::vector<TrialKey> MakeTrialKeys(const std::vector<std::string>& objects, int num_seeds) {
  if (num_seeds < 0) throw InputError("--seeds: must be >= 0, got " + std::to_string(num_seeds));
  std::vector<TrialKey> keys;
  for (const std::string& object : objects) {
    if (object.empty()) throw InputError("batch: empty object id in the object list");
    for (int s = 0; s < num_seeds; ++s) keys.push_back({object, s, MakeTrialKey(object, s)});
  }
  std::sort(keys.begin(), keys.end(),
            [](const TrialKey& a, const TrialKey& b) { return a.key < b.key; });
  CheckUniqueKeys(keys);
  return keys;
}

ShardSpec ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) {
    throw InputError("--shard: expected i/N with 0 <= i < N, got '" + text + "'");
  }
  const std::string what = "--shard '" + text + "'";
  const int count = ParseIntegerText<int>(what + ": N", text.substr(slash + 1), 1);
  const int index = ParseIntegerText<int>(what + ": i", text.substr(0, slash), 0, count - 1);
  return {index, count};
}

bool InShard(const std::string& key, const ShardSpec& shard) {
  return HashString(key) % static_cast<std::uint64_t>(shard.count) ==
         static_cast<std::uint64_t>(shard.index);
}

BatchReport RunBatch(const std::vector<TrialKey>& keys, const TrialFunction& trial,
                     const BatchOptions& options) {
  if (options.log_path.empty()) throw InputError("batch: no output log path given");
  CheckUniqueKeys(keys);
  ResolveJobs(options.jobs);
  // The log's own lock, as a writer of options.shard (docs/batch.md, "Locks"): two processes of
  // one folder that may share it (shards of one count) still may not run one unsharded stage.
  const RunFolderLock lock = RunFolderLock::Acquire(
      options.log_path.parent_path().empty() ? "." : options.log_path.parent_path(),
      options.log_path.filename().string(), options.shard, CurrentCommandLine("grasp"));
  TrialLogContents log = ReadTrialLog(options.log_path);
  if (log.dropped_partial_line) {
    std::fprintf(
        stderr,
        "batch: %s: dropped a partial last line (an interrupted write); that trial reruns\n",
        options.log_path.string().c_str());
  }
  CheckConfigHash(log, options);
  BatchReport report;
  std::vector<TrialKey> pending;
  std::set<std::string> selected;
  for (const TrialKey& key : keys) {
    if (!InShard(key.key, options.shard)) continue;
    selected.insert(key.key);
    if (log.trials.count(key.key) != 0)
      ++report.already_done;
    else
      pending.push_back(key);
  }
  report.selected = static_cast<int>(selected.size());
  for (const auto& entry : log.trials)
    report.foreign_lines += selected.count(entry.first) == 0 ? 1 : 0;
  ProgressReporter progress(report.selected, report.already_done, options.progress);
  std::exception_ptr error;
  {
    TrialLogWriter writer(options.log_path, log.valid_bytes, options.sync_each_line);
    error = RunPending(pending, trial, options, writer, progress, report.ran);
  }
  progress.Finish();
  if (error) std::rethrow_exception(error);
  if (!options.canonical_path.empty()) {
    std::map<std::string, nlohmann::json> done = ReadTrialLog(options.log_path).trials;
    std::erase_if(done, [&](const auto& entry) { return selected.count(entry.first) == 0; });
    WriteCanonicalFile(options.canonical_path, done);
  }
  return report;
}

}  // namespace grasp::cli
