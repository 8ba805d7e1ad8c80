#include "grasp/stats/mean_interval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "test_utilities/test_utilities.h"

namespace grasp::stats {
namespace {

// References quoted to 12 decimals (hand computation with t_{0.975,4} cross-checked in scipy).
constexpr double kReferenceTolerance = 1e-10;

TEST(MeanInterval, TIntervalMatchesHandComputation) {
  // mean 0.27, s^2 = sum((x - 0.27)^2) / 4 = 0.0145, t_{0.975,4} = 2.776445105.
  const std::vector<double> values = {0.2, 0.4, 0.1, 0.35, 0.3};
  EXPECT_NEAR(Mean(values), 0.27, kReferenceTolerance);
  EXPECT_NEAR(SampleStdDev(values), std::sqrt(0.0145), kReferenceTolerance);
  const ConfidenceInterval ci = MeanTInterval(values);
  EXPECT_NEAR(ci.estimate, 0.27, kReferenceTolerance);
  EXPECT_NEAR(ci.lower, 0.120483855305, kReferenceTolerance);
  EXPECT_NEAR(ci.upper, 0.419516144695, kReferenceTolerance);
}

TEST(MeanInterval, BootstrapIsSeededAndBracketsTheMean) {
  const std::vector<double> values = {0.2, 0.4, 0.1, 0.35, 0.3, 0.9, 0.05, 0.6};
  Rng rng_a(42);
  Rng rng_b(42);
  const ConfidenceInterval a = MeanBootstrapInterval(values, rng_a);
  const ConfidenceInterval b = MeanBootstrapInterval(values, rng_b);
  EXPECT_EQ(a.lower, b.lower);  // Determinism: exact equality.
  EXPECT_EQ(a.upper, b.upper);
  EXPECT_LT(a.lower, a.estimate);
  EXPECT_GT(a.upper, a.estimate);
  // The percentile bootstrap is a little narrower than the t interval for small n, but of the
  // same size: within a factor 2 of its width.
  const ConfidenceInterval t = MeanTInterval(values);
  const double ratio = (a.upper - a.lower) / (t.upper - t.lower);
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 2.0);
}

TEST(MeanInterval, ConstantValuesGiveAPointInterval) {
  const ConfidenceInterval ci = MeanTInterval({0.7, 0.7, 0.7});
  EXPECT_NEAR(ci.lower, 0.7, kReferenceTolerance);
  EXPECT_NEAR(ci.upper, 0.7, kReferenceTolerance);
}

TEST(MeanInterval, PearsonCorrelationByHand) {
  // a = (1, 2, 3), b = (2, 4, 5): sums of deviations ab = 3, aa = 2, bb = 14/3.
  EXPECT_NEAR(PearsonCorrelation({1, 2, 3}, {2, 4, 5}), 3.0 / std::sqrt(2.0 * 14.0 / 3.0), 1e-12);
  EXPECT_NEAR(PearsonCorrelation({1, 2, 3}, {3, 2, 1}), -1.0, 1e-12);
  EXPECT_EQ(PearsonCorrelation({1, 2, 3}, {4, 4, 4}), 0.0);  // no spread
  EXPECT_EQ(PearsonCorrelation({1}, {2}), 0.0);
  EXPECT_THROW(PearsonCorrelation({1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(PearsonCorrelation({}, {}), std::invalid_argument);
}

TEST(MeanInterval, RejectsBadInput) {
  GRASP_EXPECT_THROW_MESSAGE(MeanTInterval({1.0}), std::invalid_argument, "at least 2");
  GRASP_EXPECT_THROW_MESSAGE(MeanTInterval({1.0, NAN}), std::invalid_argument, "value 1");
  Rng rng(1);
  GRASP_EXPECT_THROW_MESSAGE(MeanBootstrapInterval({1.0}, rng, 0), std::invalid_argument,
                             "num_resamples");
  EXPECT_THROW(Mean({}), std::invalid_argument);
}

}  // namespace
}  // namespace grasp::stats
