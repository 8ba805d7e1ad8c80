#pragma once
/// @file
/// The residual predictor g(x_n, alpha): the shift model's mean plus the real residuals of the
/// training transitions whose contact sat where the current one sits (docs/prediction.md).
///
/// Training: a TactilePredictor (the shift model) is trained on all transitions. For each
/// transition i that started with a pad in contact it stores
///   - the residual r_i = x_after - mu_shift(before_i, alpha_i) in ToFeatureVector's space,
///   - lost_i: no taxel of any pad above the contact threshold afterwards,
///   - the descriptor d_i = Describe(before_i, alpha_i) (where the contact sits on the pads and
///     where the action moves it).
/// Prediction for (x_n, alpha): the k nearest stored transitions by the standardised descriptor
/// (those of alpha's name if it has at least k, else all), ties broken by index. The kept ones
/// (not lost) give the draws x_j = clamp(mu_shift(x_n, alpha) + r_j) (taxels to [0, 1]); the
/// prediction is their empirical distribution (ReadingPrediction::draws), mean and variance
/// their moments (variance floored at min_variance). With L of the k lost,
///   p_contact_lost = (L + w q) / (k + w),   q = (lost + 1) / (transitions + 2) over all stored,
/// so contact loss follows where the contact sits on the pad, shrunk toward the global rate
/// with w pseudo-counts. If all k were lost, the one draw is mu_shift itself.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "grasp/adaption/reading_predictor.h"
#include "grasp/adaption/tactile_predictor.h"

namespace grasp {

/// Settings of the neighbour search and the contact-loss smoothing.
struct ResidualPredictorSettings {
  // Defaults chosen on held-out training transitions (docs/prediction.md).
  int num_neighbours = 20;         ///< k
  double loss_prior_weight = 8.0;  ///< w, pseudo-counts toward the global contact-loss rate

  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// One stored training transition.
struct ResidualEntry {
  std::string action;          ///< the action's name
  bool lost = false;           ///< contact lost afterwards
  Eigen::VectorXd descriptor;  ///< Describe(before, action), not standardised
  Eigen::VectorXd residual;    ///< x_after - mu_shift (feature_dim); empty when lost
};

/// The residual predictor; immutable after Train/Load, thread-safe.
class ResidualPredictor final : public ReadingPredictor {
 public:
  /// Trains the shift model with `shift_settings` (whose contact_threshold also defines contact
  /// here) and stores the residuals. Throws std::invalid_argument for a transition without
  /// `layout` or bad settings, InputError if the shift model cannot be trained or no transition
  /// started in contact.
  static ResidualPredictor Train(const TactileLayout& layout, const std::vector<Transition>& data,
                                 const PredictorSettings& shift_settings = {},
                                 const ResidualPredictorSettings& settings = {});

  ReadingPrediction Predict(const TactileReading& current, const Action& action) const override;
  const TactileLayout& layout() const override { return shift_.layout(); }
  std::string name() const override { return "residual"; }

  /// Where the contact of `reading` sits and where `action` moves it: per pad k, 7 values
  ///   [sum of taxels, share of taxels above `threshold`, share of the pressure on border
  ///    taxels, centroid x_P, centroid y_P [m], and after the move (centroid - d_P) the distance
  ///    to the nearer pad edge along x_P and along y_P [m] (negative: beyond the edge)],
  /// with d_P = R_HP^T p_H; a pad without pressure has centroid 0. Length 7 num_pads.
  static Eigen::VectorXd Describe(const TactileReading& reading, const Action& action,
                                  const TactileLayout& layout, double threshold);
  static constexpr int kDescriptorPerPad = 7;

  const TactilePredictor& shift() const { return shift_; }
  const ResidualPredictorSettings& settings() const { return settings_; }
  double contact_threshold() const { return contact_threshold_; }
  const std::vector<ResidualEntry>& entries() const { return entries_; }
  /// (lost + 1) / (entries + 2) over all stored transitions.
  double GlobalContactLossRate() const;

  /// Versioned JSON ({"format": "grasp.residual_predictor", "version": kVersion, ...}), with the
  /// shift model embedded.
  nlohmann::json ToJson() const;
  /// Throws InputError naming `source` and the field on a malformed or wrong-version model.
  static ResidualPredictor FromJson(const nlohmann::json& j, const std::string& source);
  /// Writes atomically (temporary file + rename); throws InputError naming the path.
  void Save(const std::filesystem::path& path) const;
  /// Throws InputError naming the path on a missing, corrupt or wrong-version file.
  static ResidualPredictor Load(const std::filesystem::path& path);

  static constexpr const char* kFormat = "grasp.residual_predictor";
  static constexpr int kVersion = 1;

 private:
  explicit ResidualPredictor(TactilePredictor shift) : shift_(std::move(shift)) {}
  // Standardisation of the descriptors (mean, scale over the entries).
  void Finish();

  TactilePredictor shift_;
  ResidualPredictorSettings settings_;
  double contact_threshold_ = 0.02;
  double min_variance_ = 1e-6;
  std::vector<ResidualEntry> entries_;
  Eigen::VectorXd descriptor_mean_, descriptor_scale_;
  Eigen::MatrixXd
      standardized_;  // derived in Finish: column i is entry i's standardised descriptor
};

void to_json(nlohmann::json& j, const ResidualPredictorSettings& settings);

}  // namespace grasp
