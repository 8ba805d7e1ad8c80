#include "grasp/stability/prototype_stability_model.h"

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
  if (s.min_examples < 1 || s.min_per_class < 0) {
    throw std::invalid_argument(fn + ": min_examples = " + std::to_string(s.min_examples) +
                                ", min_per_class = " + std::to_string(s.min_per_class) +
                                " (need min_examples >= 1, min_per_class >= 0)");
  }
}

KlrClassifier TrainOn(const std::vector<StabilitySample>& samples, const std::vector<int>& rows,
                      KlrTrainingSettings settings, std::uint64_t seed) {
  Eigen::MatrixXd X(static_cast<Eigen::Index>(rows.size()), samples[0].x.size());
  std::vector<bool> stable(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& s = samples[static_cast<std::size_t>(rows[r])];
    X.row(static_cast<Eigen::Index>(r)) = s.x.transpose();
    stable[r] = s.stable;
  }
  settings.fit.seed = seed;
  return KlrClassifier::Train(X, stable, settings);
}

}  // namespace

nlohmann::json SettingsToJson(const PrototypeStabilitySettings& s) {
  return {{"kernel_widths", s.klr.kernel_widths},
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
  PrototypeStabilityModel model(TrainOn(samples, all, s.klr, DeriveSeed(s.seed, "klr-pooled", 0)));
  model.settings_json_ = SettingsToJson(s);
  for (const auto& [id, rows] : rows_of) {
    Entry e;
    e.info.id = id;
    e.info.num_examples = static_cast<int>(rows.size());
    for (int r : rows) e.info.num_stable += samples[static_cast<std::size_t>(r)].stable ? 1 : 0;
    const int minority = std::min(e.info.num_stable, e.info.num_examples - e.info.num_stable);
    e.info.uses_pooled = e.info.num_examples < s.min_examples || minority < s.min_per_class;
    if (!e.info.uses_pooled) {
      e.classifier = TrainOn(samples, rows, s.klr,
                             DeriveSeed(s.seed, "klr-prototype", static_cast<std::uint64_t>(id)));
    }
    model.entries_.emplace(id, std::move(e));
  }
  return model;
}

const KlrClassifier& PrototypeStabilityModel::ClassifierFor(int id) const {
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
    protos.push_back({{"id", id},
                      {"num_examples", e.info.num_examples},
                      {"num_stable", e.info.num_stable},
                      {"uses_pooled", e.info.uses_pooled},
                      {"classifier", e.classifier ? e.classifier->ToJson() : nlohmann::json()}});
  }
  return {
      {"format", kFormat},          {"version", kFormatVersion},  {"feature_dim", feature_dim()},
      {"settings", settings_json_}, {"pooled", pooled_.ToJson()}, {"prototypes", protos}};
}

PrototypeStabilityModel PrototypeStabilityModel::FromJson(const nlohmann::json& j,
                                                          const std::string& where) {
  using namespace internal;
  const auto& format = Field(j, "format", where);
  if (format != kFormat)
    FieldError(where, "format", "expected \"" + std::string(kFormat) + "\", got " + format.dump());
  const long long version = Integer(j, "version", where);
  if (version != kFormatVersion) {
    FieldError(where, "version",
               "unsupported version " + std::to_string(version) + " (this program reads version " +
                   std::to_string(kFormatVersion) + ")");
  }
  const long long d = Integer(j, "feature_dim", where);
  PrototypeStabilityModel model(
      KlrClassifier::FromJson(Field(j, "pooled", where), where + ": pooled"));
  if (model.pooled_.feature_dim() != d)
    FieldError(where, "pooled.feature_dim", "differs from feature_dim " + std::to_string(d));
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
      e.classifier = KlrClassifier::FromJson(c, w + ": classifier");
      if (e.classifier->feature_dim() != d)
        FieldError(w, "classifier.feature_dim", "differs from feature_dim " + std::to_string(d));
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
