#include "grasp/adaption/prediction_metrics.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grasp/stats/mean_interval.h"

namespace grasp {

PredictionMetrics EvaluatePrediction(const ReadingPrediction& prediction,
                                     const TactileReading& truth,
                                     const StabilityEstimator& classifier, int m, Rng& rng) {
  const TactileLayout& layout = prediction.layout;
  CheckReadingLayout(truth, layout, "EvaluatePrediction: true reading");
  if (classifier.feature_dim() != layout.feature_dim()) {
    throw std::invalid_argument("EvaluatePrediction: the classifier expects " +
                                std::to_string(classifier.feature_dim()) + " features, not " +
                                std::to_string(layout.feature_dim()));
  }
  const Eigen::VectorXd x = truth.ToFeatureVector();
  const Eigen::VectorXd error = prediction.mean - x;
  PredictionMetrics metrics;
  const Eigen::Index per_pad = layout.taxels_per_pad();
  for (int k = 0; k < layout.num_pads; ++k) {
    metrics.rmse_per_pad.push_back(std::sqrt(error.segment(k * per_pad, per_pad).squaredNorm() /
                                             static_cast<double>(per_pad)));
  }
  const Eigen::Index num_taxels = layout.num_pads * per_pad;
  metrics.rmse_taxels =
      std::sqrt(error.head(num_taxels).squaredNorm() / static_cast<double>(num_taxels));
  const Eigen::ArrayXd v = prediction.variance.array();
  metrics.log_likelihood =
      -0.5 * ((2.0 * std::numbers::pi * v).log() + error.array().square() / v).sum();
  metrics.log_likelihood_per_feature = metrics.log_likelihood / static_cast<double>(x.size());
  if (m < 0) throw std::invalid_argument("EvaluatePrediction: m = " + std::to_string(m) + " < 0");
  metrics.p_at_mean = prediction.ExpectedStability(classifier, Eigen::MatrixXd(x.size(), 0));
  metrics.p_predicted = prediction.ExpectedStability(
      classifier, ReadingPrediction::StandardNormals(static_cast<int>(x.size()), m, rng));
  metrics.p_truth = classifier.ProbabilityStable(x);
  return metrics;
}

PredictionSummary EvaluatePredictor(const ReadingPredictor& predictor,
                                    const std::vector<Transition>& data,
                                    const StabilityEstimator& classifier, int m,
                                    std::uint64_t seed) {
  if (data.empty()) throw std::invalid_argument("EvaluatePredictor: no transitions");
  PredictionSummary s;
  s.predictor = predictor.name();
  std::vector<double> b1, at_mean, b2;
  for (std::size_t i = 0; i < data.size(); ++i) {
    Rng rng(DeriveSeed(seed, "metrics", i));
    const PredictionMetrics metrics = EvaluatePrediction(
        predictor.Predict(data[i].before, data[i].action), data[i].after, classifier, m, rng);
    s.mean_rmse_taxels += metrics.rmse_taxels;
    s.mean_log_likelihood_per_feature += metrics.log_likelihood_per_feature;
    s.mean_p_predicted += metrics.p_predicted;
    s.mean_p_truth += metrics.p_truth;
    s.mean_p_error += metrics.p_predicted - metrics.p_truth;
    s.mean_abs_p_error += std::abs(metrics.p_predicted - metrics.p_truth);
    s.mean_abs_p_at_mean_error += std::abs(metrics.p_at_mean - metrics.p_truth);
    b1.push_back(metrics.p_predicted);
    at_mean.push_back(metrics.p_at_mean);
    b2.push_back(metrics.p_truth);
  }
  s.count = static_cast<int>(data.size());
  const double n = static_cast<double>(data.size());
  s.mean_rmse_taxels /= n;
  s.mean_log_likelihood_per_feature /= n;
  s.mean_p_predicted /= n;
  s.mean_p_truth /= n;
  s.mean_p_error /= n;
  s.mean_abs_p_error /= n;
  s.mean_abs_p_at_mean_error /= n;
  s.corr_p_predicted_truth = stats::PearsonCorrelation(b1, b2);
  s.corr_p_at_mean_truth = stats::PearsonCorrelation(at_mean, b2);
  return s;
}

void to_json(nlohmann::json& j, const PredictionMetrics& m) {
  j = {{"rmse_per_pad", m.rmse_per_pad},
       {"rmse_taxels", m.rmse_taxels},
       {"log_likelihood", m.log_likelihood},
       {"log_likelihood_per_feature", m.log_likelihood_per_feature},
       {"p_predicted", m.p_predicted},
       {"p_at_mean", m.p_at_mean},
       {"p_truth", m.p_truth}};
}

void to_json(nlohmann::json& j, const PredictionSummary& s) {
  j = {{"predictor", s.predictor},
       {"count", s.count},
       {"mean_rmse_taxels", s.mean_rmse_taxels},
       {"mean_log_likelihood_per_feature", s.mean_log_likelihood_per_feature},
       {"mean_p_predicted", s.mean_p_predicted},
       {"mean_p_truth", s.mean_p_truth},
       {"mean_p_error", s.mean_p_error},
       {"mean_abs_p_error", s.mean_abs_p_error},
       {"mean_abs_p_at_mean_error", s.mean_abs_p_at_mean_error},
       {"corr_p_predicted_truth", s.corr_p_predicted_truth},
       {"corr_p_at_mean_truth", s.corr_p_at_mean_truth}};
}

}  // namespace grasp
