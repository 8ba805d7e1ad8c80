#include "grasp/adaption/residual_predictor.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "predictor_internal.h"

namespace grasp {

void ResidualPredictorSettings::Validate() const {
  if (num_neighbours < 1 || num_neighbours > 100000) {
    throw std::invalid_argument("ResidualPredictorSettings.num_neighbours = " +
                                std::to_string(num_neighbours) + " is out of range [1, 100000]");
  }
  if (!(loss_prior_weight >= 0.0) || !std::isfinite(loss_prior_weight)) {
    throw std::invalid_argument("ResidualPredictorSettings.loss_prior_weight = " +
                                std::to_string(loss_prior_weight) + " must be finite and >= 0");
  }
}

Eigen::VectorXd ResidualPredictor::Describe(const TactileReading& reading, const Action& action,
                                            const TactileLayout& layout, double threshold) {
  Eigen::VectorXd d(kDescriptorPerPad * layout.num_pads);
  const double half_x = 0.5 * layout.cols * layout.pitch_m;  // pad edge along x_P [m]
  const double half_y = 0.5 * layout.rows * layout.pitch_m;
  for (int k = 0; k < layout.num_pads; ++k) {
    const Eigen::MatrixXd& pad = reading.pads[static_cast<std::size_t>(k)];
    double sum = 0.0, above = 0.0, border = 0.0, x = 0.0, y = 0.0;
    for (int r = 0; r < layout.rows; ++r) {
      for (int c = 0; c < layout.cols; ++c) {
        const double v = pad(r, c);
        sum += v;
        above += v > threshold ? 1.0 : 0.0;
        if (r == 0 || c == 0 || r == layout.rows - 1 || c == layout.cols - 1) border += v;
        x += v * (c - 0.5 * (layout.cols - 1)) * layout.pitch_m;
        y += v * (r - 0.5 * (layout.rows - 1)) * layout.pitch_m;
      }
    }
    if (sum > 0.0) {
      x /= sum;
      y /= sum;
      border /= sum;
    }
    const Eigen::Vector3d d_P =
        internal::DisplacementInPad(reading.X_HP[static_cast<std::size_t>(k)], action.p_H);
    d.segment(kDescriptorPerPad * k, kDescriptorPerPad) << sum, above / layout.taxels_per_pad(),
        border, x, y, half_x - std::abs(x - d_P.x()), half_y - std::abs(y - d_P.y());
  }
  return d;
}

ResidualPredictor ResidualPredictor::Train(const TactileLayout& layout,
                                           const std::vector<Transition>& data,
                                           const PredictorSettings& shift_settings,
                                           const ResidualPredictorSettings& settings) {
  settings.Validate();
  ResidualPredictor p(TactilePredictor::Train(layout, data, shift_settings));
  p.settings_ = settings;
  p.contact_threshold_ = shift_settings.contact_threshold;
  p.min_variance_ = shift_settings.min_variance;
  for (const Transition& t : data) {
    if (!t.before.AnyPadInContact(p.contact_threshold_)) continue;
    ResidualEntry e;
    e.action = t.action.name;
    e.lost = !t.after.AnyPadInContact(p.contact_threshold_);
    e.descriptor = Describe(t.before, t.action, layout, p.contact_threshold_);
    if (!e.lost) {
      e.residual = t.after.ToFeatureVector() - p.shift_.Predict(t.before, t.action).mean;
    }
    p.entries_.push_back(std::move(e));
  }
  if (p.entries_.empty()) {
    throw InputError(
        "residual predictor training: no transition started with a pad in contact (threshold " +
        std::to_string(p.contact_threshold_) + ")");
  }
  p.Finish();
  return p;
}

void ResidualPredictor::Finish() {
  const auto dim = entries_.front().descriptor.size();
  const auto n = static_cast<double>(entries_.size());
  descriptor_mean_ = Eigen::VectorXd::Zero(dim);
  for (const ResidualEntry& e : entries_) descriptor_mean_ += e.descriptor;
  descriptor_mean_ /= n;
  Eigen::VectorXd var = Eigen::VectorXd::Zero(dim);
  for (const ResidualEntry& e : entries_) var += (e.descriptor - descriptor_mean_).cwiseAbs2();
  descriptor_scale_ = (var / n).cwiseSqrt();
  // A value that never varies says nothing about which transition is near: weight 0 via scale 1
  // (its standardised differences are all 0 anyway).
  constexpr double kMinScale = 1e-12;
  for (Eigen::Index i = 0; i < dim; ++i) {
    if (!(descriptor_scale_[i] > kMinScale)) descriptor_scale_[i] = 1.0;
  }
  standardized_.resize(dim, static_cast<Eigen::Index>(entries_.size()));
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    standardized_.col(static_cast<Eigen::Index>(i)) =
        (entries_[i].descriptor - descriptor_mean_).cwiseQuotient(descriptor_scale_);
  }
}

double ResidualPredictor::GlobalContactLossRate() const {
  double lost = 0.0;
  for (const ResidualEntry& e : entries_) lost += e.lost ? 1.0 : 0.0;
  return (lost + 1.0) / (static_cast<double>(entries_.size()) + 2.0);
}

ReadingPrediction ResidualPredictor::Predict(const TactileReading& current,
                                             const Action& action) const {
  ReadingPrediction prediction = shift_.Predict(current, action);  // checks the input
  const Eigen::VectorXd mu = prediction.mean;
  const Eigen::VectorXd d =
      (Describe(current, action, layout(), contact_threshold_) - descriptor_mean_)
          .cwiseQuotient(descriptor_scale_);

  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].action == action.name) candidates.push_back(i);
  }
  const auto k_wanted = static_cast<std::size_t>(settings_.num_neighbours);
  if (candidates.size() < k_wanted) {
    candidates.resize(entries_.size());
    std::iota(candidates.begin(), candidates.end(), std::size_t{0});
  }
  std::vector<std::pair<double, std::size_t>> by_distance;
  by_distance.reserve(candidates.size());
  for (const std::size_t i : candidates) {
    by_distance.emplace_back((standardized_.col(static_cast<Eigen::Index>(i)) - d).squaredNorm(),
                             i);
  }
  const std::size_t k = std::min(k_wanted, by_distance.size());
  std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(k),
                    by_distance.end());

  const Eigen::Index num_taxels =
      static_cast<Eigen::Index>(layout().num_pads) * layout().taxels_per_pad();
  std::vector<const Eigen::VectorXd*> kept;
  double lost = 0.0;
  for (std::size_t j = 0; j < k; ++j) {
    const ResidualEntry& e = entries_[by_distance[j].second];
    if (e.lost) {
      lost += 1.0;
    } else {
      kept.push_back(&e.residual);
    }
  }
  const auto num_draws = static_cast<Eigen::Index>(std::max<std::size_t>(kept.size(), 1));
  prediction.draws = mu.replicate(1, num_draws);
  for (std::size_t j = 0; j < kept.size(); ++j) {
    prediction.draws.col(static_cast<Eigen::Index>(j)) += *kept[j];
  }
  prediction.draws.topRows(num_taxels) =
      prediction.draws.topRows(num_taxels).cwiseMax(0.0).cwiseMin(1.0);
  prediction.mean = prediction.draws.rowwise().mean();
  prediction.variance =
      ((prediction.draws.colwise() - prediction.mean).cwiseAbs2().rowwise().sum() /
       static_cast<double>(num_draws))
          .cwiseMax(min_variance_);
  const double w = settings_.loss_prior_weight;
  prediction.p_contact_lost = (lost + w * GlobalContactLossRate()) / (static_cast<double>(k) + w);
  return prediction;
}

nlohmann::json ResidualPredictor::ToJson() const {
  nlohmann::json entries = nlohmann::json::array();
  for (const ResidualEntry& e : entries_) {
    nlohmann::json j = {{"action", e.action},
                        {"lost", e.lost},
                        {"descriptor", internal::VectorToJson(e.descriptor)}};
    if (!e.lost) j["residual"] = internal::VectorToJson(e.residual);
    entries.push_back(std::move(j));
  }
  return {{"format", kFormat},
          {"version", kVersion},
          {"settings", settings_},
          {"contact_threshold", contact_threshold_},
          {"min_variance", min_variance_},
          {"shift", shift_.ToJson()},
          {"entries", std::move(entries)}};
}

ResidualPredictor ResidualPredictor::FromJson(const nlohmann::json& j, const std::string& source) {
  internal::CheckFormat(j, kFormat, kVersion, source);
  const auto number = [&](const nlohmann::json& o, const char* key, const std::string& where) {
    if (!o.is_object() || !o.contains(key) || !o[key].is_number() ||
        !std::isfinite(o[key].get<double>())) {
      throw InputError(where + ": missing or non-finite number \"" + key + "\"");
    }
    return o[key].get<double>();
  };
  if (!j.contains("shift")) throw InputError(source + ": missing \"shift\"");
  ResidualPredictor p(TactilePredictor::FromJson(j["shift"], source + ": shift"));
  if (!j.contains("settings") || !j["settings"].is_object()) {
    throw InputError(source + ": missing object \"settings\"");
  }
  const nlohmann::json& s = j["settings"];
  const double k = number(s, "num_neighbours", source + ": settings");
  if (k != std::floor(k) || k < 1.0 || k > 100000.0) {
    throw InputError(source + ": settings.num_neighbours must be an integer in [1, 100000]");
  }
  p.settings_.num_neighbours = static_cast<int>(k);
  p.settings_.loss_prior_weight = number(s, "loss_prior_weight", source + ": settings");
  try {
    p.settings_.Validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(source + ": " + e.what());
  }
  p.contact_threshold_ = number(j, "contact_threshold", source);
  if (!(p.contact_threshold_ >= 0.0 && p.contact_threshold_ < 1.0)) {
    throw InputError(source + ": contact_threshold must be in [0, 1)");
  }
  p.min_variance_ = number(j, "min_variance", source);
  if (!(p.min_variance_ > 0.0)) throw InputError(source + ": min_variance must be > 0");
  if (!j.contains("entries") || !j["entries"].is_array() || j["entries"].empty()) {
    throw InputError(source + ": \"entries\" must be a non-empty array");
  }
  const int descriptor_size = kDescriptorPerPad * p.layout().num_pads;
  const int feature_dim = p.layout().feature_dim();
  for (std::size_t i = 0; i < j["entries"].size(); ++i) {
    const nlohmann::json& e = j["entries"][i];
    const std::string where = source + ": entries[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("action") || !e["action"].is_string() ||
        !e.contains("lost") || !e["lost"].is_boolean() || !e.contains("descriptor")) {
      throw InputError(where + ": needs \"action\" (string), \"lost\" (bool) and \"descriptor\"");
    }
    ResidualEntry entry;
    entry.action = e["action"].get<std::string>();
    entry.lost = e["lost"].get<bool>();
    entry.descriptor =
        internal::VectorFromJson(e["descriptor"], descriptor_size, where + ": descriptor");
    if (!entry.lost) {
      if (!e.contains("residual")) throw InputError(where + ": missing \"residual\"");
      entry.residual = internal::VectorFromJson(e["residual"], feature_dim, where + ": residual");
    } else if (e.contains("residual")) {
      throw InputError(where + ": a lost transition has no \"residual\"");
    }
    // Physical descriptors and residuals are small (sums of <= 1e4 taxels in [0, 1], metres,
    // radians); a huge value would overflow the standardisation to inf and NaN.
    constexpr double kMaxMagnitude = 1e6;
    if (entry.descriptor.cwiseAbs().maxCoeff() > kMaxMagnitude ||
        (entry.residual.size() > 0 && entry.residual.cwiseAbs().maxCoeff() > kMaxMagnitude)) {
      throw InputError(where + ": a descriptor or residual value exceeds 1e6 in magnitude");
    }
    p.entries_.push_back(std::move(entry));
  }
  for (const auto& [key, value] : j.items()) {
    static const char* const kKeys[] = {"format",       "version", "settings", "contact_threshold",
                                        "min_variance", "shift",   "entries"};
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
      throw InputError(source + ": unknown key \"" + key + "\"");
    }
  }
  p.Finish();
  return p;
}

void ResidualPredictor::Save(const std::filesystem::path& path) const {
  WriteFileAtomically(path, ToJson().dump(1) + "\n");
}

ResidualPredictor ResidualPredictor::Load(const std::filesystem::path& path) {
  return FromJson(ReadJsonFile(path), path.string());
}

void to_json(nlohmann::json& j, const ResidualPredictorSettings& s) {
  j = {{"num_neighbours", s.num_neighbours}, {"loss_prior_weight", s.loss_prior_weight}};
}

}  // namespace grasp
