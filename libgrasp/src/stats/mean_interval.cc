#include "grasp/stats/mean_interval.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "grasp/stats/distributions.h"

namespace grasp::stats {
namespace {

void CheckValues(const std::vector<double>& values, std::size_t min_size, const char* function) {
  if (values.size() < min_size) {
    throw std::invalid_argument(std::string(function) + ": need at least " +
                                std::to_string(min_size) + " values, got " +
                                std::to_string(values.size()));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument(std::string(function) + ": value " + std::to_string(i) +
                                  " is not finite");
    }
  }
}

void CheckConfidence(double confidence, const char* function) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument(std::string(function) + ": confidence must be in (0, 1), got " +
                                std::to_string(confidence));
  }
}

// Empirical quantile with linear interpolation between order statistics (type 7, as R/NumPy).
double SortedQuantile(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

}  // namespace

double Mean(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("Mean: no values");
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double SampleStdDev(const std::vector<double>& values) {
  const double mean = Mean(values);
  if (values.size() < 2) return 0.0;
  double sum_sq = 0.0;
  for (double v : values) sum_sq += (v - mean) * (v - mean);
  return std::sqrt(sum_sq / static_cast<double>(values.size() - 1));
}

double PearsonCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("PearsonCorrelation: " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " values");
  }
  const double mean_a = Mean(a), mean_b = Mean(b);
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ab += (a[i] - mean_a) * (b[i] - mean_b);
    aa += (a[i] - mean_a) * (a[i] - mean_a);
    bb += (b[i] - mean_b) * (b[i] - mean_b);
  }
  return aa > 0.0 && bb > 0.0 ? ab / std::sqrt(aa * bb) : 0.0;
}

ConfidenceInterval MeanTInterval(const std::vector<double>& values, double confidence) {
  CheckValues(values, 2, "MeanTInterval");
  CheckConfidence(confidence, "MeanTInterval");
  const double n = static_cast<double>(values.size());
  const double mean = Mean(values);
  const double t = StudentTQuantile(0.5 + 0.5 * confidence, n - 1.0);
  const double half = t * SampleStdDev(values) / std::sqrt(n);
  return {mean, mean - half, mean + half, confidence};
}

ConfidenceInterval MeanBootstrapInterval(const std::vector<double>& values, Rng& rng,
                                         int num_resamples, double confidence) {
  CheckValues(values, 1, "MeanBootstrapInterval");
  CheckConfidence(confidence, "MeanBootstrapInterval");
  if (num_resamples < 1) {
    throw std::invalid_argument("MeanBootstrapInterval: num_resamples must be >= 1, got " +
                                std::to_string(num_resamples));
  }
  const std::size_t n = values.size();
  std::vector<double> means(static_cast<std::size_t>(num_resamples));
  for (double& mean : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += values[rng.UniformInt(n)];
    mean = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const double alpha = 1.0 - confidence;
  return {Mean(values), SortedQuantile(means, 0.5 * alpha),
          SortedQuantile(means, 1.0 - 0.5 * alpha), confidence};
}

}  // namespace grasp::stats
