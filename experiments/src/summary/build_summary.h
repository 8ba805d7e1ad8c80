#pragma once
/// @file
/// The one summary of a run folder, shared by `grasp reproduce`, `grasp summarize` and the Slurm
/// merge (which runs `grasp summarize`): ComputeSummary of its trials (summary/summary.h), the
/// classes (summary/class_summary.h), the calibration on held-out training objects
/// (summary/calibration_summary.h), the facts of the run from run.json (objects, config), the
/// training report, and the snapshot sheet of each trial that has one. The same folder gives
/// the same bytes whichever command writes it; the report (experiments/report/make_report.py)
/// reads this file alone.

#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

namespace grasp::cli {

/// What may differ from the run folder's own files.
struct SummaryOptions {
  /// The trials file; empty: <run>/trials.jsonl.
  std::filesystem::path trials_file;
  /// Two-sided confidence level of every interval.
  double confidence = 0.95;
  /// The threshold above which an estimate is "predicted stable"; nullopt: run.json's.
  std::optional<double> stable_threshold;
  /// The assets' objects folder for the object classes when the run folder has no run.json
  /// (whose assets_dir is used otherwise).
  std::filesystem::path objects_dir;
};

/// The summary of `run_dir`.
/// @throws InputError naming the file for a missing or malformed trials file, a run folder with
///         neither run.json nor a stable threshold in `options`, or a stage file that is there
///         but malformed.
nlohmann::json BuildSummary(const std::filesystem::path& run_dir,
                            const SummaryOptions& options = {});

}  // namespace grasp::cli
