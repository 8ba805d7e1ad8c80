#include "grasp/stats/binomial.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "grasp/stats/distributions.h"

namespace grasp::stats {
namespace {

void CheckCounts(int successes, int trials, double confidence, const char* function) {
  if (trials <= 0 || successes < 0 || successes > trials) {
    throw std::invalid_argument(std::string(function) +
                                ": need 0 <= successes <= trials and trials > 0; got successes=" +
                                std::to_string(successes) + " trials=" + std::to_string(trials));
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument(std::string(function) + ": confidence must be in (0, 1), got " +
                                std::to_string(confidence));
  }
}

}  // namespace

ConfidenceInterval WilsonInterval(int successes, int trials, double confidence) {
  CheckCounts(successes, trials, confidence, "WilsonInterval");
  const double n = trials;
  const double p = successes / n;
  const double z = NormalQuantile(0.5 + 0.5 * confidence);
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {p, std::max(0.0, centre - half), std::min(1.0, centre + half), confidence};
}

ConfidenceInterval ClopperPearsonInterval(int successes, int trials, double confidence) {
  CheckCounts(successes, trials, confidence, "ClopperPearsonInterval");
  const double alpha = 1.0 - confidence;
  const double k = successes;
  const double n = trials;
  const double lower = successes == 0 ? 0.0 : BetaQuantile(0.5 * alpha, k, n - k + 1.0);
  const double upper = successes == trials ? 1.0 : BetaQuantile(1.0 - 0.5 * alpha, k + 1.0, n - k);
  return {k / n, lower, upper, confidence};
}

double BinomialCdf(int k, int n, double p) {
  if (n < 0 || !(p >= 0.0 && p <= 1.0)) {
    throw std::invalid_argument("BinomialCdf: need n >= 0 and 0 <= p <= 1; got n=" +
                                std::to_string(n) + " p=" + std::to_string(p));
  }
  if (k < 0) return 0.0;
  if (k >= n) return 1.0;
  if (p == 0.0) return 1.0;
  if (p == 1.0) return 0.0;
  const double log_p = std::log(p);
  const double log_q = std::log1p(-p);
  const double log_n_factorial = std::lgamma(n + 1.0);
  double sum = 0.0;
  for (int i = 0; i <= k; ++i) {
    const double log_term = log_n_factorial - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) +
                            i * log_p + (n - i) * log_q;
    sum += std::exp(log_term);
  }
  return std::min(1.0, sum);
}

}  // namespace grasp::stats
