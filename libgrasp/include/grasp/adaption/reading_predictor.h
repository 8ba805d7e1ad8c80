#pragma once
/// @file
/// The predictive distribution f(x_{n+1}) = g(x_n, alpha) of the paper's eq. 3 and the interface
/// the adapter uses to obtain it. Implementations: TactilePredictor (the shift model of
/// docs/prediction.md), ResidualPredictor (the shift plus the residuals of the nearest training
/// transitions) and NaivePredictor (the next reading equals the current one).

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/adaption/action_set.h"
#include "grasp/common/random.h"
#include "grasp/stability/stability_estimator.h"
#include "grasp/tactile/tactile_reading.h"

namespace grasp {

/// One piece of experience: a reading, the action executed from it, and the reading the
/// executed action produced (collected on training objects).
struct Transition {
  TactileReading before;
  Action action;
  TactileReading after;
};

/// The distribution of the next feature vector x (TactileReading::ToFeatureVector order: pad 0
/// row-major, pad 1, ..., proprioception): with probability p_contact_lost the action loses
/// contact (the object slides or rolls away, which a model of a still object cannot represent)
/// and x is ContactLostFeatures(); otherwise x follows a diagonal Gaussian (mean, variance) or,
/// when `draws` has columns, the empirical distribution of those draws (each equally likely;
/// mean and variance are then the draws' moments, variance floored).
struct ReadingPrediction {
  TactileLayout layout;                 ///< shape of the predicted reading
  Eigen::VectorXd mean;                 ///< E[x_{n+1}] if contact is kept, taxels in [0, 1]
  Eigen::VectorXd variance;             ///< Var[x_{n+1}] per feature if contact is kept, > 0
  std::vector<Eigen::Isometry3d> X_HP;  ///< pad poses of the prediction (those of x_n)
  double p_contact_lost = 0.0;          ///< probability that no pad is in contact afterwards
  /// Explicit draws of x if contact is kept (feature_dim x k, taxels in [0, 1]); empty (0
  /// columns) for a Gaussian prediction.
  Eigen::MatrixXd draws;

  /// True when the prediction is the empirical distribution of `draws`.
  bool has_draws() const { return draws.cols() > 0; }

  /// x when contact is lost: every taxel 0, proprioception as in `mean`.
  Eigen::VectorXd ContactLostFeatures() const;
  /// Eq. 4, p(stable | alpha): the classifier averaged over the Gaussian draws for standard
  /// normals z (feature_dim x m, e.g. from StandardNormals; m = 0 scores `mean` itself), mixed
  /// with the contact-lost reading: (1 - p_contact_lost) avg_j p(x_j) + p_contact_lost p(x_lost).
  /// With explicit draws, avg_j runs over all of them (the exact expectation of the empirical
  /// distribution; z is then only checked, and m = 0 still scores `mean`). Throws
  /// std::invalid_argument if z.rows() != feature_dim.
  double ExpectedStability(const StabilityEstimator& classifier, const Eigen::MatrixXd& z) const;

  /// The mean as a reading (pad poses X_HP).
  TactileReading MeanReading() const;
  /// m draws of x as the columns of a feature_dim x m matrix; taxels clamped to [0, 1],
  /// proprioception unclamped. With explicit draws, column j is draws.col(i_j) with i_j uniform
  /// from `rng`. Throws std::invalid_argument if m < 1.
  Eigen::MatrixXd SampleFeatures(int m, Rng& rng) const;
  /// The same draws as SampleFeatures(m, rng), as readings with pad poses X_HP.
  std::vector<TactileReading> Sample(int m, Rng& rng) const;
  /// The draws for given standard normals z (feature_dim x m, e.g. from StandardNormals): lets
  /// callers share draws between predictions (common random numbers). With explicit draws,
  /// column j is draws.col(j mod k).
  /// Throws std::invalid_argument if z.rows() != feature_dim.
  Eigen::MatrixXd SampleFeatures(const Eigen::MatrixXd& z) const;
  /// A rows x cols matrix of independent standard normals from `rng` (Box-Muller using both
  /// values of each pair, filled column by column).
  static Eigen::MatrixXd StandardNormals(int rows, int cols, Rng& rng);
};

/// g(x_n, alpha): the distribution of the next reading. Implementations are immutable after
/// training and safe to share across threads.
class ReadingPredictor {
 public:
  virtual ~ReadingPredictor() = default;
  /// Predicts the reading after executing `action` from `current`.
  /// Throws std::invalid_argument if `current` does not have layout().
  virtual ReadingPrediction Predict(const TactileReading& current, const Action& action) const = 0;
  /// The layout of the readings this predictor was trained on.
  virtual const TactileLayout& layout() const = 0;
  /// Short name for reports: "shift", "naive" or "residual".
  virtual std::string name() const = 0;
};

/// Throws std::invalid_argument unless `reading` has `layout` (pads, rows, cols,
/// proprioception, one pad pose per pad) and finite values. `what` names the reading in the
/// message, e.g. "transition 3: after".
void CheckReadingLayout(const TactileReading& reading, const TactileLayout& layout,
                        const std::string& what);

}  // namespace grasp
