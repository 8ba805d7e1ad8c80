// `grasp summarize`: computes the summary JSON (docs/batch.md) from a trials JSONL file.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "grasp/common/atomic_file.h"
#include "summary.h"
#include "trial_log.h"

namespace grasp::cli {

void RegisterSummarizeCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("summarize",
                         "Compute the summary JSON (Table 1, McNemar, Figs. 4-6 data, calibration, "
                         "baselines) from a trials JSONL file");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto confidence = std::make_shared<double>(0.95);
  cmd->add_option("trials", *input, "Trials JSONL file (canonical or log)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", *output, "Summary JSON file to write (atomically)")->required();
  cmd->add_option("--confidence", *confidence, "Two-sided confidence level of the intervals")
      ->check(CLI::Range(0.5, 0.999))
      ->capture_default_str();
  cmd->callback([input, output, confidence] {
    const nlohmann::json summary = ComputeSummary(ReadTrialLines(*input), *confidence);
    WriteFileAtomically(*output, summary.dump(2) + "\n");
    std::cerr << "grasp summarize: " << summary["num_counted"] << " counted trials ("
              << summary["excluded"]["count"] << " excluded) into " << *output << "\n";
  });
}

}  // namespace grasp::cli
