#pragma once
/// @file
/// What the adapter needs of a stability classifier: p(stable | x) for a feature vector x
/// (TactileReading::ToFeatureVector()). Implementations are immutable and thread-safe.

#include <Eigen/Core>

namespace grasp {

/// p_rho(y = stable | x) of one prototype rho (paper eq. 1).
class StabilityEstimator {
 public:
  virtual ~StabilityEstimator() = default;
  /// Probability in [0, 1] that the grasp that produced reading x holds the lift test.
  /// Throws std::invalid_argument if x has the wrong size.
  virtual double ProbabilityStable(const Eigen::VectorXd& x) const = 0;
  /// Expected length of x.
  virtual int feature_dim() const = 0;
};

}  // namespace grasp
