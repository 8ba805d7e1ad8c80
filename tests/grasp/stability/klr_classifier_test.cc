#include "grasp/stability/klr_classifier.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "test_utilities/klr_synthetic.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using testing::CircleData;
using testing::LabelledData;
using testing::Row;

double HeldOutAccuracy(const KlrClassifier& c, const LabelledData& test) {
  int correct = 0;
  for (Eigen::Index i = 0; i < test.X.rows(); ++i) {
    correct +=
        (c.ProbabilityStable(Row(test.X, i)) >= 0.5) == test.stable[static_cast<std::size_t>(i)];
  }
  return static_cast<double>(correct) / static_cast<double>(test.X.rows());
}

// Circle data in 6 groups (for grouped folds).
struct GroupedDataForThreads {
  Eigen::MatrixXd X;
  std::vector<bool> stable;
  std::vector<int> groups;
};
GroupedDataForThreads GroupedCircle() {
  const LabelledData d = CircleData(90, 33);
  GroupedDataForThreads g{d.X, d.stable, {}};
  for (Eigen::Index i = 0; i < d.X.rows(); ++i) g.groups.push_back(static_cast<int>(i % 6));
  return g;
}

KlrTrainingSettings SmallGrid() {
  KlrTrainingSettings s;
  s.kernel_widths = {0.1, 0.3, 1.0};  // 3 x 2 grid keeps the test fast
  s.regularizations = {1e-4, 1e-2};
  s.folds = 3;
  return s;
}

TEST(KlrClassifier, LearnsCircleBoundary) {
  const LabelledData train = CircleData(200, 11), test = CircleData(2000, 12);
  const KlrClassifier c = KlrClassifier::Train(train.X, train.stable, SmallGrid());
  EXPECT_FALSE(c.is_constant());
  EXPECT_EQ(c.training_report().num_import_points, 200);  // exact: n <= max_import_points
  const double accuracy = HeldOutAccuracy(c, test);
  std::printf("circle: held-out accuracy %.4f (kernel_width %g, lambda %g)\n", accuracy,
              c.hyper_parameters().kernel_width, c.hyper_parameters().regularization);
  EXPECT_GE(accuracy, 0.95);  // the bar
}

// The reference: standardise by hand, build the RBF kernel with explicit loops, and minimise J
// (see klr_classifier.h) by undamped Newton on theta = [b, alpha] with gradient and Hessian written
// out element by element and solved by full-pivot LU, for a fixed 60 iterations.
struct Reference {
  double bias;
  Eigen::VectorXd alpha;
};

Reference ReferenceIrls(const Eigen::MatrixXd& X, const std::vector<bool>& stable, double width,
                        double lambda) {
  const int n = static_cast<int>(X.rows()), d = static_cast<int>(X.cols());
  Eigen::MatrixXd Z(n, d);
  for (int k = 0; k < d; ++k) {
    double mean = 0, var = 0;
    for (int i = 0; i < n; ++i) mean += X(i, k) / n;
    for (int i = 0; i < n; ++i) var += (X(i, k) - mean) * (X(i, k) - mean) / n;
    for (int i = 0; i < n; ++i) Z(i, k) = (X(i, k) - mean) / std::sqrt(var);
  }
  const double sigma = width * std::sqrt(static_cast<double>(d));
  Eigen::MatrixXd K(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      K(i, j) = std::exp(-(Z.row(i) - Z.row(j)).squaredNorm() / (2 * sigma * sigma));
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(n + 1);
  for (int it = 0; it < 60; ++it) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n + 1);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n + 1, n + 1);
    for (int i = 0; i < n; ++i) {
      double f = theta[0];
      for (int j = 0; j < n; ++j) f += K(i, j) * theta[j + 1];
      const double p = 1 / (1 + std::exp(-f)), y = stable[static_cast<std::size_t>(i)] ? 1 : 0;
      Eigen::VectorXd phi(n + 1);
      phi[0] = 1;
      phi.tail(n) = K.row(i).transpose();
      g += (p - y) / n * phi;
      H += p * (1 - p) / n * phi * phi.transpose();
    }
    g.tail(n) += lambda * K * theta.tail(n);
    H.bottomRightCorner(n, n) += lambda * K;
    theta -= H.fullPivLu().solve(g);
  }
  return {theta[0], theta.tail(n)};
}

TEST(KlrClassifier, MatchesReferenceIrlsOnTinyProblem) {
  Eigen::MatrixXd X(8, 2);
  X << 0.0, 0.1, 0.3, 0.9, 0.5, 0.4, 0.9, 0.2, 0.2, 0.7, 0.8, 0.8, 0.6, 0.1, 0.1, 0.5;
  const std::vector<bool> stable = {true, false, true, false, true, false, false, true};
  KlrFitOptions o;
  o.hyper = {0.8, 0.05};
  o.tolerance = 1e-14;
  const KlrClassifier c = KlrClassifier::Fit(X, stable, o);
  const Reference ref = ReferenceIrls(X, stable, 0.8, 0.05);
  constexpr double kCoefficientTolerance = 1e-6;  // the bar; Newton reaches ~1e-12 here
  EXPECT_NEAR(c.bias(), ref.bias, kCoefficientTolerance);
  GRASP_EXPECT_MATRIX_NEAR(c.alpha(), ref.alpha, kCoefficientTolerance);
  EXPECT_TRUE(c.training_report().converged);
}

TEST(KlrClassifier, ImportPointApproximationCostsLittleAccuracy) {
  const LabelledData train = CircleData(250, 21), test = CircleData(2000, 22);
  KlrFitOptions exact;
  exact.hyper = {0.3, 1e-3};
  exact.max_import_points = 250;
  KlrFitOptions approx = exact;
  approx.max_import_points = 40;
  const KlrClassifier e = KlrClassifier::Fit(train.X, train.stable, exact);
  const KlrClassifier a = KlrClassifier::Fit(train.X, train.stable, approx);
  EXPECT_EQ(a.training_report().num_import_points, 40);
  double max_dp = 0;
  for (Eigen::Index i = 0; i < test.X.rows(); ++i) {
    max_dp = std::max(max_dp, std::abs(e.ProbabilityStable(Row(test.X, i)) -
                                       a.ProbabilityStable(Row(test.X, i))));
  }
  const double acc_e = HeldOutAccuracy(e, test), acc_a = HeldOutAccuracy(a, test);
  std::printf("approximation: exact m=250 accuracy %.4f, m=40 accuracy %.4f, max |dp| %.4f\n",
              acc_e, acc_a, max_dp);
  constexpr double kAllowedAccuracyLoss = 0.02;  // 6x fewer import points on a smooth boundary
  EXPECT_GE(acc_a, acc_e - kAllowedAccuracyLoss);
}

TEST(KlrClassifier, CrossValidationRejectsAbsurdHyperParameters) {
  const LabelledData train = CircleData(150, 31);
  KlrTrainingSettings s;
  s.kernel_widths = {0.005, 0.3, 50.0};  // one spike per point / sensible / near-linear
  s.regularizations = {1e-3, 100.0};     // sensible / crushes every coefficient
  s.folds = 3;
  const KlrClassifier c = KlrClassifier::Train(train.X, train.stable, s);
  EXPECT_EQ(c.hyper_parameters().kernel_width, 0.3);
  EXPECT_EQ(c.hyper_parameters().regularization, 1e-3);
  EXPECT_EQ(c.training_report().folds_used, 3);
  EXPECT_EQ(c.training_report().cross_validation.size(), 6u);
}

TEST(KlrClassifier, RejectsWrongFeatureDim) {
  const LabelledData train = CircleData(30, 41);
  const KlrClassifier c = KlrClassifier::Fit(train.X, train.stable, KlrFitOptions{});
  GRASP_EXPECT_THROW_MESSAGE(c.ProbabilityStable(Eigen::VectorXd::Zero(3)), std::invalid_argument,
                             "feature vector has size 3, expected 2");
  Eigen::VectorXd bad(2);
  bad << 0.0, std::nan("");
  GRASP_EXPECT_THROW_MESSAGE(c.ProbabilityStable(bad), std::invalid_argument, "non-finite");
}

TEST(KlrClassifier, RejectsBadTrainingInput) {
  const LabelledData d = CircleData(10, 42);
  KlrFitOptions o;
  o.hyper.kernel_width = 0.0;
  GRASP_EXPECT_THROW_MESSAGE(KlrClassifier::Fit(d.X, d.stable, o), std::invalid_argument,
                             "hyper.kernel_width");
  GRASP_EXPECT_THROW_MESSAGE(KlrClassifier::Fit(d.X, std::vector<bool>(3), KlrFitOptions{}),
                             std::invalid_argument, "10 rows but stable has 3");
  KlrTrainingSettings s;
  s.regularizations.clear();
  GRASP_EXPECT_THROW_MESSAGE(KlrClassifier::Train(d.X, d.stable, s), std::invalid_argument, "grid");
}

TEST(KlrClassifier, ImportPointsKeepBothClassesOfImbalancedData) {
  LabelledData d = CircleData(100, 43, 0.15);  // only a few stable points near the origin
  KlrFitOptions o;
  o.max_import_points = 10;
  const KlrClassifier c = KlrClassifier::Fit(d.X, d.stable, o);
  EXPECT_EQ(c.training_report().num_import_points, 10);
  EXPECT_GT(c.ProbabilityStable(Eigen::Vector2d(0, 0)),
            c.ProbabilityStable(Eigen::Vector2d(0.9, 0.9)));
  o.max_import_points = 1;
  GRASP_EXPECT_THROW_MESSAGE(KlrClassifier::Fit(d.X, d.stable, o), std::invalid_argument,
                             "max_import_points = 1");
}

TEST(KlrClassifier, SingleClassGivesLaplacePrior) {
  Eigen::MatrixXd X(4, 2);
  X << 0, 0, 1, 0, 0, 1, 1, 1;
  const KlrClassifier c = KlrClassifier::Train(X, {true, true, true, true}, KlrTrainingSettings{});
  EXPECT_TRUE(c.is_constant());
  EXPECT_DOUBLE_EQ(c.ProbabilityStable(Eigen::Vector2d(5, 5)), 5.0 / 6.0);
  const KlrClassifier one = KlrClassifier::Train(X.topRows(1), {false}, KlrTrainingSettings{});
  EXPECT_DOUBLE_EQ(one.ProbabilityStable(Eigen::Vector2d(0, 0)), 1.0 / 3.0);
}

TEST(KlrClassifier, TinyTwoClassProblemSkipsCrossValidation) {
  Eigen::MatrixXd X(3, 1);
  X << 0.0, 1.0, 2.0;
  const KlrClassifier c = KlrClassifier::Train(X, {false, true, true}, KlrTrainingSettings{});
  EXPECT_FALSE(c.is_constant());
  EXPECT_EQ(c.training_report().folds_used, 0);  // one unstable example: no stratified folds
  EXPECT_LT(c.ProbabilityStable(Eigen::VectorXd::Constant(1, 0.0)),
            c.ProbabilityStable(Eigen::VectorXd::Constant(1, 2.0)));
}

TEST(KlrClassifier, IgnoresConstantFeatures) {
  LabelledData d = CircleData(60, 51);
  Eigen::MatrixXd X(60, 3);
  X << d.X, Eigen::VectorXd::Constant(60, 0.25);
  const KlrClassifier c = KlrClassifier::Fit(X, d.stable, KlrFitOptions{});
  EXPECT_EQ(c.feature_inverse_scale()[2], 0.0);
  const Eigen::Vector3d a(0.1, 0.2, 0.25), b(0.1, 0.2, 0.9);
  EXPECT_EQ(c.ProbabilityStable(a), c.ProbabilityStable(b));  // exact: the feature is unused
}

TEST(KlrClassifier, JsonRoundTripIsBitIdentical) {
  const LabelledData train = CircleData(80, 61), test = CircleData(200, 62);
  KlrFitOptions o;
  o.max_import_points = 40;
  const KlrClassifier c = KlrClassifier::Fit(train.X, train.stable, o);
  const nlohmann::json j = nlohmann::json::parse(c.ToJson().dump());
  const KlrClassifier back = KlrClassifier::FromJson(j, "test");
  for (Eigen::Index i = 0; i < test.X.rows(); ++i) {
    ASSERT_EQ(c.ProbabilityStable(Row(test.X, i)), back.ProbabilityStable(Row(test.X, i)));
  }
  EXPECT_EQ(back.ToJson().dump(), c.ToJson().dump());
}

TEST(KlrClassifier, FromJsonNamesTheBadField) {
  const LabelledData train = CircleData(30, 71);
  nlohmann::json j = KlrClassifier::Fit(train.X, train.stable, KlrFitOptions{}).ToJson();
  nlohmann::json short_mean = j;
  short_mean["feature_mean"].erase(0);
  GRASP_EXPECT_THROW_MESSAGE(KlrClassifier::FromJson(short_mean, "m.json"), InputError,
                             "m.json: field 'feature_mean': expected 2 numbers, got 1");
  nlohmann::json no_bias = j;
  no_bias.erase("bias");
  GRASP_EXPECT_THROW_MESSAGE(KlrClassifier::FromJson(no_bias, "m.json"), InputError,
                             "field 'bias': missing");
  nlohmann::json bad_point = j;
  bad_point["import_points"][3][1] = "x";
  GRASP_EXPECT_THROW_MESSAGE(KlrClassifier::FromJson(bad_point, "m.json"), InputError,
                             "import_points[3]");
}

TEST(KlrClassifier, SameSeedSameModel) {
  const LabelledData train = CircleData(120, 81);
  KlrTrainingSettings s = SmallGrid();
  s.fit.max_import_points = 30;
  const std::string a = KlrClassifier::Train(train.X, train.stable, s).ToJson().dump();
  const std::string b = KlrClassifier::Train(train.X, train.stable, s).ToJson().dump();
  EXPECT_EQ(a, b);
  s.fit.seed = 2;
  EXPECT_NE(KlrClassifier::Train(train.X, train.stable, s).ToJson().dump(), a);
}

TEST(KlrClassifier, ThreadsDoNotChangeTheModel) {
  const GroupedDataForThreads g = GroupedCircle();
  KlrTrainingSettings s = SmallGrid();
  s.fit.max_import_points = 40;
  const std::string serial = KlrClassifier::Train(g.X, g.stable, s, g.groups).ToJson().dump();
  for (const int threads : {2, 3, 0}) {
    s.num_threads = threads;
    EXPECT_EQ(KlrClassifier::Train(g.X, g.stable, s, g.groups).ToJson().dump(), serial)
        << threads << " threads";
  }
  s.num_threads = -1;
  GRASP_EXPECT_THROW_MESSAGE(KlrClassifier::Train(g.X, g.stable, s), std::invalid_argument,
                             "num_threads = -1");
}

TEST(KlrClassifier, ConcurrentEvaluationAgrees) {
  const LabelledData train = CircleData(60, 91), test = CircleData(100, 92);
  const KlrClassifier c = KlrClassifier::Fit(train.X, train.stable, KlrFitOptions{});
  std::vector<double> serial(100), parallel(100);
  for (int i = 0; i < 100; ++i)
    serial[static_cast<std::size_t>(i)] = c.ProbabilityStable(Row(test.X, i));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = t; i < 100; i += 4)
        parallel[static_cast<std::size_t>(i)] = c.ProbabilityStable(Row(test.X, i));
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace grasp

namespace grasp {
namespace {

// 20 tight clusters ("objects") of 10 examples with one label each, alternating: an example's
// own object tells its label, the other objects tell nothing.
struct GroupedData {
  LabelledData data;
  std::vector<int> groups;
};
GroupedData ObjectClusters() {
  Rng rng(5);
  GroupedData g{{Eigen::MatrixXd(200, 2), std::vector<bool>(200)}, std::vector<int>(200)};
  for (int object = 0; object < 20; ++object) {
    const double cx = rng.Uniform(-1.0, 1.0), cy = rng.Uniform(-1.0, 1.0);
    for (int k = 0; k < 10; ++k) {
      const int i = object * 10 + k;
      g.data.X(i, 0) = cx + 0.01 * rng.Normal();
      g.data.X(i, 1) = cy + 0.01 * rng.Normal();
      g.data.stable[static_cast<std::size_t>(i)] = object % 2 == 0;
      g.groups[static_cast<std::size_t>(i)] = object;
    }
  }
  return g;
}

double BestLoss(const KlrClassifier& c) {
  double best = 1e300;
  for (const auto& e : c.training_report().cross_validation) best = std::min(best, e.mean_log_loss);
  return best;
}

TEST(KlrClassifier, GroupedFoldsHoldOutWholeObjects) {
  const GroupedData g = ObjectClusters();
  KlrTrainingSettings s = SmallGrid();
  s.kernel_widths = {0.05, 0.3, 1.0};
  const KlrClassifier stratified = KlrClassifier::Train(g.data.X, g.data.stable, s);
  const KlrClassifier grouped = KlrClassifier::Train(g.data.X, g.data.stable, s, g.groups);
  EXPECT_FALSE(stratified.training_report().grouped_folds);
  EXPECT_TRUE(grouped.training_report().grouped_folds);
  EXPECT_EQ(grouped.training_report().folds_used, 3);
  // Stratified folds score each example beside its own object's: they look almost perfect.
  EXPECT_LT(BestLoss(stratified), 0.2);
  // Folds of whole objects see no object twice: no better than a coin.
  EXPECT_GT(BestLoss(grouped), 0.6);
  GRASP_EXPECT_THROW_MESSAGE(
      KlrClassifier::Train(g.data.X, g.data.stable, s, std::vector<int>(3, 0)),
      std::invalid_argument, "groups has 3 entries for 200 examples");
  // One group only: the folds fall back to stratified ones.
  EXPECT_FALSE(KlrClassifier::Train(g.data.X, g.data.stable, s, std::vector<int>(200, 4))
                   .training_report()
                   .grouped_folds);
}

TEST(KlrClassifier, MedianRuleScalesTheKernelByTheMedianDistance) {
  const LabelledData train = CircleData(30, 17);
  KlrFitOptions o;
  o.width_rule = KernelWidthRule::kMedianDistance;
  o.hyper.kernel_width = 0.5;
  const KlrClassifier c = KlrClassifier::Fit(train.X, train.stable, o);
  // The median over every ordered pair i != j of the standardised distances (exact KLR: every
  // example is an import point), taken as the implementation does (element n/2).
  const Eigen::RowVectorXd mean = train.X.colwise().mean();
  const Eigen::MatrixXd centred = train.X.rowwise() - mean;
  const Eigen::RowVectorXd sd = (centred.array().square().colwise().sum() / 30.0).sqrt();
  const Eigen::MatrixXd Z = centred.array().rowwise() / sd.array();
  std::vector<double> d;
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 30; ++j) {
      if (i != j) d.push_back((Z.row(i) - Z.row(j)).squaredNorm());
    }
  }
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  const double median = std::sqrt(d[d.size() / 2]);
  EXPECT_NEAR(c.training_report().kernel_scale, median, 1e-12);
  EXPECT_NEAR(c.kernel_sigma(), 0.5 * median, 1e-12);
  // The per-dimension rule: sqrt(2) for two features.
  o.width_rule = KernelWidthRule::kPerDimension;
  EXPECT_NEAR(KlrClassifier::Fit(train.X, train.stable, o).kernel_sigma(), 0.5 * std::sqrt(2.0),
              1e-12);
}

}  // namespace
}  // namespace grasp
