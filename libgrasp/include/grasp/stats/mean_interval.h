#pragma once
/// @file
/// Confidence intervals for a mean (e.g. the mean estimated stability of the initial grasps).
///
/// - Student-t interval: mean +- t_{1-alpha/2, n-1} * s / sqrt(n), s the sample standard
///   deviation (n - 1 in the denominator). Needs n >= 2.
/// - Percentile bootstrap: the alpha/2 and 1-alpha/2 empirical quantiles of the means of
///   `num_resamples` resamples drawn with replacement using the given seeded generator.

#include <vector>

#include "grasp/common/random.h"
#include "grasp/stats/binomial.h"

namespace grasp::stats {

/// Arithmetic mean.
/// @throws std::invalid_argument if `values` is empty.
double Mean(const std::vector<double>& values);

/// Sample standard deviation (n - 1 in the denominator); 0 for a single value.
/// @throws std::invalid_argument if `values` is empty.
double SampleStdDev(const std::vector<double>& values);

/// Pearson correlation of paired values; 0 when either side has no spread (or one pair).
/// @throws std::invalid_argument if the sizes differ or there are no values.
double PearsonCorrelation(const std::vector<double>& a, const std::vector<double>& b);

/// Student-t confidence interval for the mean.
/// @throws std::invalid_argument if fewer than 2 values, a value is not finite, or
///         confidence is not in (0, 1).
ConfidenceInterval MeanTInterval(const std::vector<double>& values, double confidence = 0.95);

/// Percentile-bootstrap confidence interval for the mean; deterministic for a given `rng` state.
/// @throws std::invalid_argument if `values` is empty, a value is not finite,
///         num_resamples < 1 or confidence is not in (0, 1).
ConfidenceInterval MeanBootstrapInterval(const std::vector<double>& values, Rng& rng,
                                         int num_resamples = 2000, double confidence = 0.95);

}  // namespace grasp::stats
