#pragma once
/// @file
/// Confidence intervals for a binomial proportion (a success rate such as "88.1% of the grasps
/// were stable").
///
/// - Wilson score interval: with z = Phi^-1(1 - alpha/2) and p = k/n,
///   centre = (p + z^2/(2n)) / (1 + z^2/n),
///   half width = z / (1 + z^2/n) * sqrt(p(1-p)/n + z^2/(4n^2)).
///   Good coverage for small n; never leaves [0, 1].
/// - Clopper-Pearson ("exact") interval: lower = Beta^-1(alpha/2; k, n-k+1),
///   upper = Beta^-1(1-alpha/2; k+1, n-k), with lower = 0 when k = 0 and upper = 1 when k = n.
///   Conservative: its coverage is at least the nominal level for every true rate.

namespace grasp::stats {

/// A two-sided confidence interval [lower, upper] for a quantity, with its point estimate.
struct ConfidenceInterval {
  double estimate{0.0};     ///< Point estimate (k/n for a proportion, the mean for a mean).
  double lower{0.0};        ///< Lower bound.
  double upper{0.0};        ///< Upper bound.
  double confidence{0.95};  ///< Nominal two-sided confidence level, e.g. 0.95.
};

/// Wilson score interval for `successes` out of `trials`.
/// @throws std::invalid_argument unless 0 <= successes <= trials, trials > 0 and
///         0 < confidence < 1.
ConfidenceInterval WilsonInterval(int successes, int trials, double confidence = 0.95);

/// Exact Clopper-Pearson interval for `successes` out of `trials`.
/// @throws std::invalid_argument unless 0 <= successes <= trials, trials > 0 and
///         0 < confidence < 1.
ConfidenceInterval ClopperPearsonInterval(int successes, int trials, double confidence = 0.95);

/// Probability P(X <= k) for X ~ Binomial(n, p), summed exactly in log space.
/// @throws std::invalid_argument unless n >= 0 and 0 <= p <= 1.
double BinomialCdf(int k, int n, double p);

}  // namespace grasp::stats
