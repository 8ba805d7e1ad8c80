#include "grasp/stats/mcnemar.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "test_utilities/test_utilities.h"

namespace grasp::stats {
namespace {

// The p-values are finite sums of binomial terms computed in log space: ~1e-15 relative error.
constexpr double kSumTolerance = 1e-12;

TEST(McNemar, MatchesHandComputedBinomialSums) {
  // b = 1, c = 7: p = 2 * (C(8,0) + C(8,1)) / 2^8 = 18 / 256.
  EXPECT_NEAR(ExactMcNemarPValue(1, 7), 18.0 / 256.0, kSumTolerance);
  // b = 0, c = 7: p = 2 / 2^7.
  EXPECT_NEAR(ExactMcNemarPValue(0, 7), 2.0 / 128.0, kSumTolerance);
  // b = 2, c = 10: p = 2 * (1 + 12 + 66) / 4096.
  EXPECT_NEAR(ExactMcNemarPValue(10, 2), 158.0 / 4096.0, kSumTolerance);
  // Symmetric counts give p = 1 (the doubled tail passes 1 and is clipped).
  EXPECT_EQ(ExactMcNemarPValue(5, 5), 1.0);
  EXPECT_EQ(ExactMcNemarPValue(0, 0), 1.0);
}

TEST(McNemar, PaperTableGivesItsPValue) {
  // The paper's predicted-unstable row: 15 rescued with corrections vs 8 without, over 18
  // objects. If the 8 are among the 15 (no object lost by adapting), the discordant pairs are
  // b = 7 (only with) and c = 0: p = 2 / 128.
  const McNemarResult result = ExactMcNemarTest(8, 7, 0, 3);
  EXPECT_EQ(result.num_pairs(), 18);
  EXPECT_NEAR(result.p_value, 2.0 / 128.0, kSumTolerance);
}

TEST(McNemar, CountsPairedVectors) {
  const std::vector<bool> a = {true, true, false, false, true, false};
  const std::vector<bool> b = {true, false, true, false, false, false};
  const McNemarResult result = ExactMcNemarTest(a, b);
  EXPECT_EQ(result.both_success, 1);
  EXPECT_EQ(result.only_a, 2);
  EXPECT_EQ(result.only_b, 1);
  EXPECT_EQ(result.both_failure, 2);
  EXPECT_NEAR(result.p_value, 1.0, kSumTolerance);  // 2 * (1 + 3) / 8 = 1.
}

TEST(McNemar, RejectsBadInput) {
  GRASP_EXPECT_THROW_MESSAGE(ExactMcNemarPValue(-1, 3), std::invalid_argument, "only_a=-1");
  GRASP_EXPECT_THROW_MESSAGE(ExactMcNemarTest(std::vector<bool>{true}, std::vector<bool>{}),
                             std::invalid_argument, "differ in length");
}

}  // namespace
}  // namespace grasp::stats
