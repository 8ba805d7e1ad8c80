#include "grasp/stability/prototype_stability_model.h"

#include <map>
#include <stdexcept>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "json_fields.h"

namespace grasp {
namespace {

constexpr const char* kFormat = "grasp.prototype_stability_model";

void ValidateSamples(const std::vector<StabilitySample>& samples,
                     const PrototypeStabilitySettings& s) {
  const std::string fn = "PrototypeStabilityModel::Train";
  if (samples.empty()) throw std::invalid_argument(fn + ": no samples");
  const Eigen::Index d = samples[0].x.size();
  if (d == 0) throw std::invalid_argument(fn + ": samples[0].x is empty");
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].x.size() != d) {
      throw std::invalid_argument(fn + ": samples[" + std::to_string(i) + "].x has size " +
                                  std::to_string(samples[i].x.size()) + ", expected " +
                                  std::to_string(d) + " (the size of samples[0].x)");
    }
  }
  if (s.features.input_dim() >= 0 && d != s.features.input_dim()) {
    throw std::invalid_argument(fn + ": samples have " + std::to_string(d) +
                                " features, the feature map expects " +
                                std::to_string(s.features.input_dim()));
  }
  if (s.min_examples < 1 || s.min_per_class < 0) {
    throw std::invalid_argument(fn + ": min_examples = " + std::to_string(s.min_examples) +
                                ", min_per_class = " + std::to_string(s.min_per_class) +
                                " (need min_examples >= 1, min_per_class >= 0)");
  }
}

// Group index of every sample (by sorted name), or empty when a sample has no group.
std::vector<int> GroupIndices(const std::vector<StabilitySample>& samples) {
  std::map<std::string, int> index;
  for (const auto& s : samples) {
    if (s.group.empty()) return {};
    index.emplace(s.group, 0);
  }
  int next = 0;
  for (auto& [name, i] : index) i = next++;
  std::vector<int> out;
  for (const auto& s : samples) out.push_back(index.at(s.group));
  return out;
}

FeatureClassifier TrainOn(const std::vector<StabilitySample>& samples, const std::vector<int>& rows,
                          const std::vector<int>& groups, const PrototypeStabilitySettings& s,
                          std::uint64_t seed) {
  Eigen::MatrixXd X(static_cast<Eigen::Index>(rows.size()), samples[0].x.size());
  std::vector<bool> stable(rows.size());
  std::vector<int> row_groups;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto i = static_cast<std::size_t>(rows[r]);
    X.row(static_cast<Eigen::Index>(r)) = samples[i].x.transpose();
    stable[r] = samples[i].stable;
    if (!groups.empty()) row_groups.push_back(groups[i]);
  }
  KlrTrainingSettings klr = s.klr;
  klr.fit.seed = seed;
  return FeatureClassifier(s.features,
                           KlrClassifier::Train(s.features.Rows(X), stable, klr, row_groups));
}

}  // namespace

nlohmann::json SettingsToJson(const PrototypeStabilitySettings& s) {
  const bool median = s.klr.fit.width_rule == KernelWidthRule::kMedianDistance;
  return {{"features", ToString(s.features.set())},
          {"kernel_width_rule", median ? "median_distance" : "per_dimension"},
          {"kernel_widths", s.klr.kernel_widths},
          {"regularizations", s.klr.regularizations},
          {"folds", s.klr.folds},
          {"fallback_kernel_width", s.klr.fit.hyper.kernel_width},
          {"fallback_regularization", s.klr.fit.hyper.regularization},
          {"max_import_points", s.klr.fit.max_import_points},
          {"max_iterations", s.klr.fit.max_iterations},
          {"tolerance", s.klr.fit.tolerance},
          {"min_examples", s.min_examples},
          {"min_per_class", s.min_per_class},
          {"seed", s.seed}};
}

PrototypeStabilityModel PrototypeStabilityModel::Train(const std::vector<StabilitySample>& samples,
                                                       const PrototypeStabilitySettings& s) {
  ValidateSamples(samples, s);
  std::map<int, std::vector<int>> rows_of;
  std::vector<int> all(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    all[i] = static_cast<int>(i);
    rows_of[samples[i].prototype_id].push_back(static_cast<int>(i));
  }
  const std::vector<int> groups = GroupIndices(samples);
  PrototypeStabilityModel model(
      TrainOn(samples, all, groups, s, DeriveSeed(s.seed, "klr-pooled", 0)));
  model.settings_json_ = SettingsToJson(s);
  for (const auto& [id, rows] : rows_of) {
    Entry e;
    e.info.id = id;
    e.info.num_examples = static_cast<int>(rows.size());
    for (int r : rows) e.info.num_stable += samples[static_cast<std::size_t>(r)].stable ? 1 : 0;
    const int minority = std::min(e.info.num_stable, e.info.num_examples - e.info.num_stable);
    e.info.uses_pooled = e.info.num_examples < s.min_examples || minority < s.min_per_class;
    if (!e.info.uses_pooled) {
      e.classifier = TrainOn(samples, rows, groups, s,
                             DeriveSeed(s.seed, "klr-prototype", static_cast<std::uint64_t>(id)));
    }
    model.entries_.emplace(id, std::move(e));
  }
  return model;
}

const FeatureClassifier& PrototypeStabilityModel::ClassifierFor(int id) const {
  const auto it = entries_.find(id);
  if (it == entries_.end() || !it->second.classifier) return pooled_;
  return *it->second.classifier;
}

const StabilityEstimator& PrototypeStabilityModel::ForPrototype(int id) const {
  return ClassifierFor(id);
}

bool PrototypeStabilityModel::UsesPooled(int id) const { return &ClassifierFor(id) == &pooled_; }

std::vector<PrototypeStabilityInfo> PrototypeStabilityModel::prototypes() const {
  std::vector<PrototypeStabilityInfo> out;
  for (const auto& [id, e] : entries_) out.push_back(e.info);
  return out;
}

nlohmann::json PrototypeStabilityModel::ToJson() const {
  nlohmann::json protos = nlohmann::json::array();
  for (const auto& [id, e] : entries_) {
    protos.push_back(
        {{"id", id},
         {"num_examples", e.info.num_examples},
         {"num_stable", e.info.num_stable},
         {"uses_pooled", e.info.uses_pooled},
         {"classifier", e.classifier ? e.classifier->klr().ToJson() : nlohmann::json()}});
  }
  return {{"format", kFormat},
          {"version", kFormatVersion},
          {"feature_dim", feature_dim()},
          {"features", features().ToJson()},
          {"settings", settings_json_},
          {"pooled", pooled_.klr().ToJson()},
          {"prototypes", protos}};
}

PrototypeStabilityModel PrototypeStabilityModel::FromJson(const nlohmann::json& j,
                                                          const std::string& where) {
  using namespace internal;
  const auto& format = Field(j, "format", where);
  if (format != kFormat)
    FieldError(where, "format", "expected \"" + std::string(kFormat) + "\", got " + format.dump());
  const long long version = Integer(j, "version", where);
  if (version != kFormatVersion && version != 1) {
    FieldError(where, "version",
               "unsupported version " + std::to_string(version) +
                   " (this program reads versions 1 to " + std::to_string(kFormatVersion) + ")");
  }
  const long long d = Integer(j, "feature_dim", where);
  const TactileFeatureMap features =
      version == 1 ? TactileFeatureMap()
                   : TactileFeatureMap::FromJson(Field(j, "features", where), where + ": features");
  if (features.input_dim() >= 0 && features.input_dim() != d)
    FieldError(where, "features",
               "expects " + std::to_string(features.input_dim()) + " features, feature_dim is " +
                   std::to_string(d));
  // Each classifier reads phi(x): its own dimension is the map's output (x's for the identity).
  const long long klr_dim = features.output_dim() >= 0 ? features.output_dim() : d;
  PrototypeStabilityModel model(FeatureClassifier(
      features, KlrClassifier::FromJson(Field(j, "pooled", where), where + ": pooled")));
  if (model.pooled_.klr().feature_dim() != klr_dim)
    FieldError(where, "pooled.feature_dim",
               "differs from the feature map's " + std::to_string(klr_dim));
  model.settings_json_ = Field(j, "settings", where);
  const auto& protos = Field(j, "prototypes", where);
  if (!protos.is_array()) FieldError(where, "prototypes", "expected an array");
  for (std::size_t i = 0; i < protos.size(); ++i) {
    const std::string w = where + ": prototypes[" + std::to_string(i) + "]";
    Entry e;
    e.info.id = static_cast<int>(Integer(protos[i], "id", w));
    e.info.num_examples = static_cast<int>(Integer(protos[i], "num_examples", w));
    e.info.num_stable = static_cast<int>(Integer(protos[i], "num_stable", w));
    e.info.uses_pooled = Boolean(protos[i], "uses_pooled", w);
    const auto& c = Field(protos[i], "classifier", w);
    if (c.is_null() != e.info.uses_pooled)
      FieldError(w, "classifier", "must be null exactly when uses_pooled is true");
    if (!c.is_null()) {
      e.classifier.emplace(features, KlrClassifier::FromJson(c, w + ": classifier"));
      if (e.classifier->klr().feature_dim() != klr_dim)
        FieldError(w, "classifier.feature_dim",
                   "differs from the feature map's " + std::to_string(klr_dim));
    }
    const int id = e.info.id;
    if (!model.entries_.emplace(id, std::move(e)).second)
      FieldError(w, "id", "duplicate prototype id " + std::to_string(id));
  }
  return model;
}

void PrototypeStabilityModel::Save(const std::filesystem::path& path) const {
  WriteFileAtomically(path, ToJson().dump() + "\n");
}

PrototypeStabilityModel PrototypeStabilityModel::Load(const std::filesystem::path& path) {
  return FromJson(ReadJsonFile(path), path.string());
}

}  // namespace grasp
