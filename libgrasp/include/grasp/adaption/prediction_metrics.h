#pragma once
/// @file
/// Evaluation of a predicted reading against the true one, which the simulator knows (the
/// paper could only compare classifier outputs, b1 vs b2). For the shift predictor and the naive
/// baseline alike.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "grasp/adaption/reading_predictor.h"
#include "grasp/common/random.h"
#include "grasp/stability/stability_estimator.h"

namespace grasp {

/// How well one prediction matched the truth.
struct PredictionMetrics {
  std::vector<double> rmse_per_pad;  ///< sqrt(mean over a pad's taxels of (mean - truth)^2)
  double rmse_taxels = 0.0;          ///< the same over all taxels of all pads
  /// log N(x_true; mean, diag(variance)) summed over all features (nats). The Gaussian ignores
  /// the clamping of taxels to [0, 1]; it is a density, so it can be positive.
  double log_likelihood = 0.0;
  double log_likelihood_per_feature = 0.0;  ///< log_likelihood / feature_dim
  double p_predicted = 0.0;  ///< b1: mean classifier probability over m samples (eq. 4), or
                             ///< p_at_mean when m = 0
  double p_at_mean = 0.0;    ///< the same scoring the predicted mean instead of draws (m = 0)
  double p_truth = 0.0;      ///< b2: classifier probability on the true reading
};

/// Metrics of `prediction` against `truth`. Throws std::invalid_argument if `truth` does not
/// have the prediction's layout or the classifier's dimension differs, or if m < 0.
PredictionMetrics EvaluatePrediction(const ReadingPrediction& prediction,
                                     const TactileReading& truth,
                                     const StabilityEstimator& classifier, int m, Rng& rng);

/// Means of the metrics over a set of transitions, for one predictor.
struct PredictionSummary {
  std::string predictor;  ///< ReadingPredictor::name()
  int count = 0;          ///< number of transitions
  double mean_rmse_taxels = 0.0;
  double mean_log_likelihood_per_feature = 0.0;
  double mean_p_predicted = 0.0;          ///< mean b1
  double mean_p_truth = 0.0;              ///< mean b2
  double mean_p_error = 0.0;              ///< mean b1 - b2 (> 0: the estimate is optimistic)
  double mean_abs_p_error = 0.0;          ///< mean |b1 - b2|
  double mean_abs_p_at_mean_error = 0.0;  ///< mean |p_at_mean - b2|
  /// Pearson correlation over the transitions of b1 with b2, and of p_at_mean with b2: whether
  /// the estimate of an action ranks actions as their true readings would (0 when either has no
  /// spread, e.g. a single transition).
  double corr_p_predicted_truth = 0.0;
  double corr_p_at_mean_truth = 0.0;
};

/// Evaluates `predictor` on every transition (prediction from `before` and `action`, truth
/// `after`), m samples each; transition i draws from Rng(DeriveSeed(seed, "metrics", i)), so
/// two predictors evaluated with the same seed see the same draws.
/// Throws std::invalid_argument if `data` is empty or a transition has the wrong layout.
PredictionSummary EvaluatePredictor(const ReadingPredictor& predictor,
                                    const std::vector<Transition>& data,
                                    const StabilityEstimator& classifier, int m,
                                    std::uint64_t seed);

void to_json(nlohmann::json& j, const PredictionMetrics& metrics);
void to_json(nlohmann::json& j, const PredictionSummary& summary);

}  // namespace grasp
