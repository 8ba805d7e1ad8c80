#pragma once
/// @file
/// The naive baseline of g(x_n, alpha): the next reading equals the current one, whatever the
/// action. Its variances are learned the same way as TactilePredictor's (per predicted taxel
/// level, per proprioception entry) so both can be compared by likelihood on the same data.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "grasp/adaption/reading_predictor.h"
#include "grasp/adaption/tactile_predictor.h"

namespace grasp {

/// Mean x_{n+1} = x_n; immutable after Train/Load, thread-safe.
class NaivePredictor final : public ReadingPredictor {
 public:
  /// Learns the variances from transitions. Throws std::invalid_argument if a transition does
  /// not have `layout` or the settings are bad.
  static NaivePredictor Train(const TactileLayout& layout, const std::vector<Transition>& data,
                              const PredictorSettings& settings = {});

  ReadingPrediction Predict(const TactileReading& current, const Action& action) const override;
  const TactileLayout& layout() const override { return layout_; }
  std::string name() const override { return "naive"; }

  /// Learned variance of a taxel whose current value is `level`.
  double TaxelVariance(double level) const;
  const Eigen::VectorXd& taxel_variance_by_level() const { return taxel_variance_; }
  const Eigen::VectorXd& proprioception_variance() const { return proprio_variance_; }

  /// Versioned JSON ({"format": "grasp.naive_predictor", "version": 1, ...}).
  nlohmann::json ToJson() const;
  /// Throws InputError naming `source` and the field.
  static NaivePredictor FromJson(const nlohmann::json& j, const std::string& source);
  /// Atomic write; throws InputError naming the path.
  void Save(const std::filesystem::path& path) const;
  /// Throws InputError naming the path.
  static NaivePredictor Load(const std::filesystem::path& path);

  static constexpr const char* kFormat = "grasp.naive_predictor";
  static constexpr int kVersion = 1;

 private:
  NaivePredictor() = default;

  TactileLayout layout_;
  Eigen::VectorXd taxel_variance_;
  Eigen::VectorXd proprio_variance_;
};

}  // namespace grasp
