#include "grasp/stats/classification_metrics.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::stats {
namespace {

// Hand-computed example: predictions 0.1, 0.4, 0.35, 0.8 for labels 0, 0, 1, 1.
const std::vector<double> kP = {0.1, 0.4, 0.35, 0.8};
const std::vector<bool> kY = {false, false, true, true};
constexpr double kExact = 1e-12;  // sums of four terms: only rounding error

TEST(ClassificationMetrics, MatchHandComputedValues) {
  EXPECT_DOUBLE_EQ(Accuracy(kP, kY), 0.75);    // 0.35 is misclassified
  EXPECT_NEAR(*RocAuc(kP, kY), 0.75, kExact);  // 3 of 4 pairs ordered
  EXPECT_NEAR(BrierScore(kP, kY), (0.01 + 0.16 + 0.4225 + 0.04) / 4, kExact);
  EXPECT_NEAR(LogLoss(kP, kY),
              -(std::log(0.9) + std::log(0.6) + std::log(0.35) + std::log(0.8)) / 4, kExact);
  EXPECT_DOUBLE_EQ(Accuracy(kP, kY, 0.3), 0.75);  // now 0.4 is wrong, 0.35 right
}

TEST(ClassificationMetrics, RocAucCountsTiesAsHalf) {
  EXPECT_NEAR(*RocAuc({0.2, 0.6, 0.6, 0.9}, {false, false, true, true}), 3.5 / 4, kExact);
  EXPECT_NEAR(*RocAuc({0.5, 0.5, 0.5, 0.5}, {false, true, false, true}), 0.5, kExact);
  EXPECT_NEAR(*RocAuc({0.9, 0.1}, {false, true}), 0.0, kExact);
  EXPECT_FALSE(RocAuc({0.2, 0.7}, {true, true}).has_value());
}

TEST(ClassificationMetrics, ReliabilityTableAndEce) {
  const auto table = ReliabilityTable(kP, kY, 2);
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(table[0].count, 3);
  EXPECT_NEAR(table[0].mean_predicted, 0.85 / 3, kExact);
  EXPECT_NEAR(table[0].observed_rate, 1.0 / 3, kExact);
  EXPECT_EQ(table[1].count, 1);
  EXPECT_NEAR(table[1].mean_predicted, 0.8, kExact);
  EXPECT_DOUBLE_EQ(table[1].observed_rate, 1.0);
  EXPECT_NEAR(ExpectedCalibrationError(kP, kY, 2), 0.75 * 0.05 + 0.25 * 0.2, kExact);
  // Edges: p = 0.5 opens the upper bin, p = 1 falls in the last bin.
  const auto edges = ReliabilityTable({0.5, 1.0, 0.0}, {true, true, false}, 2);
  EXPECT_EQ(edges[0].count, 1);
  EXPECT_EQ(edges[1].count, 2);
  EXPECT_NEAR(ExpectedCalibrationError({0.5, 1.0, 0.0}, {true, true, false}, 2), 1.0 / 6, kExact);
}

TEST(ClassificationMetrics, TenBinEceCountsEachBinsStableGrasps) {
  // Ten bins: 0.1 -> [0.1, 0.2), 0.35 -> [0.3, 0.4), 0.4 -> [0.4, 0.5), 0.8 -> [0.8, 0.9), each
  // alone, so ECE = (0.1 + 0.65 + 0.4 + 0.2) / 4.
  EXPECT_NEAR(ExpectedCalibrationError(kP, kY), 1.35 / 4, kExact);
  const auto table = ReliabilityTable(kP, kY);
  ASSERT_EQ(table.size(), 10u);
  EXPECT_EQ(table[3].count, 1);
  EXPECT_EQ(table[3].num_stable, 1);  // 0.35 was stable
  EXPECT_EQ(table[4].num_stable, 0);  // 0.4 was not
  // p = 1 falls in the last bin [0.9, 1.0] with 0.95: mean 0.975, observed 1/2.
  const auto last = ReliabilityTable({1.0, 0.95, 0.05}, {true, false, false});
  EXPECT_EQ(last[9].count, 2);
  EXPECT_EQ(last[9].num_stable, 1);
  EXPECT_NEAR(last[9].mean_predicted, 0.975, kExact);
  EXPECT_NEAR(ExpectedCalibrationError({1.0, 0.95, 0.05}, {true, false, false}),
              (2 * 0.475 + 0.05) / 3, kExact);
  // The largest double below 0.9 belongs in [0.8, 0.9) although 10 times it rounds to 9.
  const double below = std::nextafter(0.9, 0.0);
  EXPECT_EQ(ReliabilityTable({below}, {true})[8].count, 1);
  EXPECT_EQ(ReliabilityTable({0.9}, {true})[9].count, 1);
}

TEST(ClassificationMetrics, CountClusteredCountsValuesSharedByThreeOrMore) {
  EXPECT_EQ(CountClustered({0.5, 0.5, 0.5}), 3);
  EXPECT_EQ(CountClustered({0.5, 0.5, 0.7}), 0);  // two equal values are no cluster
  EXPECT_EQ(CountClustered({}), 0);
  // 0.1234, 0.1231 and 0.1229 all round to 0.123; 0.1236 rounds to 0.124.
  EXPECT_EQ(CountClustered({0.1234, 0.1231, 0.1229, 0.1236}), 3);
  // Four of one value and two of another: 4.
  EXPECT_EQ(CountClustered({0.2, 0.2, 0.2, 0.2, 0.9, 0.9}), 4);
  // 0.0625 is exact in binary and rounds half to even, to 0.062 (as Python's round does).
  EXPECT_EQ(CountClustered({0.0625, 0.0624, 0.0616}), 3);
  EXPECT_EQ(CountClustered({0.0625, 0.063, 0.0631}), 0);
  // Other rules: exact to 1 decimal, pairs.
  EXPECT_EQ(CountClustered({0.31, 0.29, 0.7}, 1, 2), 2);
  GRASP_EXPECT_THROW_MESSAGE(CountClustered({0.5}, -1), std::invalid_argument, "decimals = -1");
  GRASP_EXPECT_THROW_MESSAGE(CountClustered({0.5}, 3, 0), std::invalid_argument, "min_shared = 0");
  EXPECT_EQ(Summarize({0.5, 0.5, 0.5, 0.2}, {true, false, true, true}).num_clustered, 3);
}

TEST(ClassificationMetrics, SummaryPrintsAndSerialises) {
  const ClassificationSummary s = Summarize(kP, kY, 4);
  EXPECT_EQ(s.num_examples, 4);
  EXPECT_EQ(s.num_stable, 2);
  EXPECT_EQ(s.reliability.size(), 4u);
  const std::string text = s.ToString("prototype 3");
  EXPECT_NE(text.find("prototype 3: n = 4 (2 stable)"), std::string::npos) << text;
  EXPECT_NE(text.find("accuracy 0.7500"), std::string::npos) << text;
  const nlohmann::json j = s;
  EXPECT_EQ(j["reliability"].size(), 4u);
  EXPECT_TRUE(nlohmann::json(Summarize({0.3}, {true})).at("roc_auc").is_null());
  EXPECT_NE(Summarize({0.3}, {true}).ToString().find("ROC AUC n/a"), std::string::npos);
}

TEST(ClassificationMetrics, SummaryReadsBackFromJson) {
  const ClassificationSummary s = Summarize(kP, kY, 4);
  const ClassificationSummary back = SummaryFromJson(nlohmann::json(s), "test");
  // JSON keeps doubles exactly (round-trip formatting), so the printed forms agree to the digit.
  EXPECT_EQ(back.ToString("t"), s.ToString("t"));
  EXPECT_EQ(nlohmann::json(back), nlohmann::json(s));
  EXPECT_FALSE(SummaryFromJson(nlohmann::json(Summarize({0.3}, {true})), "t").roc_auc.has_value());
  EXPECT_EQ(back.num_clustered, 0);
  EXPECT_EQ(back.reliability[1].num_stable, 1);  // 0.35 (stable) and 0.4 in [0.25, 0.5)
  // A report written before num_clustered and num_stable: nullopt, and the rate times the count.
  nlohmann::json older = s;
  older.erase("num_clustered");
  for (auto& bin : older["reliability"]) bin.erase("num_stable");
  const ClassificationSummary old_back = SummaryFromJson(older, "old");
  EXPECT_FALSE(old_back.num_clustered.has_value());
  EXPECT_EQ(old_back.reliability[1].num_stable, 1);
  nlohmann::json too_many = s;
  too_many["reliability"][1]["num_stable"] = 3;
  GRASP_EXPECT_THROW_MESSAGE(SummaryFromJson(too_many, "r"), InputError,
                             "r: reliability[1]: field 'num_stable': 3 is not in [0, count = 2]");

  nlohmann::json missing = s;
  missing.erase("brier_score");
  GRASP_EXPECT_THROW_MESSAGE(SummaryFromJson(missing, "r.json: classifier"), InputError,
                             "r.json: classifier: field 'brier_score': missing");
  nlohmann::json mistyped = s;
  mistyped["reliability"][1]["count"] = "two";
  GRASP_EXPECT_THROW_MESSAGE(SummaryFromJson(mistyped, "r"), InputError,
                             "r: reliability[1]: field 'count'");
  nlohmann::json short_table = s;
  short_table["reliability"].erase(short_table["reliability"].begin());
  GRASP_EXPECT_THROW_MESSAGE(SummaryFromJson(short_table, "r"), InputError, "bin counts add up to");
  GRASP_EXPECT_THROW_MESSAGE(SummaryFromJson(nlohmann::json::array(), "r"), InputError,
                             "expected a JSON object");
}

TEST(ClassificationMetrics, RejectsBadInput) {
  GRASP_EXPECT_THROW_MESSAGE(Accuracy({0.1, 1.5}, {true, false}), std::invalid_argument,
                             "p[1] = 1.5");
  GRASP_EXPECT_THROW_MESSAGE(BrierScore({0.1}, {true, false}), std::invalid_argument,
                             "p has 1 entries but stable has 2");
  GRASP_EXPECT_THROW_MESSAGE(RocAuc({}, {}), std::invalid_argument, "empty");
  GRASP_EXPECT_THROW_MESSAGE(ReliabilityTable(kP, kY, 0), std::invalid_argument, "num_bins = 0");
  GRASP_EXPECT_THROW_MESSAGE(LogLoss({std::nan("")}, {true}), std::invalid_argument, "p[0]");
}

}  // namespace
}  // namespace grasp::stats
