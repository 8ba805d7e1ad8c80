#include "grasp/stats/binomial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "grasp/stats/distributions.h"
#include "test_utilities/test_utilities.h"

namespace grasp::stats {
namespace {

// Reference values are quoted to 10 decimals (from the closed forms below or from published
// tables, cross-checked with scipy.stats); the special functions are accurate to ~1e-12, so 1e-9
// only absorbs the rounding of the quoted references.
constexpr double kTableTolerance = 1e-9;
// Printed statistical tables give 3-4 decimals.
constexpr double kPrintedTableTolerance = 5e-4;

TEST(Distributions, NormalQuantileMatchesTables) {
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, kTableTolerance);
  EXPECT_NEAR(NormalQuantile(0.001), -3.090232306167813, kTableTolerance);
  EXPECT_NEAR(NormalQuantile(0.5), 0.0, kTableTolerance);
  EXPECT_THROW(NormalQuantile(1.0), std::invalid_argument);
}

TEST(Distributions, StudentTQuantileMatchesTables) {
  EXPECT_NEAR(StudentTQuantile(0.975, 1), 12.706, kPrintedTableTolerance);
  EXPECT_NEAR(StudentTQuantile(0.975, 10), 2.228, kPrintedTableTolerance);
  EXPECT_NEAR(StudentTQuantile(0.995, 4), 4.604, kPrintedTableTolerance);
  EXPECT_NEAR(StudentTQuantile(0.975, 10), 2.2281388519649385, kTableTolerance);
  // t with 1 degree of freedom is Cauchy: F(t) = 1/2 + atan(t)/pi.
  EXPECT_NEAR(StudentTCdf(2.0, 1), 0.5 + std::atan(2.0) / std::numbers::pi, kTableTolerance);
  EXPECT_NEAR(StudentTCdf(1.5, 3), 0.8847080673775886, kTableTolerance);
}

TEST(Distributions, IncompleteBetaMatchesClosedForms) {
  // I_x(1, 1) = x;  I_x(a, 1) = x^a;  I_x(1, b) = 1 - (1-x)^b.
  EXPECT_NEAR(RegularizedIncompleteBeta(1, 1, 0.3), 0.3, kTableTolerance);
  EXPECT_NEAR(RegularizedIncompleteBeta(3, 1, 0.7), std::pow(0.7, 3), kTableTolerance);
  EXPECT_NEAR(RegularizedIncompleteBeta(1, 4, 0.2), 1 - std::pow(0.8, 4), kTableTolerance);
  EXPECT_NEAR(RegularizedIncompleteBeta(2.5, 1.5, 0.3), 0.0889437231706656, kTableTolerance);
  EXPECT_THROW(RegularizedIncompleteBeta(0.0, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(RegularizedIncompleteBeta(1.0, 1.0, 1.5), std::invalid_argument);
}

TEST(BinomialInterval, WilsonMatchesHandComputation) {
  // 5/10: the interval is symmetric about 1/2 with half width
  // z/(1+z^2/10) * sqrt(0.025 + z^2/400).
  const double z = 1.959963984540054;
  const double half = z / (1 + z * z / 10) * std::sqrt(0.025 + z * z / 400);
  const ConfidenceInterval ci = WilsonInterval(5, 10);
  EXPECT_NEAR(ci.lower, 0.5 - half, kTableTolerance);
  EXPECT_NEAR(ci.upper, 0.5 + half, kTableTolerance);
  EXPECT_NEAR(ci.lower, 0.2365930905, kTableTolerance);
  EXPECT_DOUBLE_EQ(ci.estimate, 0.5);
}

TEST(BinomialInterval, WilsonMatchesReferenceValues) {
  // The paper's rates: 37/42 with corrections, 30/42 without.
  const ConfidenceInterval with = WilsonInterval(37, 42);
  EXPECT_NEAR(with.lower, 0.7499960974, kTableTolerance);
  EXPECT_NEAR(with.upper, 0.9480619667, kTableTolerance);
  const ConfidenceInterval without = WilsonInterval(30, 42);
  EXPECT_NEAR(without.lower, 0.5643279073, kTableTolerance);
  EXPECT_NEAR(without.upper, 0.8283297537, kTableTolerance);
  const ConfidenceInterval ninety = WilsonInterval(8, 17, 0.90);
  EXPECT_NEAR(ninety.lower, 0.2896340358, kTableTolerance);
  EXPECT_NEAR(ninety.upper, 0.6596188228, kTableTolerance);
  EXPECT_NEAR(WilsonInterval(0, 10).lower, 0.0, kTableTolerance);
  EXPECT_NEAR(WilsonInterval(0, 10).upper, 0.2775327999, kTableTolerance);
}

TEST(BinomialInterval, ClopperPearsonMatchesClosedFormsAtTheEdges) {
  // k = 0: upper = 1 - (alpha/2)^(1/n);  k = n: lower = (alpha/2)^(1/n).
  const ConfidenceInterval none = ClopperPearsonInterval(0, 10);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, 1.0 - std::pow(0.025, 0.1), kTableTolerance);
  const ConfidenceInterval all = ClopperPearsonInterval(210, 210);
  EXPECT_NEAR(all.lower, std::pow(0.025, 1.0 / 210), kTableTolerance);
  EXPECT_EQ(all.upper, 1.0);
}

TEST(BinomialInterval, ClopperPearsonMatchesReferenceValues) {
  const ConfidenceInterval half = ClopperPearsonInterval(5, 10);
  EXPECT_NEAR(half.lower, 0.1870860284, kTableTolerance);
  EXPECT_NEAR(half.upper, 0.8129139716, kTableTolerance);
  const ConfidenceInterval rescued = ClopperPearsonInterval(15, 18);
  EXPECT_NEAR(rescued.lower, 0.5858225086, kTableTolerance);
  EXPECT_NEAR(rescued.upper, 0.9642149169, kTableTolerance);
  const ConfidenceInterval with = ClopperPearsonInterval(37, 42);
  EXPECT_NEAR(with.lower, 0.7436833224, kTableTolerance);
  EXPECT_NEAR(with.upper, 0.9601944711, kTableTolerance);
}

TEST(BinomialInterval, ClopperPearsonIsWiderThanWilson) {
  for (int k : {1, 8, 15, 17}) {
    const ConfidenceInterval cp = ClopperPearsonInterval(k, 18);
    const ConfidenceInterval wilson = WilsonInterval(k, 18);
    EXPECT_LT(cp.lower, wilson.lower) << k;
    EXPECT_GT(cp.upper, wilson.upper) << k;
  }
}

TEST(BinomialInterval, RejectsBadCounts) {
  GRASP_EXPECT_THROW_MESSAGE(WilsonInterval(5, 0), std::invalid_argument, "trials=0");
  GRASP_EXPECT_THROW_MESSAGE(WilsonInterval(11, 10), std::invalid_argument, "successes=11");
  GRASP_EXPECT_THROW_MESSAGE(ClopperPearsonInterval(-1, 10), std::invalid_argument, "successes=-1");
  GRASP_EXPECT_THROW_MESSAGE(ClopperPearsonInterval(1, 10, 1.0), std::invalid_argument,
                             "confidence");
}

TEST(BinomialCdf, MatchesHandSums) {
  // P(X <= 1), X ~ Bin(8, 1/2) = (1 + 8) / 256.
  EXPECT_NEAR(BinomialCdf(1, 8, 0.5), 9.0 / 256.0, kTableTolerance);
  // P(X <= 2), X ~ Bin(4, 0.3) = 0.7^4 + 4*0.3*0.7^3 + 6*0.09*0.49.
  EXPECT_NEAR(BinomialCdf(2, 4, 0.3), 0.2401 + 0.4116 + 0.2646, kTableTolerance);
  EXPECT_EQ(BinomialCdf(-1, 4, 0.3), 0.0);
  EXPECT_EQ(BinomialCdf(4, 4, 0.3), 1.0);
  EXPECT_THROW(BinomialCdf(1, 4, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace grasp::stats
