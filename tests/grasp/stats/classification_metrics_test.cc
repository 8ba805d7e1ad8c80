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
