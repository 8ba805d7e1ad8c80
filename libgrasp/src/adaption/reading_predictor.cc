#include "grasp/adaption/reading_predictor.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace grasp {

void CheckReadingLayout(const TactileReading& reading, const TactileLayout& layout,
                        const std::string& what) {
  const auto fail = [&what](const std::string& problem) {
    throw std::invalid_argument(what + ": " + problem);
  };
  if (static_cast<int>(reading.pads.size()) != layout.num_pads) {
    fail("has " + std::to_string(reading.pads.size()) + " pads, the layout needs " +
         std::to_string(layout.num_pads));
  }
  if (reading.X_HP.size() != reading.pads.size()) {
    fail("has " + std::to_string(reading.X_HP.size()) + " pad poses for " +
         std::to_string(reading.pads.size()) + " pads");
  }
  for (std::size_t k = 0; k < reading.pads.size(); ++k) {
    const auto& pad = reading.pads[k];
    if (pad.rows() != layout.rows || pad.cols() != layout.cols) {
      fail("pad " + std::to_string(k) + " is " + std::to_string(pad.rows()) + " x " +
           std::to_string(pad.cols()) + ", the layout needs " + std::to_string(layout.rows) +
           " x " + std::to_string(layout.cols));
    }
    if (!pad.allFinite()) fail("pad " + std::to_string(k) + " has a non-finite taxel");
    if (!reading.X_HP[k].matrix().allFinite())
      fail("pad pose " + std::to_string(k) + " is not finite");
  }
  if (reading.proprioception.size() != layout.num_proprioception) {
    fail("has " + std::to_string(reading.proprioception.size()) +
         " proprioception values, the layout needs " + std::to_string(layout.num_proprioception));
  }
  if (!reading.proprioception.allFinite()) fail("proprioception is not finite");
}

Eigen::VectorXd ReadingPrediction::ContactLostFeatures() const {
  Eigen::VectorXd x = mean;
  x.head(static_cast<Eigen::Index>(layout.num_pads) * layout.taxels_per_pad()).setZero();
  return x;
}

double ReadingPrediction::ExpectedStability(const StabilityEstimator& classifier,
                                            const Eigen::MatrixXd& z) const {
  if (z.rows() != mean.size()) {
    throw std::invalid_argument("ReadingPrediction::ExpectedStability: draws have " +
                                std::to_string(z.rows()) + " rows, the prediction " +
                                std::to_string(mean.size()));
  }
  double kept = 0.0;
  if (z.cols() == 0) {
    kept = classifier.ProbabilityStable(mean);
  } else if (has_draws()) {
    for (Eigen::Index j = 0; j < draws.cols(); ++j)
      kept += classifier.ProbabilityStable(draws.col(j));
    kept /= static_cast<double>(draws.cols());
  } else {
    const Eigen::MatrixXd x = SampleFeatures(z);
    for (Eigen::Index j = 0; j < x.cols(); ++j) kept += classifier.ProbabilityStable(x.col(j));
    kept /= static_cast<double>(x.cols());
  }
  if (p_contact_lost == 0.0) return kept;
  return (1.0 - p_contact_lost) * kept +
         p_contact_lost * classifier.ProbabilityStable(ContactLostFeatures());
}

TactileReading ReadingPrediction::MeanReading() const {
  TactileReading reading = TactileReading::FromFeatureVector(mean, layout);
  reading.X_HP = X_HP;
  return reading;
}

Eigen::MatrixXd ReadingPrediction::SampleFeatures(const Eigen::MatrixXd& z) const {
  if (z.rows() != mean.size()) {
    throw std::invalid_argument("ReadingPrediction::SampleFeatures: draws have " +
                                std::to_string(z.rows()) + " rows, the prediction " +
                                std::to_string(mean.size()));
  }
  if (has_draws()) {
    Eigen::MatrixXd x(draws.rows(), z.cols());
    for (Eigen::Index j = 0; j < z.cols(); ++j) x.col(j) = draws.col(j % draws.cols());
    return x;
  }
  const Eigen::VectorXd stddev = variance.cwiseSqrt();
  Eigen::MatrixXd x = (z.array().colwise() * stddev.array()).colwise() + mean.array();
  const Eigen::Index num_taxels = layout.num_pads * layout.taxels_per_pad();
  x.topRows(num_taxels) = x.topRows(num_taxels).cwiseMax(0.0).cwiseMin(1.0);
  return x;
}

Eigen::MatrixXd ReadingPrediction::SampleFeatures(int m, Rng& rng) const {
  if (m < 1) {
    throw std::invalid_argument("ReadingPrediction::Sample: m = " + std::to_string(m) +
                                " must be >= 1");
  }
  if (has_draws()) {
    Eigen::MatrixXd x(draws.rows(), m);
    for (int j = 0; j < m; ++j) {
      x.col(j) = draws.col(
          static_cast<Eigen::Index>(rng.UniformInt(static_cast<std::uint64_t>(draws.cols()))));
    }
    return x;
  }
  return SampleFeatures(StandardNormals(static_cast<int>(mean.size()), m, rng));
}

Eigen::MatrixXd ReadingPrediction::StandardNormals(int rows, int cols, Rng& rng) {
  Eigen::MatrixXd z(rows, cols);
  double* data = z.data();
  const Eigen::Index n = z.size();
  for (Eigen::Index i = 0; i < n; i += 2) {
    const double radius = std::sqrt(-2.0 * std::log(1.0 - rng.Uniform()));  // 1 - U in (0, 1]
    const double angle = 2.0 * std::numbers::pi * rng.Uniform();
    data[i] = radius * std::cos(angle);
    if (i + 1 < n) data[i + 1] = radius * std::sin(angle);
  }
  return z;
}

std::vector<TactileReading> ReadingPrediction::Sample(int m, Rng& rng) const {
  const Eigen::MatrixXd x = SampleFeatures(m, rng);
  std::vector<TactileReading> readings;
  readings.reserve(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    readings.push_back(TactileReading::FromFeatureVector(x.col(i), layout));
    readings.back().X_HP = X_HP;
  }
  return readings;
}

}  // namespace grasp
