// `grasp merge`: merges the trial files of several shards into one canonical results file.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "batch/trial_log.h"
#include "cli/commands.h"

namespace grasp::cli {

void RegisterMergeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "merge",
      "Merge trial JSONL files (e.g. one per shard) into one canonical results file; "
      "duplicate keys must agree (timings aside)");
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto output = std::make_shared<std::string>();
  cmd->add_option("inputs", *inputs, "Trial JSONL files (logs or canonical files)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", *output, "Merged canonical JSONL file to write")->required();
  auto keep_timing = std::make_shared<bool>(false);
  cmd->add_flag("--keep-timing", *keep_timing,
                "Write a merged log instead: each line with its timing (a cluster run's "
                "accounting in summary.json, docs/performance.md)");
  cmd->callback([inputs, output, keep_timing] {
    const std::vector<std::filesystem::path> paths(inputs->begin(), inputs->end());
    const auto merged = MergeTrialFiles(paths);
    if (*keep_timing) {
      WriteMergedLog(*output, merged);
    } else {
      WriteCanonicalFile(*output, merged);
    }
    std::cerr << "grasp merge: " << merged.size() << " trials from " << paths.size()
              << " files into " << *output << "\n";
  });
}

}  // namespace grasp::cli
