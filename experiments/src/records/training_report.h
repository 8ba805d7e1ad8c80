#pragma once
/// @file
/// <out>/training_report.json as the rest of the pipeline reads it back: the train stage
/// (pipeline/train_stage.cc) writes the held-out evaluation, and the summary, `grasp evaluate`
/// and `check-regression` read these fields of it. The fields nobody reads back (the feature
/// selection's candidates, the predictors' evaluation, the residual settings grid) stay in
/// `json`, the file as written, which the summary carries whole as its "training" block.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/stats/classification_metrics.h"

namespace grasp::cli {

/// The fields of training_report.json that are read back.
struct TrainingReport {
  /// The training objects held out of the prototypes and of the held-out classifiers.
  std::vector<std::string> held_out_objects;
  /// The held-out classifier's figures (absent when there were no held-out samples).
  std::optional<stats::ClassificationSummary> classifier;
  /// {"all", "touching"} calibration blocks (records/calibration_block.h), checked.
  std::optional<nlohmann::json> calibration;
  nlohmann::json json;  ///< the whole file, as written
};

/// <dir>/training_report.json.
std::filesystem::path TrainingReportPath(const std::filesystem::path& dir);

/// Reads and checks <dir>/training_report.json. @throws InputError naming the file and the
/// field for a missing file or a field that is not as the train stage writes it.
TrainingReport ReadTrainingReport(const std::filesystem::path& dir);
/// ReadTrainingReport when <dir> holds the file, else nullopt (a folder of trials only).
std::optional<TrainingReport> ReadTrainingReportIfAny(const std::filesystem::path& dir);

}  // namespace grasp::cli
