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
/// Inputs: every classifier sees phi(x), the settings' TactileFeatureMap of the raw reading x
/// (tactile_features.h); ForPrototype returns a StabilityEstimator of the raw x, so the adapter
/// and the predictors stay in the reading's space. Folds: when every sample names its group (the
/// object), cross-validation holds out whole objects (KlrClassifier::Train).
///
/// Seeds: the classifier of prototype rho is trained with seed DeriveSeed(seed, "klr-prototype",
/// rho), the pooled one with DeriveSeed(seed, "klr-pooled", 0) (the seed in settings.klr.fit is
/// replaced), so results do not depend on the order of the samples' prototypes.
///
/// File format (JSON, versioned): {"format": "grasp.prototype_stability_model", "version": 2,
/// "feature_dim" (of x), "features": <TactileFeatureMap>, "settings", "pooled": <classifier>,
/// "prototypes": [{"id", "num_examples", "num_stable", "uses_pooled", "classifier": <classifier> |
/// null}, ...]}. Doubles are written in shortest round-trip form, so probabilities after Load are
/// bit-identical to those before Save. Version 1 files (before the feature maps) load as raw
/// taxels.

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
#include "grasp/tactile/tactile_features.h"

namespace grasp {

/// One training example: the prototype the planner used, the reading x (after closing, before
/// lifting: TactileReading::ToFeatureVector()) and the lift-test label.
struct StabilitySample {
  int prototype_id = 0;
  Eigen::VectorXd x;
  bool stable = false;
  std::string group;  ///< the object grasped; empty when unknown (then the folds are stratified)
};

/// A KLR classifier of phi(x): p(stable | x) = klr(phi(x)). Immutable and thread-safe.
class FeatureClassifier final : public StabilityEstimator {
 public:
  FeatureClassifier(TactileFeatureMap features, KlrClassifier klr)
      : features_(std::move(features)), klr_(std::move(klr)) {}
  /// Throws std::invalid_argument if x has the wrong size or a non-finite entry.
  double ProbabilityStable(const Eigen::VectorXd& x) const override {
    return klr_.ProbabilityStable(features_(x));
  }
  int feature_dim() const override {
    return features_.input_dim() >= 0 ? features_.input_dim() : klr_.feature_dim();
  }
  const TactileFeatureMap& features() const { return features_; }
  const KlrClassifier& klr() const { return klr_; }

 private:
  TactileFeatureMap features_;
  KlrClassifier klr_;
};

/// Settings of PrototypeStabilityModel::Train.
struct PrototypeStabilitySettings {
  KlrTrainingSettings klr;     ///< grid, folds, import points, Newton options of every classifier
  TactileFeatureMap features;  ///< phi, the classifiers' inputs (default: x itself)
  int min_examples = 30;       ///< a prototype needs at least this many examples for its own model
  int min_per_class = 5;       ///< ... and at least this many of each class
  std::uint64_t seed = 1;      ///< base seed (CV folds, import points)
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
  static constexpr int kFormatVersion = 2;  ///< 2: the feature map

  /// Trains the pooled classifier and one per prototype that passes the rule. Throws
  /// std::invalid_argument on no samples, feature vectors of differing sizes (naming the sample
  /// index), non-finite features, or bad settings.
  static PrototypeStabilityModel Train(const std::vector<StabilitySample>& samples,
                                       const PrototypeStabilitySettings& settings);

  /// The classifier to use for prototype `id`: its own, or the pooled one (see the rule above).
  const StabilityEstimator& ForPrototype(int id) const;
  /// The same, as the concrete type.
  const FeatureClassifier& ClassifierFor(int id) const;
  /// True when ForPrototype(id) is the pooled classifier.
  bool UsesPooled(int id) const;
  const FeatureClassifier& pooled() const { return pooled_; }
  const TactileFeatureMap& features() const { return pooled_.features(); }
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
    std::optional<FeatureClassifier> classifier;  // empty when the pooled one is used
  };
  explicit PrototypeStabilityModel(FeatureClassifier pooled) : pooled_(std::move(pooled)) {}

  FeatureClassifier pooled_;
  std::map<int, Entry> entries_;
  nlohmann::json settings_json_;
};

/// JSON of the settings (recorded in the model file).
nlohmann::json SettingsToJson(const PrototypeStabilitySettings& settings);

}  // namespace grasp
