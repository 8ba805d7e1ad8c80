// `grasp summarize`: computes the summary JSON (docs/batch.md) from a trials JSONL file, with the
// per-object and per-class blocks from the stage files beside it, and prints the per-class table.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "batch/trial_log.h"
#include "cli/commands.h"
#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "pipeline/pipeline_context.h"
#include "records/paired_trial_record.h"
#include "records/run_settings.h"
#include "summary/calibration_summary.h"
#include "summary/class_summary.h"
#include "summary/summary.h"

namespace grasp::cli {

void RegisterSummarizeCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("summarize",
                         "Compute the summary JSON (Table 1, McNemar, Figs. 4-6 data, calibration, "
                         "baselines, per object and per class) from a trials JSONL file; prints "
                         "the per-class table");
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
    // The trials' lines do not carry the threshold they ran with: the run's settings do.
    const std::filesystem::path run_dir = std::filesystem::path(*input).parent_path();
    if (!threshold->has_value() && !std::filesystem::exists(RunSettingsPath(run_dir))) {
      throw InputError(RunSettingsPath(run_dir).string() +
                       ": missing; give --stable-threshold (the run's adaption.stable_threshold)");
    }
    const double stable_threshold =
        threshold->has_value() ? **threshold : ReadRunSettings(run_dir).stable_threshold;
    const std::vector<PairedTrialRecord> records =
        ParsePairedTrialRecords(ReadTrialLines(*input), stable_threshold);
    nlohmann::json summary = ComputeSummary(records, *confidence);
    AddClassSummary(records, run_dir, LoadObjectClasses(FindAssetsDir() / "objects"), summary);
    AddHeldOutCalibration(run_dir, summary);
    WriteFileAtomically(*output, summary.dump(2) + "\n");
    std::cout << FormatClassTable(summary);
    std::cout << FormatCalibrationLine(summary);
    std::cerr << "grasp summarize: " << summary["num_counted"] << " counted trials ("
              << summary["excluded"]["count"] << " excluded) into " << *output << "\n";
  });
}

}  // namespace grasp::cli
