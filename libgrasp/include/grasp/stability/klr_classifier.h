#pragma once
/// @file
/// Kernel logistic regression (KLR): the stability classifier p_rho(stable | x) of one prototype
/// (paper section III-B, eq. 1).
///
/// Model. Features are standardised with the training mean and standard deviation,
/// s(x)_k = (x_k - mean_k) / std_k; a feature that is constant in the training data
/// (std_k <= 1e-12 max(1, |mean_k|)) carries no information and is ignored (its scale is 0). With m
/// import points z_1..z_m (standardised training examples) the logit is
///
///     f(x) = b + sum_j alpha_j k(s(x), z_j),   k(u, v) = exp(-|u - v|^2 / (2 sigma^2)),
///     p(stable | x) = 1 / (1 + exp(-f(x))),
///
/// with sigma = kernel_width * scale. The scale follows KlrFitOptions::width_rule: sqrt(d_active)
/// (d_active: the non-constant features), so that kernel_width is independent of the feature
/// dimension; or the median heuristic, the median distance between the standardised training
/// examples and the import points (self-pairs left out), so that kernel_width is a multiple of
/// the data's typical distance.
///
/// Training minimises the penalised mean negative log-likelihood over the n training examples
///
///     J(b, alpha) = (1/n) sum_i [log(1 + exp(f_i)) - y_i f_i] + (lambda / 2) alpha^T K_mm alpha
///
/// (the bias b is not penalised) by Newton's method (IRLS) with step halving. Convergence rule:
/// stop after the iteration whose Newton decrement (the predicted decrease of J) was at most
/// `tolerance * J`, i.e. when the relative change of the objective falls below `tolerance`; or
/// after `max_iterations` (then `converged` is false in the report).
///
/// Exact vs approximate. With n <= max_import_points every training example is an import point
/// (m = n: exact KLR). Above it, m = max_import_points import points are drawn (seeded,
/// class-stratified) and the n x m subset-of-regressors problem is solved instead: the cost of a
/// Newton step falls from O(n^3) to O(n m^2). The accuracy cost is measured in
/// tests/grasp/stability/klr_classifier_test.cc and tests/benchmarks/klr_benchmark.cc.
///
/// Degenerate data. With a single class in the training data (including n = 1) the model is the
/// constant p = (n_stable + 1) / (n + 2) (Laplace's rule of succession: never exactly 0 or 1).
///
/// Hyper-parameters (kernel_width, lambda) are chosen by k-fold cross-validation over a grid,
/// minimising the held-out mean log loss (Train()). The folds are stratified by class, or, when
/// every example names its group (the object it was grasped on), whole groups: then no fold
/// scores an example whose object was also trained on, as on a novel test object. A trained
/// classifier is immutable; ProbabilityStable is const, allocation-local and safe to call from many
/// threads.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "grasp/stability/stability_estimator.h"

namespace grasp {

/// The two hyper-parameters of KLR.
struct KlrHyperParameters {
  double kernel_width = 1.0;     ///< sigma / sqrt(d_active); > 0
  double regularization = 1e-3;  ///< lambda of the L2 penalty (per example, see J); > 0
};

/// What kernel_width multiplies (see the file comment).
enum class KernelWidthRule { kPerDimension, kMedianDistance };

/// How one fit is done (hyper-parameters fixed).
struct KlrFitOptions {
  KlrHyperParameters hyper;  ///< the hyper-parameters of this fit
  KernelWidthRule width_rule = KernelWidthRule::kPerDimension;  ///< sigma = kernel_width * scale
  int max_import_points = 300;                                  ///< m >= 2; n <= m means exact KLR
  int max_iterations = 50;                                      ///< Newton iterations at most
  double tolerance = 1e-10;  ///< relative change of J at which Newton stops
  std::uint64_t seed = 1;    ///< seeds the import-point subset (m < n) and the CV folds
};

/// Training with cross-validated hyper-parameters.
struct KlrTrainingSettings {
  std::vector<double> kernel_widths = {0.25, 0.5, 1.0, 2.0};       ///< grid of kernel_width
  std::vector<double> regularizations = {1e-4, 1e-3, 1e-2, 1e-1};  ///< grid of lambda
  int folds = 5;  ///< k of k-fold CV; reduced to the smaller class's count when that is less
  /// Everything else of the fit; `fit.hyper` is used when CV is impossible (fewer than two
  /// examples of either class).
  KlrFitOptions fit;
  /// Threads of the cross-validation, one (kernel width, fold) at a time each (0: all cores). The
  /// classifier is the same bytes whatever the number; it is not part of the model's record.
  int num_threads = 1;
};

/// One grid point of the cross-validation.
struct KlrCrossValidationEntry {
  KlrHyperParameters hyper;
  double mean_log_loss = 0.0;  ///< held-out mean log loss over all n examples [nats]
};

/// What happened in training (saved with the model for the record).
struct KlrTrainingReport {
  int num_examples = 0;        ///< n
  int num_stable = 0;          ///< examples labelled stable
  int num_import_points = 0;   ///< m (0 for a constant model)
  int iterations = 0;          ///< Newton iterations of the final fit
  bool converged = true;       ///< the convergence rule was met within max_iterations
  int folds_used = 0;          ///< 0 when no cross-validation was run
  bool grouped_folds = false;  ///< the folds held out whole groups (objects)
  double kernel_scale = 1.0;   ///< sigma / kernel_width (sqrt(d_active) or the median distance)
  std::vector<KlrCrossValidationEntry> cross_validation;  ///< in grid order (widths outer)
};

/// Kernel logistic regression classifier (see the file comment for the maths).
class KlrClassifier final : public StabilityEstimator {
 public:
  /// Fits with fixed hyper-parameters. `X` holds one example per row (n x d), `stable` the labels.
  /// Throws std::invalid_argument on empty data, mismatched sizes, non-finite features or
  /// non-positive options (the message names the field).
  static KlrClassifier Fit(const Eigen::MatrixXd& X, const std::vector<bool>& stable,
                           const KlrFitOptions& options);

  /// Chooses (kernel_width, lambda) on the grid by k-fold CV (held-out log loss, first minimum in
  /// grid order wins ties), then fits on all data. `groups` (empty, or one id per example) makes
  /// the folds hold out whole groups: k = min(folds, number of groups), the groups shuffled
  /// (seeded) and dealt round-robin; with fewer than two groups the folds are stratified. Same
  /// errors as Fit, plus empty grids and a `groups` of the wrong size.
  static KlrClassifier Train(const Eigen::MatrixXd& X, const std::vector<bool>& stable,
                             const KlrTrainingSettings& settings,
                             const std::vector<int>& groups = {});

  /// p(stable | x) in [0, 1]. Throws std::invalid_argument if x.size() != feature_dim() or x has a
  /// non-finite entry.
  double ProbabilityStable(const Eigen::VectorXd& x) const override;
  /// The logit f(x) (same checks as ProbabilityStable).
  double Logit(const Eigen::VectorXd& x) const;
  int feature_dim() const override { return static_cast<int>(mean_.size()); }

  /// True for the single-class constant model.
  bool is_constant() const { return constant_; }
  /// The hyper-parameters used (the fallback ones for a constant model).
  const KlrHyperParameters& hyper_parameters() const { return hyper_; }
  /// sigma in standardised units.
  double kernel_sigma() const { return sigma_; }
  double bias() const { return bias_; }
  /// Coefficients alpha, one per import point.
  const Eigen::VectorXd& alpha() const { return alpha_; }
  /// Standardised import points, one per row (m x d).
  const Eigen::MatrixXd& import_points() const { return import_points_; }
  const Eigen::VectorXd& feature_mean() const { return mean_; }
  /// 1 / std per feature, 0 for an ignored (constant) feature.
  const Eigen::VectorXd& feature_inverse_scale() const { return inv_scale_; }
  const KlrTrainingReport& training_report() const { return report_; }

  /// JSON form; exact (doubles are written in shortest round-trip form).
  nlohmann::json ToJson() const;
  /// Inverse of ToJson. Throws InputError naming `where` (e.g. "model.json: prototypes[2]") and
  /// the bad field when a field is missing, has the wrong type or size, or is not finite.
  static KlrClassifier FromJson(const nlohmann::json& j, const std::string& where);

 private:
  KlrClassifier() = default;
  Eigen::VectorXd Standardize(const Eigen::VectorXd& x) const;
  void CheckInput(const Eigen::VectorXd& x, const char* where) const;
  void FinishLoading();

  bool constant_ = false;
  double constant_probability_ = 0.5;
  KlrHyperParameters hyper_;
  double sigma_ = 1.0;
  double bias_ = 0.0;
  Eigen::VectorXd mean_;
  Eigen::VectorXd inv_scale_;
  Eigen::MatrixXd import_points_;
  Eigen::VectorXd import_sq_norms_;  // derived: |z_j|^2, recomputed on load
  Eigen::VectorXd alpha_;
  KlrTrainingReport report_;

  friend class KlrTrainer;
};

}  // namespace grasp
