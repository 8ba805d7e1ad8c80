#include "summary.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "experiments/summary_fixture.h"
#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

using nlohmann::json;

// Means of a few decimals: only the rounding of the sums, far below 1e-12.
constexpr double kSumTolerance = 1e-12;

TEST(Summary, CountsTable1ByHand) {
  const json summary = ComputeSummary(grasp::testing::HandMadeTrialLines());
  EXPECT_EQ(summary["schema"], kSummarySchema);
  EXPECT_EQ(summary["num_lines"], 8);
  EXPECT_EQ(summary["num_counted"], 6);
  EXPECT_EQ(summary["excluded"]["by_reason"]["status:error"], 1);
  EXPECT_EQ(summary["excluded"]["by_reason"]["sim_fault"], 1);
  const json& with = summary["table1"]["with"];
  const json& without = summary["table1"]["without"];
  EXPECT_EQ(with["total"]["stable"], 3);
  EXPECT_EQ(with["total"]["unstable"], 3);
  EXPECT_EQ(with["predicted_stable"]["stable"], 1);
  EXPECT_EQ(with["predicted_stable"]["unstable"], 1);
  EXPECT_EQ(with["predicted_unstable"]["stable"], 2);
  EXPECT_EQ(with["predicted_unstable"]["unstable"], 2);
  EXPECT_EQ(with["failures"]["no_contact"], 1);
  EXPECT_EQ(with["failures"]["unstable"], 2);
  EXPECT_EQ(without["total"]["stable"], 2);
  EXPECT_EQ(without["predicted_unstable"]["stable"], 1);
  EXPECT_NEAR(summary["difference"].get<double>(), 1.0 / 6.0, kSumTolerance);
  const json& wilson = with["total"]["wilson"];
  EXPECT_LT(wilson[0].get<double>(), 0.5);
  EXPECT_GT(wilson[1].get<double>(), 0.5);
}

TEST(Summary, PairsOutcomesForMcNemar) {
  const json summary = ComputeSummary(grasp::testing::HandMadeTrialLines());
  const json& mcnemar = summary["mcnemar"];
  EXPECT_EQ(mcnemar["both_stable"], 1);                               // A#000
  EXPECT_EQ(mcnemar["only_a"], 2);                                    // B#000, B#001 rescued
  EXPECT_EQ(mcnemar["only_b"], 1);                                    // C#000 lost by adapting
  EXPECT_EQ(mcnemar["both_unstable"], 2);                             // A#001, C#001
  EXPECT_NEAR(mcnemar["p_value"].get<double>(), 1.0, kSumTolerance);  // 2 * (1 + 3) / 8.
  EXPECT_EQ(summary["mcnemar_predicted_unstable"]["n"], 4);
}

TEST(Summary, AdaptionStatisticsByHand) {
  const json adaption = ComputeSummary(grasp::testing::HandMadeTrialLines())["adaption"];
  EXPECT_EQ(adaption["num_adapted"], 4);
  EXPECT_EQ(adaption["iterations_histogram"], json::array({1, 2, 1}));
  EXPECT_NEAR(adaption["initial_p"]["mean"].get<double>(), 0.25, kSumTolerance);
  // C#001 has no final_p and no steps: its final estimate is its initial one.
  EXPECT_NEAR(adaption["final_p"]["mean"].get<double>(), 0.425, kSumTolerance);
  EXPECT_EQ(adaption["steps"]["n"], 4);
  EXPECT_EQ(adaption["steps"]["raised"], 4);  // b2 > a in every hand-made step
  EXPECT_NEAR(adaption["steps"]["a"]["mean"].get<double>(), 0.3125, kSumTolerance);
  EXPECT_NEAR(adaption["steps"]["b1"]["mean"].get<double>(), 0.55, kSumTolerance);
  EXPECT_NEAR(adaption["steps"]["b2"]["mean"].get<double>(), 0.4875, kSumTolerance);
  EXPECT_EQ(adaption["stop_reasons"]["predicted_stable"], 2);
  EXPECT_EQ(adaption["stop_reasons"]["no_improvement"], 1);
  EXPECT_EQ(adaption["per_trial"].size(), 4u);
  EXPECT_EQ(adaption["per_trial"][0]["key"], "B#000");
}

TEST(Summary, CountsActionsThatRaisedTheEstimate) {
  auto lines = grasp::testing::HandMadeTrialLines();
  lines[4]["with"]["iterations"][0]["b2"] = 0.4;  // C#000: b2 == a is not a rise
  lines[3]["with"]["iterations"][0]["b2"] = 0.1;  // B#001's first step: b2 < a
  const json steps = ComputeSummary(lines)["adaption"]["steps"];
  EXPECT_EQ(steps["n"], 4);
  EXPECT_EQ(steps["raised"], 2);  // B#000 and B#001's second step
}

TEST(Summary, CalibrationOfPredictedStableGrasps) {
  const json calibration = ComputeSummary(grasp::testing::HandMadeTrialLines())["calibration"];
  const json& stable = calibration["predicted_stable"];
  EXPECT_EQ(stable["n"], 4);  // A#000, A#001 initially; B#000, B#001 after adaption.
  EXPECT_EQ(stable["stable"], 3);
  EXPECT_NEAR(stable["mean_p"].get<double>(), 0.7125, kSumTolerance);
  EXPECT_NEAR(stable["expected_failures"].get<double>(), 1.15, kSumTolerance);
  EXPECT_EQ(calibration["bins_predicted_stable"].size(), 5u);
  EXPECT_EQ(calibration["bins_predicted_stable"][0]["n"], 1);  // 0.55 in [0.5, 0.6)
  EXPECT_EQ(calibration["bins_predicted_stable"][4]["n"], 1);  // 0.9 in [0.9, 1.0]
  EXPECT_EQ(calibration["bins_all_initial"].size(), 10u);
}

TEST(Summary, BaselineRows) {
  const json baselines = ComputeSummary(grasp::testing::HandMadeTrialLines())["baselines"];
  const json& random = baselines["random"];
  EXPECT_EQ(random["total"]["n"], 6);  // Predicted-stable trials take the "without" outcome.
  EXPECT_EQ(random["total"]["stable"], 2);
  EXPECT_EQ(random["mcnemar_vs_with"]["only_b"], 1);  // B#000: only "with" held.
  EXPECT_EQ(random["mcnemar_vs_with"]["only_a"], 0);
  const json& oracle = baselines["oracle"];
  EXPECT_EQ(oracle["missing"], 3);
  EXPECT_EQ(oracle["total"]["n"], 3);
  EXPECT_EQ(oracle["total"]["stable"], 2);
}

TEST(Summary, DoesNotDependOnLineOrder) {
  auto lines = grasp::testing::HandMadeTrialLines();
  const std::string forward = ComputeSummary(lines).dump();
  std::reverse(lines.begin(), lines.end());
  EXPECT_EQ(ComputeSummary(lines).dump(), forward);
}

TEST(Summary, RejectsBadLinesNamingKeyAndField) {
  auto lines = grasp::testing::HandMadeTrialLines();
  lines[1]["initial"]["p"] = 1.5;
  GRASP_EXPECT_THROW_MESSAGE(ComputeSummary(lines), InputError,
                             "trial 'A#001'.initial.p: must be a probability in [0, 1], got 1.5");
  lines = grasp::testing::HandMadeTrialLines();
  lines[2]["with"]["iterations"][0].erase("b2");
  GRASP_EXPECT_THROW_MESSAGE(ComputeSummary(lines), InputError,
                             "trial 'B#000'.with.iterations[0]: missing field 'b2'");
  lines = grasp::testing::HandMadeTrialLines();
  lines[0].erase("without");
  GRASP_EXPECT_THROW_MESSAGE(ComputeSummary(lines), InputError,
                             "trial 'A#000': missing field 'without'");
  lines[0].erase("status");
  GRASP_EXPECT_THROW_MESSAGE(ComputeSummary(lines), InputError, "missing field 'status'");
  // Found by fuzz_trial_results in CI: a number where a name belongs escaped as a JSON type error.
  lines = grasp::testing::HandMadeTrialLines();
  lines[0]["object"] = 7;
  GRASP_EXPECT_THROW_MESSAGE(ComputeSummary(lines), InputError,
                             "trial 'A#000'.object: must be a string, got 7");
  lines = grasp::testing::HandMadeTrialLines();
  lines[2]["with"]["stop"] = json::array();
  GRASP_EXPECT_THROW_MESSAGE(ComputeSummary(lines), InputError,
                             "trial 'B#000'.with.stop: must be a string, got []");
}

TEST(Summary, EmptyInputGivesNullRates) {
  const json summary = ComputeSummary({});
  EXPECT_EQ(summary["num_counted"], 0);
  EXPECT_TRUE(summary["table1"]["with"]["total"]["rate"].is_null());
  EXPECT_TRUE(summary["difference"].is_null());
  EXPECT_NEAR(summary["mcnemar"]["p_value"].get<double>(), 1.0, kSumTolerance);
}

}  // namespace
}  // namespace grasp::cli
