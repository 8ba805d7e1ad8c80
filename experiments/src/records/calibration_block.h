#pragma once
/// @file
/// The calibration block of a set of stability estimates against lift outcomes, as
/// training_report.json (`calibration`, `feature_selection`) and summary.json (`calibration`)
/// write it and the summary reads it back.
///
/// One block per set of (estimate p, stable?) pairs, docs/experiment.md:
///   {n, num_stable, roc_auc, expected_calibration_error, brier_score, num_clustered,
///    clustered_share, reliability: [{lower, upper, count, num_stable, mean_p, rate, wilson}]}
/// with stats::Summarize's figures (AUC with ties 1/2; ECE over 10 equal-width bins on [0, 1],
/// the last one holding 1.0; clustered: estimates whose value to 3 decimals is shared by 3 or
/// more) and each bin's Wilson interval of its observed stable rate. A set of no estimates has
/// n = 0, null figures and no bins; a bin without estimates has null mean_p, rate and wilson.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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

/// Checks that `block` is as CalibrationBlockJson writes it; `where` is "<file>: field '<name>"
/// (the messages close the quote). @throws InputError naming the field otherwise.
void CheckCalibrationBlock(const nlohmann::json& block, const std::string& where);

}  // namespace grasp::cli
