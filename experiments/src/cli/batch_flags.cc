#include "cli/batch_flags.h"

#include <string>

#include "batch/progress.h"
#include "cli/integer_option.h"
#include "grasp/common/error.h"

namespace grasp::cli {

void AddBatchOptions(CLI::App& command, BatchOptions& options) {
  AddIntegerOption(command, "--jobs,-j", options.jobs, "Worker threads (0 = all cores)", 0);
  const std::string prefix = "grasp " + command.get_name() + ": ";
  command.add_option_function<std::string>(
      "--shard",
      [&options, prefix](const std::string& text) {
        try {
          options.shard = ParseShard(text);  // its i and N: ParseIntegerText
        } catch (const InputError& e) {
          // "grasp reproduce: --shard '1/0': N: '0' is out of range (at least 1)"
          throw InputError(prefix + e.what());
        }
      },
      "Run only shard i of N (0-based), e.g. --shard 3/8");
  command.add_option_function<std::string>(
      "--progress",
      [&options](const std::string& text) { options.progress = ParseProgressStyle(text); },
      "Progress on stderr: auto (bar on a terminal, else log lines), bar, log or none");
}

}  // namespace grasp::cli
