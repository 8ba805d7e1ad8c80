#include "grasp/stats/distributions.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace grasp::stats {
namespace {

// Bisection for an increasing function f on [lo, hi] with f(lo) <= target <= f(hi); 200 halvings
// reach the resolution of a double on any bracket used here.
template <typename F>
double Bisect(F f, double target, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (f(mid) < target) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Continued fraction for the incomplete beta function (Numerical Recipes 6.4, modified Lentz).
double BetaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-16;
  const double qab = a + b;
  const double qap = a + 1.0;
  const double qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < kEps) break;
  }
  return h;
}

void CheckProbabilityOpen(double probability, const char* function) {
  if (!(probability > 0.0 && probability < 1.0)) {
    throw std::invalid_argument(std::string(function) + ": probability must be in (0, 1), got " +
                                std::to_string(probability));
  }
}

}  // namespace

double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double NormalQuantile(double probability) {
  CheckProbabilityOpen(probability, "NormalQuantile");
  return Bisect(NormalCdf, probability, -40.0, 40.0);
}

double RegularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0 && x <= 1.0)) {
    throw std::invalid_argument(
        "RegularizedIncompleteBeta: need a > 0, b > 0, 0 <= x <= 1; got a=" + std::to_string(a) +
        " b=" + std::to_string(b) + " x=" + std::to_string(x));
  }
  if (x == 0.0) return 0.0;
  if (x == 1.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  // The continued fraction converges fast for x < (a + 1) / (a + b + 2); use symmetry otherwise.
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaContinuedFraction(a, b, x) / a;
  return 1.0 - front * BetaContinuedFraction(b, a, 1.0 - x) / b;
}

double BetaQuantile(double probability, double a, double b) {
  if (!(a > 0.0) || !(b > 0.0) || !(probability >= 0.0 && probability <= 1.0)) {
    throw std::invalid_argument(
        "BetaQuantile: need a > 0, b > 0, 0 <= probability <= 1; got a=" + std::to_string(a) +
        " b=" + std::to_string(b) + " probability=" + std::to_string(probability));
  }
  if (probability == 0.0) return 0.0;
  if (probability == 1.0) return 1.0;
  return Bisect([a, b](double x) { return RegularizedIncompleteBeta(a, b, x); }, probability, 0.0,
                1.0);
}

double StudentTCdf(double t, double degrees_of_freedom) {
  if (!(degrees_of_freedom > 0.0)) {
    throw std::invalid_argument("StudentTCdf: degrees_of_freedom must be > 0, got " +
                                std::to_string(degrees_of_freedom));
  }
  const double nu = degrees_of_freedom;
  const double tail = 0.5 * RegularizedIncompleteBeta(0.5 * nu, 0.5, nu / (nu + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

double StudentTQuantile(double probability, double degrees_of_freedom) {
  CheckProbabilityOpen(probability, "StudentTQuantile");
  if (!(degrees_of_freedom > 0.0)) {
    throw std::invalid_argument("StudentTQuantile: degrees_of_freedom must be > 0, got " +
                                std::to_string(degrees_of_freedom));
  }
  auto cdf = [degrees_of_freedom](double t) { return StudentTCdf(t, degrees_of_freedom); };
  double bound = 1.0;
  while (bound < 1e300 && (cdf(bound) < probability || cdf(-bound) > probability)) bound *= 2.0;
  return Bisect(cdf, probability, -bound, bound);
}

}  // namespace grasp::stats
