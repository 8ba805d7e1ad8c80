#include "grasp/adaption/prediction_metrics.h"

#include <cmath>
#include <iostream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "grasp/adaption/naive_predictor.h"
#include "grasp/adaption/tactile_predictor.h"
#include "synthetic_world.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

// p = sigmoid(sum of x): cheap and smooth, enough to check the bookkeeping.
class SumClassifier final : public StabilityEstimator {
 public:
  explicit SumClassifier(int dim) : dim_(dim) {}
  double ProbabilityStable(const Eigen::VectorXd& x) const override {
    return 1.0 / (1.0 + std::exp(-(x.sum() - 1.0)));
  }
  int feature_dim() const override { return dim_; }

 private:
  int dim_;
};

TactileLayout TinyLayout() {
  TactileLayout l;
  l.rows = 2;
  l.cols = 2;
  l.num_proprioception = 1;
  return l;
}

TEST(PredictionMetrics, MatchesTheClosedFormOnASmallCase) {
  const TactileLayout layout = TinyLayout();
  ReadingPrediction prediction;
  prediction.layout = layout;
  prediction.mean = Eigen::VectorXd::Constant(layout.feature_dim(), 0.5);
  prediction.variance = Eigen::VectorXd::Constant(layout.feature_dim(), 0.25);
  prediction.X_HP.assign(2, Eigen::Isometry3d::Identity());
  TactileReading truth = TactileReading::Zero(layout);
  truth.pads[0].setConstant(1.0);  // error 0.5 on pad 0, 0.5 on pad 1 (truth 0)
  truth.proprioception[0] = 0.5;   // no error
  const SumClassifier classifier(layout.feature_dim());
  Rng rng(1);
  const PredictionMetrics m = EvaluatePrediction(prediction, truth, classifier, 10, rng);
  constexpr double kRoundOff = 1e-12;
  ASSERT_EQ(m.rmse_per_pad.size(), 2u);
  EXPECT_NEAR(m.rmse_per_pad[0], 0.5, kRoundOff);
  EXPECT_NEAR(m.rmse_per_pad[1], 0.5, kRoundOff);
  EXPECT_NEAR(m.rmse_taxels, 0.5, kRoundOff);
  // Per feature: -0.5 (log(2 pi 0.25) + e^2 / 0.25); e^2 / 0.25 = 1 for the 8 taxels, 0 else.
  const double expected = -0.5 * (9 * std::log(2 * std::numbers::pi * 0.25) + 8.0);
  EXPECT_NEAR(m.log_likelihood, expected, kRoundOff);
  EXPECT_NEAR(m.log_likelihood_per_feature, expected / 9, kRoundOff);
  EXPECT_DOUBLE_EQ(m.p_truth, classifier.ProbabilityStable(truth.ToFeatureVector()));
  EXPECT_GT(m.p_predicted, 0.0);
  EXPECT_LT(m.p_predicted, 1.0);
  EXPECT_DOUBLE_EQ(m.p_at_mean, classifier.ProbabilityStable(prediction.mean));
  // m = 0: no draws, b1 is the estimate at the predicted mean.
  const PredictionMetrics at_mean = EvaluatePrediction(prediction, truth, classifier, 0, rng);
  EXPECT_EQ(at_mean.p_predicted, at_mean.p_at_mean);
  EXPECT_THROW(EvaluatePrediction(prediction, truth, classifier, -1, rng), std::invalid_argument);
}

TEST(PredictionMetrics, ShiftPredictorBeatsNaiveInTheBlobWorld) {
  const ActionSet actions;
  const auto train = testing::BlobTransitions(actions, 150, 7);
  const auto test = testing::BlobTransitions(actions, 200, 99);
  const TactilePredictor shift = TactilePredictor::Train(testing::WorldLayout(), train);
  const NaivePredictor naive = NaivePredictor::Train(testing::WorldLayout(), train);
  const testing::CentredContactClassifier classifier;
  const PredictionSummary s = EvaluatePredictor(shift, test, classifier, 50, 1);
  const PredictionSummary n = EvaluatePredictor(naive, test, classifier, 50, 1);
  // The figures of docs/prediction.md's table.
  std::cout << nlohmann::json(s).dump() << "\n" << nlohmann::json(n).dump() << "\n";
  EXPECT_EQ(s.predictor, "shift");
  EXPECT_EQ(n.predictor, "naive");
  EXPECT_EQ(s.count, 200);
  EXPECT_DOUBLE_EQ(s.mean_p_truth, n.mean_p_truth);  // the same truths
  // The world is exactly a moving blob: the shift model's error is noise-level (0.01-0.02),
  // the naive one's is the blob's displacement (0.2); margins of 2x are far from both.
  EXPECT_LT(2.0 * s.mean_rmse_taxels, n.mean_rmse_taxels);
  EXPECT_GT(s.mean_log_likelihood_per_feature, n.mean_log_likelihood_per_feature + 1.0);
  EXPECT_LT(2.0 * s.mean_abs_p_error, n.mean_abs_p_error);
  // Ranking: the shift model's estimates follow the truths' (the naive one's cannot: it
  // predicts the same reading for every action).
  EXPECT_GT(s.corr_p_predicted_truth, 0.9);  // measured 0.98
  EXPECT_GT(s.corr_p_at_mean_truth, 0.9);    // measured 0.997
  EXPECT_GT(s.corr_p_at_mean_truth, n.corr_p_at_mean_truth);
}

TEST(PredictionMetrics, BadInputIsReported) {
  const TactileLayout layout = TinyLayout();
  ReadingPrediction prediction;
  prediction.layout = layout;
  prediction.mean = Eigen::VectorXd::Zero(layout.feature_dim());
  prediction.variance = Eigen::VectorXd::Ones(layout.feature_dim());
  prediction.X_HP.assign(2, Eigen::Isometry3d::Identity());
  Rng rng(1);
  const SumClassifier wrong_dim(3);
  GRASP_EXPECT_THROW_MESSAGE(
      EvaluatePrediction(prediction, TactileReading::Zero(layout), wrong_dim, 5, rng),
      std::invalid_argument, "expects 3 features");
  TactileReading truth = TactileReading::Zero(layout);
  truth.proprioception.resize(0);
  GRASP_EXPECT_THROW_MESSAGE(EvaluatePrediction(prediction, truth, SumClassifier(9), 5, rng),
                             std::invalid_argument, "true reading: has 0 proprioception values");
  const NaivePredictor naive =
      NaivePredictor::Train(testing::WorldLayout(), testing::BlobTransitions(ActionSet(), 5, 1));
  GRASP_EXPECT_THROW_MESSAGE(
      EvaluatePredictor(naive, {}, testing::CentredContactClassifier(), 5, 1),
      std::invalid_argument, "no transitions");
}

}  // namespace
}  // namespace grasp
