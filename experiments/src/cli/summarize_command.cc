// `grasp summarize`: the summary JSON (docs/batch.md) of the run folder that holds a trials JSONL
// file (summary/build_summary.h: the same bytes `grasp reproduce` writes), the per-class table, the
// methods x classes table, the calibration line and the decomposition of the effect
// (summary/decomposition.h).
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "pipeline/pipeline_context.h"
#include "summary/build_summary.h"
#include "summary/calibration_summary.h"
#include "summary/class_summary.h"
#include "summary/decomposition.h"

namespace grasp::cli {

void RegisterSummarizeCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("summarize",
                         "Compute the summary JSON (Table 1, McNemar, Figs. 4-6 data, calibration, "
                         "the method rows, per object and per class, the effect decomposed) from "
                         "a trials JSONL file; prints the per-class table, the methods x classes "
                         "table, the calibration line and the decomposition");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto confidence = std::make_shared<double>(0.95);
  auto threshold = std::make_shared<std::optional<double>>();
  cmd->add_option("trials", *input, "Trials JSONL file (canonical or log)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", *output, "Summary JSON file to write (atomically)")->required();
  cmd->add_option("--confidence", *confidence, "Two-sided confidence level of the intervals")
      ->check(CLI::Range(0.5, 0.999))
      ->capture_default_str();
  cmd->add_option("--stable-threshold", *threshold,
                  "The run's adaption.stable_threshold (p above it is predicted stable); default: "
                  "from run.json beside the trials file")
      ->check(CLI::Range(0.0, 1.0));
  cmd->callback([input, output, confidence, threshold] {
    SummaryOptions options;
    options.trials_file = *input;
    options.confidence = *confidence;
    options.stable_threshold = *threshold;
    options.objects_dir = FindAssetsDir() / "objects";  // only without a run.json beside it
    const nlohmann::json summary =
        BuildSummary(std::filesystem::path(*input).parent_path(), options);
    WriteFileAtomically(*output, summary.dump(2) + "\n");
    std::cout << FormatClassTable(summary);
    std::cout << FormatMethodsTable(summary);
    std::cout << FormatCalibrationLine(summary);
    std::cout << FormatDecomposition(summary);
    std::cerr << "grasp summarize: " << summary["num_counted"] << " counted trials ("
              << summary["excluded"]["count"] << " excluded) into " << *output << "\n";
  });
}

}  // namespace grasp::cli
