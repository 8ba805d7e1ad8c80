// libFuzzer harness: the stability model file (PrototypeStabilityModel::Load, which reads the
// pooled and per-prototype KlrClassifier JSON through KlrClassifier::FromJson).
//
// An accepted model must also be usable: every classifier gives a probability in [0, 1] for a
// zero feature vector, and ToJson -> FromJson -> ToJson reproduces the same JSON.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "fuzz_support.h"
#include "grasp/stability/prototype_stability_model.h"

namespace {

// Feature vectors above this size are not evaluated (the loader accepts up to 10^6 features;
// evaluating that per input would slow the fuzzer to a crawl without testing anything new).
constexpr int kMaxEvaluatedDim = 4096;

void CheckProbability(const grasp::StabilityEstimator& estimator, const Eigen::VectorXd& x,
                      int id) {
  const double p = estimator.ProbabilityStable(x);
  grasp::fuzz::Check(std::isfinite(p) && p >= 0.0 && p <= 1.0,
                     "prototype " + std::to_string(id) + ": p = " + std::to_string(p));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using grasp::PrototypeStabilityModel;
  const auto path =
      grasp::fuzz::WriteScratchFile(grasp::fuzz::AsText(data, size), ".stability_model.json");
  std::optional<PrototypeStabilityModel> model;
  const bool accepted = grasp::fuzz::AcceptsOrRejectsCleanly(
      [&] { model.emplace(PrototypeStabilityModel::Load(path)); }, path.string());
  if (!accepted) return 0;

  if (model->feature_dim() <= kMaxEvaluatedDim) {
    const Eigen::VectorXd x = Eigen::VectorXd::Zero(model->feature_dim());
    for (const auto& info : model->prototypes())
      CheckProbability(model->ForPrototype(info.id), x, info.id);
    CheckProbability(model->pooled(), x, -1);
  }
  const nlohmann::json j = model->ToJson();
  const nlohmann::json again = PrototypeStabilityModel::FromJson(j, "round trip").ToJson();
  grasp::fuzz::Check(again == j, "ToJson -> FromJson -> ToJson changed the model");
  return 0;
}
