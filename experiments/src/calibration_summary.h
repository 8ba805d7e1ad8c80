#pragma once
/// @file
/// The calibration of the stability estimate where the classifier meets objects it was not
/// trained on: the test objects' initial grasps (summary.json `calibration.initial_touching` and
/// `calibration.initial_all`) and the held-out training objects' experience samples
/// (training_report.json `calibration`, copied to summary.json `calibration.held_out_training`).
///
/// One block per set of (estimate p, stable?) pairs, docs/experiment.md:
///   {n, num_stable, roc_auc, expected_calibration_error, brier_score, num_clustered,
///    clustered_share, reliability: [{lower, upper, count, num_stable, mean_p, rate, wilson}]}
/// with stats::Summarize's figures (AUC with ties 1/2; ECE over 10 equal-width bins on [0, 1],
/// the last one holding 1.0; clustered: estimates whose value to 3 decimals is shared by 3 or
/// more) and each bin's Wilson interval of its observed stable rate. A set of no estimates has
/// n = 0, null figures and no bins; a bin without estimates has null mean_p, rate and wilson.
/// "Touching" grasps are those with a taxel above 0 on some pad.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "paired_trial_record.h"

namespace grasp::cli {

/// The block of one set of estimates `p` (each in [0, 1]) against the outcomes `stable` (same
/// length, may be empty); Wilson intervals at `confidence`.
/// @throws std::invalid_argument for mismatched lengths or a p outside [0, 1].
nlohmann::json CalibrationBlockJson(const std::vector<double>& p, const std::vector<bool>& stable,
                                    double confidence = 0.95);

/// {"all": block over every estimate, "touching": block over those with touching[i]}.
/// @throws std::invalid_argument when the three lengths differ (and as CalibrationBlockJson).
nlohmann::json CalibrationSetsJson(const std::vector<double>& p, const std::vector<bool>& stable,
                                   const std::vector<bool>& touching, double confidence = 0.95);

/// The test blocks over every trial whose status is "ok" (a sim fault in the "with" branch does
/// not drop a trial here, unlike Table 1; a "without" sim fault counts as not stable): the
/// initial estimate against the "without" outcome being stable. {"initial_all",
/// "initial_touching"}, touching meaning some pad sum > 0 (a line without pad sums does not touch).
nlohmann::json InitialCalibrationJson(const std::vector<PairedTrialRecord>& records,
                                      double confidence = 0.95);

/// Sets summary["calibration"]["held_out_training"] to training_report.json's `calibration`
/// block from `run_dir`, or to {"absent": reason} when the file or the block is not there.
/// @throws InputError when the file is there but its block is malformed.
void AddHeldOutCalibration(const std::filesystem::path& run_dir, nlohmann::json& summary);

/// One line (with "\n"): the test objects' touching initial grasps (n, AUC, ECE, clustered
/// share) beside the held-out training objects' touching samples, or why those are absent.
std::string FormatCalibrationLine(const nlohmann::json& summary);

}  // namespace grasp::cli
