#pragma once
/// @file
/// The few special functions the statistics need, written on the standard library only:
/// the standard normal and Student-t quantiles and the regularized incomplete beta function.
/// All are accurate to about 1e-12 absolute over their documented domains.

namespace grasp::stats {

/// Standard normal cumulative distribution function Phi(x).
double NormalCdf(double x);

/// Standard normal quantile: the z with Phi(z) = `probability`.
/// @throws std::invalid_argument unless 0 < probability < 1.
double NormalQuantile(double probability);

/// Regularized incomplete beta function I_x(a, b) = B(x; a, b) / B(a, b), evaluated with the
/// continued fraction of Numerical Recipes (Lentz's method).
/// @throws std::invalid_argument unless a > 0, b > 0 and 0 <= x <= 1.
double RegularizedIncompleteBeta(double a, double b, double x);

/// Quantile of the Beta(a, b) distribution: the x with I_x(a, b) = `probability`
/// (bisection to machine precision).
/// @throws std::invalid_argument unless a > 0, b > 0 and 0 <= probability <= 1.
double BetaQuantile(double probability, double a, double b);

/// Cumulative distribution function of Student's t with `degrees_of_freedom` (> 0).
/// @throws std::invalid_argument if degrees_of_freedom <= 0.
double StudentTCdf(double t, double degrees_of_freedom);

/// Quantile of Student's t: the t with StudentTCdf(t, dof) = `probability`.
/// @throws std::invalid_argument unless 0 < probability < 1 and degrees_of_freedom > 0.
double StudentTQuantile(double probability, double degrees_of_freedom);

}  // namespace grasp::stats
