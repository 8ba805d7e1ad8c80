// One adaption decision (eq. 4 and 5): 4 actions, m = 100 samples each, feature dimension 174
// (2 pads of 6 x 14 taxels + 6 proprioception values), scored by
//   - a cheap linear-logistic classifier (the predictor and sampling dominate), and
//   - an RBF kernel classifier with 500 support points (a stand-in of the size of a prototype's
//     kernel logistic regression; the classifier dominates).
// Times are per decision on one core. Run: build/benchmarks/adaption_benchmark

#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include "../grasp/adaption/synthetic_world.h"
#include "grasp/adaption/grasp_adapter.h"
#include "grasp/adaption/tactile_predictor.h"

namespace grasp {
namespace {

constexpr int kProprioception = 6;

TactileLayout BenchLayout() {
  TactileLayout layout;
  layout.num_proprioception = kProprioception;
  return layout;
}

// Blob-world transitions with the proprioception widened to kProprioception joints.
std::vector<Transition> BenchTransitions(int count) {
  std::vector<Transition> data = testing::BlobTransitions(ActionSet(), count, 17);
  Rng rng(4);
  for (Transition& t : data) {
    t.before.proprioception = Eigen::VectorXd::Constant(kProprioception, 0.3);
    t.after.proprioception = t.before.proprioception + 0.01 * rng.NormalVector(kProprioception);
  }
  return data;
}

// p = sigmoid(w . x + b).
class LinearClassifier final : public StabilityEstimator {
 public:
  explicit LinearClassifier(int dim) : w_(0.05 * Rng(1).NormalVector(dim)) {}
  double ProbabilityStable(const Eigen::VectorXd& x) const override {
    return 1.0 / (1.0 + std::exp(-(w_.dot(x) - 0.5)));
  }
  int feature_dim() const override { return static_cast<int>(w_.size()); }

 private:
  Eigen::VectorXd w_;
};

// p = sigmoid(sum_i alpha_i exp(-gamma |x - s_i|^2) + b) over n support points.
class RbfClassifier final : public StabilityEstimator {
 public:
  RbfClassifier(int dim, int n) : support_(dim, n), alpha_(n), squared_norms_(n) {
    Rng rng(2);
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < dim; ++d) support_(d, i) = rng.Uniform();
      alpha_[i] = rng.Normal();
    }
    squared_norms_ = support_.colwise().squaredNorm().transpose();
  }
  double ProbabilityStable(const Eigen::VectorXd& x) const override {
    // |x - s|^2 = |x|^2 - 2 x.s + |s|^2, one matrix-vector product.
    const Eigen::ArrayXd d2 =
        (squared_norms_.array() - 2.0 * (support_.transpose() * x).array()) + x.squaredNorm();
    const double f = alpha_.dot((-kGamma * d2).exp().matrix());
    return 1.0 / (1.0 + std::exp(-f));
  }
  int feature_dim() const override { return static_cast<int>(support_.rows()); }

 private:
  static constexpr double kGamma = 0.05;
  Eigen::MatrixXd support_;
  Eigen::VectorXd alpha_;
  Eigen::VectorXd squared_norms_;
};

const TactilePredictor& Predictor() {
  static const TactilePredictor predictor =
      TactilePredictor::Train(BenchLayout(), BenchTransitions(200));
  return predictor;
}

TactileReading Current() {
  TactileReading r = BenchTransitions(1)[0].before;
  return r;
}

void RunDecision(benchmark::State& state, const StabilityEstimator& classifier) {
  const ActionSet actions;
  GraspAdapterSettings settings;
  settings.num_samples = 100;
  const GraspAdapter adapter(actions, Predictor(), classifier, settings);
  const TactileReading current = Current();
  Rng rng(3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(adapter.Decide(current, rng));
  }
  state.counters["feature_dim"] = Predictor().layout().feature_dim();
  state.counters["classifier_calls"] = actions.size() * settings.num_samples;
}

void BM_DecisionLinearClassifier(benchmark::State& state) {
  const LinearClassifier classifier(BenchLayout().feature_dim());
  RunDecision(state, classifier);
}
BENCHMARK(BM_DecisionLinearClassifier)->Unit(benchmark::kMicrosecond);

void BM_DecisionRbf500Classifier(benchmark::State& state) {
  const RbfClassifier classifier(BenchLayout().feature_dim(), 500);
  RunDecision(state, classifier);
}
BENCHMARK(BM_DecisionRbf500Classifier)->Unit(benchmark::kMicrosecond);

void BM_PredictOneAction(benchmark::State& state) {
  const TactileReading current = Current();
  const ActionSet actions;
  for (auto _ : state) benchmark::DoNotOptimize(Predictor().Predict(current, actions[0]));
}
BENCHMARK(BM_PredictOneAction)->Unit(benchmark::kMicrosecond);

void BM_TrainOn500Transitions(benchmark::State& state) {
  const std::vector<Transition> data = BenchTransitions(500);
  for (auto _ : state) benchmark::DoNotOptimize(TactilePredictor::Train(BenchLayout(), data));
}
BENCHMARK(BM_TrainOn500Transitions)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grasp
