// libFuzzer harness: the tactile predictor files (TactilePredictor::Load and, on the same bytes,
// NaivePredictor::Load and ResidualPredictor::Load: all go through the same JSON helpers).
//
// An accepted predictor must also be usable: Predict on a reading of its layout gives a finite
// mean and a finite, positive variance, and ToJson -> FromJson -> ToJson is the identity.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "fuzz_support.h"
#include "grasp/adaption/naive_predictor.h"
#include "grasp/adaption/residual_predictor.h"
#include "grasp/adaption/tactile_predictor.h"

namespace {

// Layouts with more features than this are not evaluated (a valid but large layout would make
// each input slow without exercising new code).
constexpr long long kMaxEvaluatedFeatures = 4096;

template <typename Predictor>
void Exercise(const Predictor& predictor) {
  const grasp::TactileLayout& layout = predictor.layout();
  const long long features = static_cast<long long>(layout.num_pads) * layout.rows * layout.cols +
                             layout.num_proprioception;
  if (features > kMaxEvaluatedFeatures) return;
  grasp::TactileReading reading = grasp::TactileReading::Zero(layout);
  for (auto& pad : reading.pads) pad(0, 0) = 0.5;  // one pressed taxel per pad
  const grasp::Action action{"approach+11mm", Eigen::Vector3d(0.0, 0.0, 0.011)};
  const grasp::ReadingPrediction prediction = predictor.Predict(reading, action);
  grasp::fuzz::Check(prediction.mean.allFinite(), predictor.name() + ": non-finite mean");
  grasp::fuzz::Check(prediction.variance.allFinite() && (prediction.variance.array() > 0.0).all(),
                     predictor.name() + ": variance not finite and positive");
  // Unknown action names too: the rate over all actions.
  for (const char* name : {"approach+11mm", "no such action"}) {
    const double q = predictor.Predict(reading, {name, action.p_H}).p_contact_lost;
    grasp::fuzz::Check(q >= 0.0 && q <= 1.0, predictor.name() + ": p_contact_lost outside [0, 1]");
  }
  const nlohmann::json j = predictor.ToJson();
  grasp::fuzz::Check(Predictor::FromJson(j, "round trip").ToJson() == j,
                     predictor.name() + ": ToJson -> FromJson -> ToJson changed the model");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path =
      grasp::fuzz::WriteScratchFile(grasp::fuzz::AsText(data, size), ".predictor.json");
  std::optional<grasp::TactilePredictor> shift;
  if (grasp::fuzz::AcceptsOrRejectsCleanly(
          [&] { shift.emplace(grasp::TactilePredictor::Load(path)); }, path.string())) {
    Exercise(*shift);
  }
  std::optional<grasp::NaivePredictor> naive;
  if (grasp::fuzz::AcceptsOrRejectsCleanly(
          [&] { naive.emplace(grasp::NaivePredictor::Load(path)); }, path.string())) {
    Exercise(*naive);
  }
  std::optional<grasp::ResidualPredictor> residual;
  if (grasp::fuzz::AcceptsOrRejectsCleanly(
          [&] { residual.emplace(grasp::ResidualPredictor::Load(path)); }, path.string())) {
    Exercise(*residual);
  }
  return 0;
}
