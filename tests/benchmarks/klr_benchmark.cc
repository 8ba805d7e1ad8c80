// Kernel logistic regression timings (Google Benchmark). Units: wall time per iteration as reported
// (us for evaluation, ms for training). Data: tactile-like vectors of dimension 174 (2 pads x 6 x
// 14 taxels + 6 proprioception values), see tests/test_utilities/klr_synthetic.h.
//
//   build/benchmarks/klr_benchmark
//
// BM_ProbabilityStable/<m>: one p(stable | x) with m import points (exact model on m examples).
// BM_Fit/<n>/<m>: one Newton fit at fixed hyper-parameters on n examples with at most m import
//   points (m >= n: exact). Counter heldout_accuracy: on 1000 fresh examples, so the accuracy cost
//   of the approximation can be read next to its time.
// BM_TrainWithCv/<n>/<m>: the whole Train() (3 x 3 grid, 5 folds, then the final fit).

#include <benchmark/benchmark.h>

#include "../test_utilities/klr_synthetic.h"
#include "grasp/stability/klr_classifier.h"

namespace grasp {
namespace {

constexpr int kDim = 174;

void BM_ProbabilityStable(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto train = testing::TactileLikeData(n, kDim, 1);
  KlrFitOptions o;
  o.max_import_points = n;
  o.max_iterations = 3;  // timing of evaluation only: the coefficients' quality is irrelevant
  const KlrClassifier c = KlrClassifier::Fit(train.X, train.stable, o);
  const auto probe = testing::TactileLikeData(64, kDim, 2);
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.ProbabilityStable(testing::Row(probe.X, i)));
    i = (i + 1) % 64;
  }
}
BENCHMARK(BM_ProbabilityStable)->Arg(500)->Arg(2000)->Unit(benchmark::kMicrosecond);

double Accuracy(const KlrClassifier& c, const testing::LabelledData& test) {
  int correct = 0;
  for (Eigen::Index i = 0; i < test.X.rows(); ++i) {
    correct += (c.ProbabilityStable(testing::Row(test.X, i)) >= 0.5) ==
               test.stable[static_cast<std::size_t>(i)];
  }
  return static_cast<double>(correct) / static_cast<double>(test.X.rows());
}

void BM_Fit(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto train = testing::TactileLikeData(n, kDim, 3);
  const auto test = testing::TactileLikeData(1000, kDim, 4);
  KlrFitOptions o;
  o.max_import_points = static_cast<int>(state.range(1));
  o.hyper = {1.0, 1e-3};
  double accuracy = 0;
  for (auto _ : state) {
    const KlrClassifier c = KlrClassifier::Fit(train.X, train.stable, o);
    state.PauseTiming();
    accuracy = Accuracy(c, test);
    state.counters["iterations"] = c.training_report().iterations;
    state.ResumeTiming();
  }
  state.counters["heldout_accuracy"] = accuracy;
}
BENCHMARK(BM_Fit)
    ->Args({100, 100})
    ->Args({300, 300})
    ->Args({1000, 1000})
    ->Args({100, 50})
    ->Args({300, 100})
    ->Args({1000, 150})
    ->Unit(benchmark::kMillisecond);

void BM_TrainWithCv(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto train = testing::TactileLikeData(n, kDim, 5);
  KlrTrainingSettings s;
  s.kernel_widths = {0.5, 1.0, 2.0};
  s.regularizations = {1e-4, 1e-3, 1e-2};
  s.fit.max_import_points = static_cast<int>(state.range(1));
  for (auto _ : state) {
    benchmark::DoNotOptimize(KlrClassifier::Train(train.X, train.stable, s).bias());
  }
}
BENCHMARK(BM_TrainWithCv)
    ->Args({100, 100})
    ->Args({300, 300})
    ->Args({1000, 150})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace grasp
