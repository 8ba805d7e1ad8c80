#include "cli/batch_flags.h"

#include <string>

#include "batch/progress.h"

namespace grasp::cli {

void AddBatchOptions(CLI::App& command, BatchOptions& options) {
  command.add_option("--jobs,-j", options.jobs, "Worker threads (0 = all cores)")
      ->capture_default_str();
  command.add_option_function<std::string>(
      "--shard", [&options](const std::string& text) { options.shard = ParseShard(text); },
      "Run only shard i of N (0-based), e.g. --shard 3/8");
  command.add_option_function<std::string>(
      "--progress",
      [&options](const std::string& text) { options.progress = ParseProgressStyle(text); },
      "Progress on stderr: auto (bar on a terminal, else log lines), bar, log or none");
}

}  // namespace grasp::cli
