#pragma once
/// @file
/// The calibration of the stability estimate where the classifier meets objects it was not
/// trained on: the test objects' initial grasps (summary.json `calibration.initial_touching` and
/// `calibration.initial_all`) and the held-out training objects' experience samples
/// (training_report.json `calibration`, copied to summary.json `calibration.held_out_training`).
///
/// The blocks are records/calibration_block.h's. "Touching" grasps are those with a taxel above 0
/// on some pad.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "records/calibration_block.h"
#include "records/paired_trial_record.h"
#include "records/training_report.h"

namespace grasp::cli {

/// The test blocks over every trial whose status is "ok" (a sim fault in the "with" branch does
/// not drop a trial here, unlike Table 1; a "without" sim fault counts as not stable): the
/// initial estimate against the "without" outcome being stable. {"initial_all",
/// "initial_touching"}, touching meaning some pad sum > 0 (a line without pad sums does not touch).
nlohmann::json InitialCalibrationJson(const std::vector<PairedTrialRecord>& records,
                                      double confidence = 0.95);

/// Sets summary["calibration"]["held_out_training"] to training_report.json's `calibration`
/// block (`training`: ReadTrainingReportIfAny of the run folder, which checks the block), or to
/// {"absent": reason} when the file or the block is not there.
void AddHeldOutCalibration(const std::optional<TrainingReport>& training, nlohmann::json& summary);

/// One line (with "\n"): the test objects' touching initial grasps (n, AUC, ECE, clustered
/// share) beside the held-out training objects' touching samples, or why those are absent.
std::string FormatCalibrationLine(const nlohmann::json& summary);

}  // namespace grasp::cli
