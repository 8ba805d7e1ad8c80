#include "grasp/adaption/tactile_predictor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "predictor_internal.h"

namespace grasp {
namespace {

using internal::CellShift;

// One taxel of one transition, seen through the shift geometry.
struct CellObservation {
  double known;    // interpolated current value at the nearest in-grid point
  double outside;  // [0, 1] taxels outside the grid
  double d_n;      // pad displacement along its normal [m]
  double truth;    // the taxel of the true next reading
};

// Calls fn(CellObservation) for every taxel of every pad of every transition.
template <typename Fn>
void ForEachCell(const TactileLayout& layout, const std::vector<Transition>& data, Fn&& fn) {
  std::vector<CellShift> cells;
  for (const Transition& t : data) {
    for (int k = 0; k < layout.num_pads; ++k) {
      const Eigen::Vector3d d_P = internal::DisplacementInPad(t.before.X_HP[k], t.action.p_H);
      internal::ShiftPad(t.before.pads[k], d_P, layout.pitch_m, cells);
      const Eigen::MatrixXd& after = t.after.pads[k];
      std::size_t i = 0;
      for (int r = 0; r < layout.rows; ++r) {
        for (int c = 0; c < layout.cols; ++c, ++i) {
          fn(CellObservation{cells[i].known, cells[i].outside, d_P.z(), after(r, c)});
        }
      }
    }
  }
}

double KnownMean(double known, double gain, double d_n) {
  return std::clamp(known * (1.0 + gain * d_n), 0.0, 1.0);
}

// Least squares of truth = known (1 + k d_n) over the cells that stay on the pad.
double FitNormalGain(const TactileLayout& layout, const std::vector<Transition>& data) {
  double num = 0.0;
  double den = 0.0;
  ForEachCell(layout, data, [&](const CellObservation& o) {
    if (o.outside != 0.0) return;
    const double g = o.known * o.d_n;
    num += g * (o.truth - o.known);
    den += g * g;
  });
  return den > 0.0 ? num / den : 0.0;  // no normal motion in the data: no pressure change
}

// Least squares of truth = a + b edge over the fully entering cells.
EnteringModel FitEnteringMean(const TactileLayout& layout, const std::vector<Transition>& data,
                              const PredictorSettings& settings) {
  double n = 0.0, se = 0.0, sy = 0.0, see = 0.0, sey = 0.0;
  ForEachCell(layout, data, [&](const CellObservation& o) {
    if (o.outside < 1.0) return;
    n += 1.0;
    se += o.known;
    sy += o.truth;
    see += o.known * o.known;
    sey += o.known * o.truth;
  });
  if (n < settings.min_entering_cells) {
    throw InputError("tactile predictor training: " + std::to_string(static_cast<int>(n)) +
                     " cells entered a pad from outside (need " +
                     std::to_string(settings.min_entering_cells) +
                     "): the data needs actions that shift the images by a taxel or more");
  }
  EnteringModel model;
  const double mean_e = se / n;
  const double var_e = see / n - mean_e * mean_e;
  // Edges that (almost) never vary carry no information about the slope.
  constexpr double kMinEdgeVariance = 1e-12;
  model.slope = var_e > kMinEdgeVariance ? (sey / n - mean_e * sy / n) / var_e : 0.0;
  model.intercept = sy / n - model.slope * mean_e;
  return model;
}

}  // namespace

void PredictorSettings::Validate() const {
  const auto fail = [](const std::string& field, double value) {
    throw std::invalid_argument("PredictorSettings." + field + " = " + std::to_string(value) +
                                " is out of range");
  };
  if (num_variance_bins < 1 || num_variance_bins > 1000)
    fail("num_variance_bins", num_variance_bins);
  if (!(prior_samples >= 0.0) || !std::isfinite(prior_samples))
    fail("prior_samples", prior_samples);
  if (!(min_variance > 0.0) || !std::isfinite(min_variance)) fail("min_variance", min_variance);
  if (min_entering_cells < 1) fail("min_entering_cells", min_entering_cells);
  if (!(contact_threshold >= 0.0 && contact_threshold < 1.0)) {
    fail("contact_threshold", contact_threshold);
  }
}

TactilePredictor TactilePredictor::Train(const TactileLayout& layout,
                                         const std::vector<Transition>& data,
                                         const PredictorSettings& settings) {
  settings.Validate();
  internal::CheckTransitions(data, layout);
  TactilePredictor p;
  p.layout_ = layout;
  p.normal_gain_per_m_ = FitNormalGain(layout, data);
  p.entering_ = FitEnteringMean(layout, data, settings);

  internal::VarianceByLevel known_variance(settings.num_variance_bins, settings.prior_samples,
                                           settings.min_variance);
  double entering_sum = 0.0, entering_count = 0.0;
  ForEachCell(layout, data, [&](const CellObservation& o) {
    if (o.outside == 0.0) {
      const double m = KnownMean(o.known, p.normal_gain_per_m_, o.d_n);
      known_variance.Add(m, (o.truth - m) * (o.truth - m));
    } else if (o.outside >= 1.0) {
      const double m = std::clamp(p.entering_.intercept + p.entering_.slope * o.known, 0.0, 1.0);
      entering_sum += (o.truth - m) * (o.truth - m);
      entering_count += 1.0;
    }
  });
  known_variance.Finish("tactile predictor training");
  p.taxel_variance_ = known_variance.variances();
  p.entering_.variance = std::max(entering_sum / entering_count, settings.min_variance);

  const auto proprio = internal::ProprioceptionModel::Fit(data, layout.num_proprioception, true,
                                                          settings.min_variance);
  p.proprio_coefficients_ = proprio.coefficients;
  p.proprio_variance_ = proprio.variance;

  for (const Transition& t : data) {
    if (!t.before.AnyPadInContact(settings.contact_threshold)) continue;
    ContactLossCount& count = p.contact_loss_[t.action.name];
    ++count.transitions;
    count.lost += t.after.AnyPadInContact(settings.contact_threshold) ? 0 : 1;
  }
  return p;
}

double TactilePredictor::ContactLossProbability(const std::string& action_name) const {
  const auto found = contact_loss_.find(action_name);
  if (found != contact_loss_.end()) return found->second.Probability();
  double transitions = 0.0, lost = 0.0;  // sums of up to 1e9 per action: not in an int
  for (const auto& [name, count] : contact_loss_) {
    transitions += count.transitions;
    lost += count.lost;
  }
  return (lost + 1.0) / (transitions + 2.0);
}

double TactilePredictor::TaxelVariance(double level) const {
  return internal::VarianceByLevel::FromVariances(taxel_variance_)(level);
}

ReadingPrediction TactilePredictor::Predict(const TactileReading& current,
                                            const Action& action) const {
  CheckReadingLayout(current, layout_, "TactilePredictor::Predict: current reading");
  if (!action.p_H.allFinite()) {
    throw std::invalid_argument("TactilePredictor::Predict: action '" + action.name +
                                "' has a non-finite p_H");
  }
  const auto variance_of = internal::VarianceByLevel::FromVariances(taxel_variance_);
  ReadingPrediction prediction;
  prediction.layout = layout_;
  prediction.X_HP = current.X_HP;
  prediction.mean.resize(layout_.feature_dim());
  prediction.variance.resize(layout_.feature_dim());
  std::vector<CellShift> cells;
  Eigen::Index i = 0;
  for (int k = 0; k < layout_.num_pads; ++k) {
    const Eigen::Vector3d d_P = internal::DisplacementInPad(current.X_HP[k], action.p_H);
    internal::ShiftPad(current.pads[k], d_P, layout_.pitch_m, cells);
    for (const CellShift& cell : cells) {
      const double m_k = KnownMean(cell.known, normal_gain_per_m_, d_P.z());
      const double v_k = variance_of(m_k);
      const double u = cell.outside;
      if (u == 0.0) {
        prediction.mean[i] = m_k;
        prediction.variance[i++] = v_k;
        continue;
      }
      const double m_e = std::clamp(entering_.intercept + entering_.slope * cell.known, 0.0, 1.0);
      prediction.mean[i] = (1.0 - u) * m_k + u * m_e;
      prediction.variance[i++] =
          (1.0 - u) * v_k + u * entering_.variance + u * (1.0 - u) * (m_k - m_e) * (m_k - m_e);
    }
  }
  internal::ProprioceptionModel proprio{proprio_coefficients_, proprio_variance_};
  prediction.mean.tail(layout_.num_proprioception) =
      proprio.Mean(current.proprioception, action.p_H);
  prediction.variance.tail(layout_.num_proprioception) = proprio_variance_;
  prediction.p_contact_lost = ContactLossProbability(action.name);
  return prediction;
}

nlohmann::json TactilePredictor::ToJson() const {
  nlohmann::json coefficients = nlohmann::json::array();
  for (Eigen::Index r = 0; r < proprio_coefficients_.rows(); ++r) {
    coefficients.push_back(internal::VectorToJson(proprio_coefficients_.row(r).transpose()));
  }
  nlohmann::json contact_loss = nlohmann::json::object();
  for (const auto& [name, count] : contact_loss_) {
    contact_loss[name] = {{"transitions", count.transitions}, {"lost", count.lost}};
  }
  return {{"format", kFormat},
          {"version", kVersion},
          {"layout", layout_},
          {"normal_gain_per_m", normal_gain_per_m_},
          {"entering",
           {{"intercept", entering_.intercept},
            {"slope", entering_.slope},
            {"variance", entering_.variance}}},
          {"taxel_variance_by_level", internal::VectorToJson(taxel_variance_)},
          {"proprioception",
           {{"coefficients", std::move(coefficients)},
            {"variance", internal::VectorToJson(proprio_variance_)}}},
          {"contact_loss", std::move(contact_loss)}};
}

namespace {

double NumberField(const nlohmann::json& j, const std::string& key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) {
    throw InputError(where + ": missing or non-numeric \"" + key + "\"");
  }
  const double v = j[key].get<double>();
  if (!std::isfinite(v)) throw InputError(where + ": \"" + key + "\" is not finite");
  return v;
}

const nlohmann::json& ObjectField(const nlohmann::json& j, const std::string& key,
                                  const std::string& where) {
  if (!j.contains(key) || !j[key].is_object()) {
    throw InputError(where + ": missing object \"" + key + "\"");
  }
  return j[key];
}

}  // namespace

TactilePredictor TactilePredictor::FromJson(const nlohmann::json& j, const std::string& source) {
  internal::CheckFormat(j, kFormat, kVersion, source);
  TactilePredictor p;
  try {
    p.layout_ = ObjectField(j, "layout", source).get<TactileLayout>();
  } catch (const std::exception& e) {
    throw InputError(source + ": bad \"layout\": " + e.what());
  }
  p.normal_gain_per_m_ = NumberField(j, "normal_gain_per_m", source);
  const auto& entering = ObjectField(j, "entering", source);
  p.entering_.intercept = NumberField(entering, "intercept", source + ": entering");
  p.entering_.slope = NumberField(entering, "slope", source + ": entering");
  p.entering_.variance = NumberField(entering, "variance", source + ": entering");
  internal::CheckVariances(Eigen::VectorXd::Constant(1, p.entering_.variance),
                           source + ": entering.variance");
  if (!j.contains("taxel_variance_by_level")) {
    throw InputError(source + ": missing \"taxel_variance_by_level\"");
  }
  p.taxel_variance_ = internal::VectorFromJson(j["taxel_variance_by_level"], -1,
                                               source + ": taxel_variance_by_level");
  if (p.taxel_variance_.size() == 0)
    throw InputError(source + ": taxel_variance_by_level is empty");
  internal::CheckVariances(p.taxel_variance_, source + ": taxel_variance_by_level");
  const auto& proprio = ObjectField(j, "proprioception", source);
  const int n = p.layout_.num_proprioception;
  if (!proprio.contains("coefficients") || !proprio["coefficients"].is_array() ||
      static_cast<int>(proprio["coefficients"].size()) != n) {
    throw InputError(source + ": proprioception.coefficients must have " + std::to_string(n) +
                     " rows of 4");
  }
  p.proprio_coefficients_.resize(n, 4);
  for (int r = 0; r < n; ++r) {
    p.proprio_coefficients_.row(r) =
        internal::VectorFromJson(
            proprio["coefficients"][static_cast<std::size_t>(r)], 4,
            source + ": proprioception.coefficients[" + std::to_string(r) + "]")
            .transpose();
  }
  p.proprio_variance_ = internal::VectorFromJson(proprio.value("variance", nlohmann::json()), n,
                                                 source + ": proprioception.variance");
  internal::CheckVariances(p.proprio_variance_, source + ": proprioception.variance");
  for (const auto& entry : ObjectField(j, "contact_loss", source).items()) {
    // Not a structured binding: clang 14 (the fuzz build) cannot capture one in the lambda.
    const nlohmann::json& count = entry.value();
    const std::string where = source + ": contact_loss." + entry.key();
    const auto integer = [&](const char* key) {
      if (!count.is_object() || !count.contains(key) || !count[key].is_number_integer() ||
          count[key].get<long long>() < 0 || count[key].get<long long>() > 1000000000) {
        throw InputError(where + ": \"" + key + "\" must be an integer in [0, 1e9]");
      }
      return count[key].get<int>();
    };
    const ContactLossCount c{integer("transitions"), integer("lost")};
    if (c.lost > c.transitions) throw InputError(where + ": more lost than transitions");
    p.contact_loss_[entry.key()] = c;
  }
  return p;
}

void TactilePredictor::Save(const std::filesystem::path& path) const {
  WriteFileAtomically(path, ToJson().dump(1) + "\n");
}

TactilePredictor TactilePredictor::Load(const std::filesystem::path& path) {
  return FromJson(ReadJsonFile(path), path.string());
}

void to_json(nlohmann::json& j, const PredictorSettings& s) {
  j = {{"num_variance_bins", s.num_variance_bins},
       {"prior_samples", s.prior_samples},
       {"min_variance", s.min_variance},
       {"min_entering_cells", s.min_entering_cells},
       {"contact_threshold", s.contact_threshold}};
}

}  // namespace grasp
