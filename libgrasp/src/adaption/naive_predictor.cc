#include "grasp/adaption/naive_predictor.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "predictor_internal.h"

namespace grasp {

NaivePredictor NaivePredictor::Train(const TactileLayout& layout,
                                     const std::vector<Transition>& data,
                                     const PredictorSettings& settings) {
  settings.Validate();
  internal::CheckTransitions(data, layout);
  NaivePredictor p;
  p.layout_ = layout;
  internal::VarianceByLevel variance(settings.num_variance_bins, settings.prior_samples,
                                     settings.min_variance);
  for (const Transition& t : data) {
    for (int k = 0; k < layout.num_pads; ++k) {
      const Eigen::MatrixXd& before = t.before.pads[k];
      const Eigen::MatrixXd& after = t.after.pads[k];
      for (Eigen::Index r = 0; r < before.rows(); ++r) {
        for (Eigen::Index c = 0; c < before.cols(); ++c) {
          const double residual = after(r, c) - before(r, c);
          variance.Add(before(r, c), residual * residual);
        }
      }
    }
  }
  variance.Finish("naive predictor training");
  p.taxel_variance_ = variance.variances();
  p.proprio_variance_ = internal::ProprioceptionModel::Fit(data, layout.num_proprioception, false,
                                                           settings.min_variance)
                            .variance;
  return p;
}

double NaivePredictor::TaxelVariance(double level) const {
  return internal::VarianceByLevel::FromVariances(taxel_variance_)(level);
}

ReadingPrediction NaivePredictor::Predict(const TactileReading& current,
                                          const Action& action) const {
  CheckReadingLayout(current, layout_, "NaivePredictor::Predict: current reading");
  if (!action.p_H.allFinite()) {
    throw std::invalid_argument("NaivePredictor::Predict: action '" + action.name +
                                "' has a non-finite p_H");
  }
  const auto variance_of = internal::VarianceByLevel::FromVariances(taxel_variance_);
  ReadingPrediction prediction;
  prediction.layout = layout_;
  prediction.X_HP = current.X_HP;
  prediction.mean = current.ToFeatureVector();
  prediction.variance.resize(prediction.mean.size());
  const Eigen::Index num_taxels = layout_.num_pads * layout_.taxels_per_pad();
  for (Eigen::Index i = 0; i < num_taxels; ++i) {
    prediction.variance[i] = variance_of(prediction.mean[i]);
  }
  prediction.variance.tail(layout_.num_proprioception) = proprio_variance_;
  return prediction;
}

nlohmann::json NaivePredictor::ToJson() const {
  return {{"format", kFormat},
          {"version", kVersion},
          {"layout", layout_},
          {"taxel_variance_by_level", internal::VectorToJson(taxel_variance_)},
          {"proprioception_variance", internal::VectorToJson(proprio_variance_)}};
}

NaivePredictor NaivePredictor::FromJson(const nlohmann::json& j, const std::string& source) {
  internal::CheckFormat(j, kFormat, kVersion, source);
  NaivePredictor p;
  try {
    p.layout_ = j.at("layout").get<TactileLayout>();
  } catch (const std::exception& e) {
    throw InputError(source + ": bad \"layout\": " + e.what());
  }
  if (!j.contains("taxel_variance_by_level") || !j.contains("proprioception_variance")) {
    throw InputError(source +
                     ": needs \"taxel_variance_by_level\" and \"proprioception_variance\"");
  }
  p.taxel_variance_ = internal::VectorFromJson(j["taxel_variance_by_level"], -1,
                                               source + ": taxel_variance_by_level");
  if (p.taxel_variance_.size() == 0)
    throw InputError(source + ": taxel_variance_by_level is empty");
  internal::CheckVariances(p.taxel_variance_, source + ": taxel_variance_by_level");
  p.proprio_variance_ =
      internal::VectorFromJson(j["proprioception_variance"], p.layout_.num_proprioception,
                               source + ": proprioception_variance");
  internal::CheckVariances(p.proprio_variance_, source + ": proprioception_variance");
  return p;
}

void NaivePredictor::Save(const std::filesystem::path& path) const {
  WriteFileAtomically(path, ToJson().dump(1) + "\n");
}

NaivePredictor NaivePredictor::Load(const std::filesystem::path& path) {
  return FromJson(ReadJsonFile(path), path.string());
}

}  // namespace grasp
