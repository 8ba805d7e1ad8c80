#include "summary/summary.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "experiments/summary/summary_fixture.h"
#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

// The paper's threshold: p above it is predicted stable.
constexpr double kThreshold = 0.5;

using nlohmann::json;

// Means of a few decimals: only the rounding of the sums, far below 1e-12.
constexpr double kSumTolerance = 1e-12;

using grasp::testing::HandMadeTrialRecords;

// The index of the hand-made trial `key`.
std::size_t IndexOf(const std::vector<PairedTrialRecord>& trials, const std::string& key) {
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].key == key) return i;
  }
  ADD_FAILURE() << "no trial " << key;
  return 0;
}

TEST(Summary, CountsTable1ByHand) {
  const json summary = ComputeSummary(HandMadeTrialRecords(), kThreshold);
  EXPECT_EQ(summary["schema"], kSummarySchema);
  EXPECT_EQ(summary["predicted_stable_threshold"], 0.5);
  EXPECT_EQ(summary["num_lines"], 8);
  EXPECT_EQ(summary["num_counted"], 7);
  EXPECT_EQ(summary["excluded"]["by_reason"]["sim_fault"], 1);
  const json& with = summary["table1"]["with"];
  const json& without = summary["table1"]["without"];
  EXPECT_EQ(with["total"]["stable"], 3);
  EXPECT_EQ(with["total"]["unstable"], 4);
  EXPECT_EQ(with["predicted_stable"]["stable"], 1);
  EXPECT_EQ(with["predicted_stable"]["unstable"], 1);
  EXPECT_EQ(with["predicted_unstable"]["stable"], 2);
  EXPECT_EQ(with["predicted_unstable"]["unstable"], 3);
  EXPECT_EQ(with["failures"],
            json({{"slipped", 1}, {"dropped", 1}, {"no_contact", 1}, {"no_grasp_planned", 1}}));
  EXPECT_EQ(without["total"]["stable"], 2);
  EXPECT_EQ(without["predicted_unstable"]["stable"], 1);
  EXPECT_NEAR(summary["difference"].get<double>(), 1.0 / 7.0, kSumTolerance);
  const json& wilson = with["total"]["wilson"];
  EXPECT_LT(wilson[0].get<double>(), 0.5);
  EXPECT_GT(wilson[1].get<double>(), 0.5);
}

TEST(Summary, ExcludesALineOfAnotherStatus) {
  std::vector<PairedTrialRecord> trials = HandMadeTrialRecords();
  trials[IndexOf(trials, "C#001")].status = "no_grasp_planned";  // a status experience lines use
  const json summary = ComputeSummary(trials, kThreshold);
  EXPECT_EQ(summary["num_counted"], 6);
  EXPECT_EQ(summary["excluded"]["by_reason"]["status:no_grasp_planned"], 1);
}

TEST(Summary, PairsOutcomesForMcNemar) {
  const json summary = ComputeSummary(HandMadeTrialRecords(), kThreshold);
  const json& mcnemar = summary["mcnemar"];
  EXPECT_EQ(mcnemar["both_stable"], 1);                               // A#000
  EXPECT_EQ(mcnemar["only_a"], 2);                                    // B#000, B#001 rescued
  EXPECT_EQ(mcnemar["only_b"], 1);                                    // C#000 lost by adapting
  EXPECT_EQ(mcnemar["both_unstable"], 3);                             // A#001, C#001, E#000
  EXPECT_NEAR(mcnemar["p_value"].get<double>(), 1.0, kSumTolerance);  // 2 * (1 + 3) / 8.
  EXPECT_EQ(summary["mcnemar_predicted_unstable"]["n"], 5);
}

TEST(Summary, AdaptionStatisticsByHand) {
  const json adaption = ComputeSummary(HandMadeTrialRecords(), kThreshold)["adaption"];
  EXPECT_EQ(adaption["num_adapted"], 5);
  EXPECT_EQ(adaption["iterations_histogram"], json::array({2, 2, 1}));
  EXPECT_NEAR(adaption["initial_p"]["mean"].get<double>(), 0.2, kSumTolerance);
  EXPECT_NEAR(adaption["final_p"]["mean"].get<double>(), 0.34, kSumTolerance);
  EXPECT_EQ(adaption["steps"]["n"], 4);
  EXPECT_EQ(adaption["steps"]["raised"], 4);  // b2 > a in every hand-made step
  EXPECT_NEAR(adaption["steps"]["a"]["mean"].get<double>(), 0.3125, kSumTolerance);
  EXPECT_NEAR(adaption["steps"]["b1"]["mean"].get<double>(), 0.55, kSumTolerance);
  EXPECT_NEAR(adaption["steps"]["b2"]["mean"].get<double>(), 0.4875, kSumTolerance);
  EXPECT_EQ(adaption["stop_reasons"], json({{"stable", 2},
                                            {"no_improving_action", 1},
                                            {"lost_contact", 1},
                                            {"no_grasp_planned", 1}}));
  EXPECT_EQ(adaption["per_trial"].size(), 5u);
  EXPECT_EQ(adaption["per_trial"][0]["key"], "B#000");
}

TEST(Summary, CountsActionsThatRaisedTheEstimate) {
  std::vector<PairedTrialRecord> trials = HandMadeTrialRecords();
  trials[IndexOf(trials, "C#000")].with.iterations[0].b2 = 0.4;  // b2 == a is not a rise
  trials[IndexOf(trials, "B#001")].with.iterations[0].b2 = 0.1;  // the first step: b2 < a
  const json steps = ComputeSummary(trials, kThreshold)["adaption"]["steps"];
  EXPECT_EQ(steps["n"], 4);
  EXPECT_EQ(steps["raised"], 2);  // B#000 and B#001's second step
}

TEST(Summary, CalibrationOfPredictedStableGrasps) {
  const json calibration = ComputeSummary(HandMadeTrialRecords(), kThreshold)["calibration"];
  const json& stable = calibration["predicted_stable"];
  EXPECT_EQ(stable["n"], 4);  // A#000, A#001 initially; B#000, B#001 after adaption.
  EXPECT_EQ(stable["stable"], 3);
  EXPECT_NEAR(stable["mean_p"].get<double>(), 0.7125, kSumTolerance);
  EXPECT_NEAR(stable["expected_failures"].get<double>(), 1.15, kSumTolerance);
  // The predicted-stable grasps' reliability, in the one bin schema of the calibration blocks
  // (10 bins over [0, 1]): 0.55 and 0.6 in [0.5, 0.6) and [0.6, 0.7), 0.8 and 0.9 above.
  const json& block = calibration["predicted_stable_block"];
  EXPECT_EQ(block["n"], 4);
  ASSERT_EQ(block["reliability"].size(), 10u);
  EXPECT_EQ(block["reliability"][5]["count"], 1);
  EXPECT_EQ(block["reliability"][9]["count"], 1);
  EXPECT_FALSE(calibration.contains("bins_all_initial"));  // initial_all's reliability says it
  EXPECT_EQ(calibration["initial_all"]["reliability"].size(), 10u);
}

TEST(Summary, TheStableThresholdIsTheRuns) {
  const json summary = ComputeSummary(HandMadeTrialRecords(), 0.85);  // the run's adaption setting
  EXPECT_EQ(summary["predicted_stable_threshold"], 0.85);
  EXPECT_EQ(summary["table1"]["with"]["predicted_stable"]["n"], 1);  // only A#001's 0.9
}

TEST(Summary, TrialsTableListsEveryLine) {
  const json rows = ComputeSummary(HandMadeTrialRecords(), kThreshold)["trials"];
  ASSERT_EQ(rows.size(), HandMadeTrialRecords().size());  // the excluded sim fault included
  EXPECT_EQ(rows[0]["key"], "A#000");
  EXPECT_EQ(rows[0]["without"], "stable");
  EXPECT_EQ(rows[2]["iterations"], 1);  // B#000's one correction
}

TEST(Summary, BaselineRows) {
  const json baselines = ComputeSummary(HandMadeTrialRecords(), kThreshold)["baselines"];
  const json& random = baselines["random"];
  EXPECT_EQ(random["missing"], 2);  // C#000 and C#001 have no method rows
  // The predicted-stable trials lifted at once (the "without" outcome), and E#000 (no plan)
  // fails every row.
  EXPECT_EQ(random["total"]["n"], 5);
  EXPECT_EQ(random["total"]["stable"], 2);
  EXPECT_EQ(random["failures"]["no_grasp_planned"], 1);
  EXPECT_EQ(random["mcnemar_vs_with"]["only_b"], 1);  // B#000: only "with" held.
  EXPECT_EQ(random["mcnemar_vs_with"]["only_a"], 0);
  EXPECT_EQ(baselines["oracle"]["total"]["stable"], 3);
  EXPECT_EQ(baselines["naive"]["total"]["stable"], 2);
}

TEST(Summary, DoesNotDependOnLineOrder) {
  auto trials = HandMadeTrialRecords();
  const std::string forward = ComputeSummary(trials, kThreshold).dump();
  std::reverse(trials.begin(), trials.end());
  EXPECT_EQ(ComputeSummary(trials, kThreshold).dump(), forward);
}

TEST(Summary, EmptyInputGivesNullRates) {
  const json summary = ComputeSummary(std::vector<PairedTrialRecord>{}, kThreshold);
  EXPECT_EQ(summary["num_counted"], 0);
  EXPECT_EQ(summary["predicted_stable_threshold"], kThreshold);
  EXPECT_TRUE(summary["table1"]["with"]["total"]["rate"].is_null());
  EXPECT_TRUE(summary["difference"].is_null());
  EXPECT_NEAR(summary["mcnemar"]["p_value"].get<double>(), 1.0, kSumTolerance);
}

}  // namespace
}  // namespace grasp::cli
