// The calibration blocks of the summary and the training report (calibration_summary.h), on
// hand-computed sets of estimates.
#include "summary/calibration_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/batch/batch_test_utilities.h"
#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

using grasp::testing::ScratchDir;
using nlohmann::json;

constexpr double kCalibrationSumTolerance = 1e-12;  // sums of a few terms: only rounding error

// A trial of status "ok" with initial estimate p, pad sums `pads` (none: no plan) and the
// "without" outcome.
PairedTrialRecord Trial(const std::string& key, double p, std::optional<std::vector<double>> pads,
                        BranchOutcome without) {
  PairedTrialRecord r;
  r.key = key;
  r.object = key.substr(0, 1);
  r.initial = {p, pads.has_value(), pads, {}};
  r.without = without;
  r.with.outcome = without;
  return r;
}

// Five touching grasps (0.2 x 3 of them, 0.6, 0.95), one that touches no pad and one not planned,
// one with a simulation fault in the other branch and one errored line (never read).
std::vector<PairedTrialRecord> Trials() {
  const std::vector<double> touch = {0.0, 1.5};
  std::vector<PairedTrialRecord> trials = {
      Trial("A#0", 0.2, touch, BranchOutcome::kStable),
      Trial("A#1", 0.2, touch, BranchOutcome::kDropped),
      Trial("A#2", 0.2, touch, BranchOutcome::kSlipped),
      Trial("B#0", 0.6, touch, BranchOutcome::kStable),
      Trial("B#1", 0.95, touch, BranchOutcome::kSimFault),  // counts as not stable, as trial_stats
      Trial("C#0", 0.3, std::vector<double>{0.0, 0.0}, BranchOutcome::kNoContact),
      Trial("D#0", 0.0, std::nullopt, BranchOutcome::kNoGraspPlanned)};
  trials[3].with.outcome = BranchOutcome::kSimFault;  // still counted here
  PairedTrialRecord errored = Trial("E#0", 0.9, touch, BranchOutcome::kStable);
  errored.status = "error";
  trials.push_back(errored);
  return trials;
}

TEST(CalibrationSummary, TouchingAndAllInitialGrasps) {
  const json calibration = InitialCalibrationJson(Trials());
  const json& touching = calibration.at("initial_touching");
  EXPECT_EQ(touching["n"], 5);
  EXPECT_EQ(touching["num_stable"], 2);  // A#0, B#0
  // Stable {0.2, 0.6} against unstable {0.2, 0.2, 0.95}: pairs won 0.5 + 0.5 + 0 + 1 + 1 + 0.
  EXPECT_NEAR(touching["roc_auc"].get<double>(), 3.0 / 6, kCalibrationSumTolerance);
  // Bins: [0.2, 0.3) 3 at mean 0.2, rate 1/3; [0.6, 0.7) 0.6 stable; [0.9, 1.0] 0.95 not.
  EXPECT_NEAR(touching["expected_calibration_error"].get<double>(),
              (3 * (1.0 / 3 - 0.2) + 0.4 + 0.95) / 5, kCalibrationSumTolerance);
  EXPECT_NEAR(touching["brier_score"].get<double>(), (0.64 + 0.04 + 0.04 + 0.16 + 0.9025) / 5,
              kCalibrationSumTolerance);
  EXPECT_EQ(touching["num_clustered"], 3);
  EXPECT_NEAR(touching["clustered_share"].get<double>(), 0.6, kCalibrationSumTolerance);
  const json& bins = touching["reliability"];
  ASSERT_EQ(bins.size(), 10u);
  EXPECT_EQ(bins[2]["count"], 3);
  EXPECT_EQ(bins[2]["num_stable"], 1);
  EXPECT_NEAR(bins[2]["rate"].get<double>(), 1.0 / 3, kCalibrationSumTolerance);
  // Wilson 95% of 1/3: centre (1/3 + z^2/6) / (1 + z^2/3), z = 1.959964.
  const double z2 = 1.959963984540054 * 1.959963984540054;
  const double centre = (1.0 / 3 + z2 / 6) / (1 + z2 / 3);
  const double half = 1.959963984540054 / (1 + z2 / 3) * std::sqrt(2.0 / 27 + z2 / 36);
  EXPECT_NEAR(bins[2]["wilson"][0].get<double>(), centre - half, 1e-9);
  EXPECT_NEAR(bins[2]["wilson"][1].get<double>(), centre + half, 1e-9);
  EXPECT_TRUE(bins[0]["mean_p"].is_null());  // empty bin
  EXPECT_TRUE(bins[0]["wilson"].is_null());
  EXPECT_EQ(bins[9]["count"], 1);

  const json& all = calibration.at("initial_all");
  EXPECT_EQ(all["n"], 7);  // and not the errored line
  EXPECT_EQ(all["num_clustered"], 3);
  EXPECT_EQ(all["reliability"][0]["count"], 1);  // the unplanned grasp's 0.0
}

TEST(CalibrationSummary, AnEmptySetHasNullFigures) {
  const json block = CalibrationBlockJson({}, {});
  EXPECT_EQ(block["n"], 0);
  EXPECT_TRUE(block["roc_auc"].is_null());
  EXPECT_TRUE(block["expected_calibration_error"].is_null());
  EXPECT_TRUE(block["clustered_share"].is_null());
  EXPECT_TRUE(block["reliability"].empty());
  const json one_class = CalibrationBlockJson({0.4, 0.4}, {true, true});
  EXPECT_TRUE(one_class["roc_auc"].is_null());
  EXPECT_EQ(one_class["num_clustered"], 0);  // two equal values are no cluster
  GRASP_EXPECT_THROW_MESSAGE(CalibrationSetsJson({0.1}, {true}, {true, false}),
                             std::invalid_argument, "touching has 2");
  GRASP_EXPECT_THROW_MESSAGE(CalibrationBlockJson({1.5}, {true}), std::invalid_argument,
                             "p[0] = 1.5");
}

TEST(CalibrationSummary, HeldOutTrainingBlockIsCopiedFromTheTrainingReport) {
  ScratchDir dir;
  json summary = {{"calibration", InitialCalibrationJson(Trials())}};
  AddHeldOutCalibration(ReadTrainingReportIfAny(dir.path()), summary);
  EXPECT_EQ(summary["calibration"]["held_out_training"]["absent"],
            "no training_report.json in the run folder");
  EXPECT_NE(FormatCalibrationLine(summary).find("held-out training: absent (no training_report"),
            std::string::npos);

  WriteFileAtomically(dir.path() / "training_report.json",
                      json({{"held_out_objects", json::array()}}).dump());
  AddHeldOutCalibration(ReadTrainingReportIfAny(dir.path()), summary);
  EXPECT_NE(summary["calibration"]["held_out_training"]["absent"].get<std::string>().find(
                "no 'calibration' block"),
            std::string::npos);

  const json sets = CalibrationSetsJson({0.1, 0.8, 0.8, 0.8}, {false, true, true, false},
                                        {false, true, true, true});
  WriteFileAtomically(dir.path() / "training_report.json",
                      json({{"held_out_objects", json::array()}, {"calibration", sets}}).dump());
  AddHeldOutCalibration(ReadTrainingReportIfAny(dir.path()), summary);
  EXPECT_EQ(summary["calibration"]["held_out_training"], sets);
  EXPECT_EQ(sets["touching"]["n"], 3);
  EXPECT_EQ(FormatCalibrationLine(summary),
            "calibration, touching initial grasps: n 5, AUC 0.500, ECE 0.350, clustered 60.0%; "
            "held-out training: n 3, AUC 0.500, ECE 0.133, clustered 100.0%\n");

  json broken = sets;
  broken["touching"].erase("roc_auc");
  WriteFileAtomically(dir.path() / "training_report.json",
                      json({{"held_out_objects", json::array()}, {"calibration", broken}}).dump());
  GRASP_EXPECT_THROW_MESSAGE(AddHeldOutCalibration(ReadTrainingReportIfAny(dir.path()), summary),
                             InputError,
                             "training_report.json: field 'calibration.touching.roc_auc': "
                             "expected a number or null");
}

}  // namespace
}  // namespace grasp::cli
