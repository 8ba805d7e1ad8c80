#pragma once
/// @file
/// The stability model of the whole planner: one KlrClassifier per grasp prototype rho (the
/// paper's p_rho(stable | x)) plus a pooled classifier trained on the examples of all prototypes.
///
/// Rule for the pooled model: prototype rho gets its own classifier only if it has at least
/// `min_examples` training examples AND at least `min_per_class` of each class (stable and
/// unstable); otherwise, and for a prototype id never seen in training, ForPrototype returns the
/// pooled classifier. A per-prototype classifier on a handful of grasps, or on one class only,
/// would be a constant or an over-fitted guess; the pooled one has seen every shape.
///
/// Seeds: the classifier of prototype rho is trained with seed DeriveSeed(seed, "klr-prototype",
/// rho), the pooled one with DeriveSeed(seed, "klr-pooled", 0) (the seed in settings.klr.fit is
/// replaced), so results do not depend on the order of the samples' prototypes.
///
/// File format (JSON, versioned): {"format": "grasp.prototype_stability_model", "version": 1,
/// "feature_dim", "settings", "pooled": <classifier>, "prototypes": [{"id", "num_examples",
/// "num_stable", "uses_pooled", "classifier": <classifier> | null}, ...]}. Doubles are written in
/// shortest round-trip form, so probabilities after Load are bit-identical to those before Save.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "grasp/stability/klr_classifier.h"
#include "grasp/stability/stability_estimator.h"

namespace grasp {

/// One training example: the prototype the planner used, the reading x (after closing, before
/// lifting: TactileReading::ToFeatureVector()) and the lift-test label.
struct StabilitySample {
  int prototype_id = 0;
  Eigen::VectorXd x;
  bool stable = false;
};

/// Settings of PrototypeStabilityModel::Train.
struct PrototypeStabilitySettings {
  KlrTrainingSettings klr;  ///< grid, folds, import points, Newton options of every classifier
  int min_examples = 30;    ///< a prototype needs at least this many examples for its own model
  int min_per_class = 5;    ///< ... and at least this many of each class
  std::uint64_t seed = 1;   ///< base seed (CV folds, import points)
};

/// What the model knows about one prototype seen in training.
struct PrototypeStabilityInfo {
  int id = 0;
  int num_examples = 0;
  int num_stable = 0;
  bool uses_pooled = true;  ///< true when the rule sent it to the pooled classifier
};

/// Per-prototype KLR classifiers with a pooled fallback; immutable and thread-safe once built.
class PrototypeStabilityModel {
 public:
  /// File format version written by Save and accepted by Load.
  static constexpr int kFormatVersion = 1;

  /// Trains the pooled classifier and one per prototype that passes the rule. Throws
  /// std::invalid_argument on no samples, feature vectors of differing sizes (naming the sample
  /// index), non-finite features, or bad settings.
  static PrototypeStabilityModel Train(const std::vector<StabilitySample>& samples,
                                       const PrototypeStabilitySettings& settings);

  /// The classifier to use for prototype `id`: its own, or the pooled one (see the rule above).
  const StabilityEstimator& ForPrototype(int id) const;
  /// The same, as the concrete type.
  const KlrClassifier& ClassifierFor(int id) const;
  /// True when ForPrototype(id) is the pooled classifier.
  bool UsesPooled(int id) const;
  const KlrClassifier& pooled() const { return pooled_; }
  /// The prototypes seen in training, by increasing id.
  std::vector<PrototypeStabilityInfo> prototypes() const;
  int feature_dim() const { return pooled_.feature_dim(); }
  /// The settings used in training, as JSON (for the record).
  const nlohmann::json& settings_json() const { return settings_json_; }

  /// JSON form (see the file comment).
  nlohmann::json ToJson() const;
  /// Inverse of ToJson; `where` names the source in error messages (e.g. the file name). Throws
  /// InputError naming `where` and the field on a wrong format/version or a malformed field.
  static PrototypeStabilityModel FromJson(const nlohmann::json& j, const std::string& where);

  /// Writes the model atomically (temp file + rename). Throws InputError naming the file.
  void Save(const std::filesystem::path& path) const;
  /// Reads a model written by Save. Throws InputError naming the file on a missing, truncated or
  /// corrupt file, a wrong format or version, or a malformed field.
  static PrototypeStabilityModel Load(const std::filesystem::path& path);

 private:
  struct Entry {
    PrototypeStabilityInfo info;
    std::optional<KlrClassifier> classifier;  // empty when the pooled one is used
  };
  explicit PrototypeStabilityModel(KlrClassifier pooled) : pooled_(std::move(pooled)) {}

  KlrClassifier pooled_;
  std::map<int, Entry> entries_;
  nlohmann::json settings_json_;
};

/// JSON of the settings (recorded in the model file).
nlohmann::json SettingsToJson(const PrototypeStabilitySettings& settings);

}  // namespace grasp
