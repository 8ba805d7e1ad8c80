#pragma once
/// @file
/// The shift predictor g(x_n, alpha): our answer to the paper's missing section III-D
/// (docs/prediction.md has the derivation and the decisions).
///
/// The object is assumed not to move. For pad k with pose X_HP[k] (from the hand's kinematics at
/// x_n), the hand translation p_H becomes d_P = R_HP^T p_H in the pad frame. Relative to the pad
/// the object moves by -d_P, so taxel (r, c) of the next image sees what the current image has at
/// (r + d_P.y / pitch, c + d_P.x / pitch) (bilinear between taxels). Per taxel:
///
///   known part:    m_k = clamp(s (1 + k_n d_P.z), 0, 1),   variance v(m_k)
///   entering part: m_e = clamp(a + b e, 0, 1),             variance v_e
///
/// where s is the interpolated current value, k_n the learned normal-pressure gain [1/m], v(.)
/// a learned variance per predicted level, e the nearest in-grid value of the current image (the
/// edge the cell enters next to) and (a, b, v_e) the learned entering-cell regression. A cell
/// whose source point lies u in [0, 1] taxels outside the grid is the mixture (1-u) known + u
/// entering: mean (1-u) m_k + u m_e, variance (1-u) v(m_k) + u v_e + u (1-u) (m_k - m_e)^2.
/// Proprioception: x' = x + C [1, p_H] with per-joint residual variance, C by least squares.
///
/// Contact loss: an action may push or roll the object out of the grasp, which no model of a
/// still object predicts. So each prediction also carries p_contact_lost for its action: of the
/// training transitions of that action that started with a pad in contact, the fraction that
/// ended with none, by Laplace's rule (lost + 1) / (transitions + 2); an action name absent from
/// the training data gets the rate over all actions.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "grasp/adaption/reading_predictor.h"

namespace grasp {

/// Training settings shared by TactilePredictor and NaivePredictor.
struct PredictorSettings {
  int num_variance_bins = 10;       ///< bins of the predicted taxel level over [0, 1]
  double prior_samples = 20.0;      ///< pseudo-counts pulling a bin's variance to the pooled one
  double min_variance = 1e-6;       ///< floor of every learned variance [normalised units^2]
  int min_entering_cells = 10;      ///< fewer fully entering cells in the data: InputError
  double contact_threshold = 0.02;  ///< a pad is in contact if a taxel exceeds this (as the
                                    ///< adapter's), for the contact-loss counts

  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// The entering-cell distribution: value ~ N(intercept + slope * edge, variance).
struct EnteringModel {
  double intercept = 0.0;  ///< mean of an entering cell next to an empty edge
  double slope = 0.0;      ///< dependence on the nearest in-grid value of the current image
  double variance = 1.0;   ///< residual variance
};

/// Training transitions of one action that started in contact, and how many lost it.
struct ContactLossCount {
  int transitions = 0;
  int lost = 0;
  /// (lost + 1) / (transitions + 2).
  double Probability() const { return (lost + 1.0) / (transitions + 2.0); }
};

/// The shift predictor; immutable after Train/Load, thread-safe.
class TactilePredictor final : public ReadingPredictor {
 public:
  /// Learns k_n, the entering model, the variances and the proprioception model from
  /// transitions collected on training objects. Throws std::invalid_argument if a transition
  /// does not have `layout` or the settings are bad, InputError if the data has fewer than
  /// settings.min_entering_cells fully entering cells.
  static TactilePredictor Train(const TactileLayout& layout, const std::vector<Transition>& data,
                                const PredictorSettings& settings = {});

  ReadingPrediction Predict(const TactileReading& current, const Action& action) const override;
  const TactileLayout& layout() const override { return layout_; }
  std::string name() const override { return "shift"; }

  /// Relative pressure change per metre of pad motion along its normal z_P [1/m].
  double normal_gain_per_m() const { return normal_gain_per_m_; }
  const EnteringModel& entering() const { return entering_; }
  /// Learned variance of a known cell predicted at `level` in [0, 1].
  double TaxelVariance(double level) const;
  /// Learned variance per level bin (bin b covers [b, b+1) / num_bins).
  const Eigen::VectorXd& taxel_variance_by_level() const { return taxel_variance_; }
  /// P x 4 matrix C of delta proprioception = C [1, p_H].
  const Eigen::MatrixXd& proprioception_coefficients() const { return proprio_coefficients_; }
  const Eigen::VectorXd& proprioception_variance() const { return proprio_variance_; }
  /// p_contact_lost of a prediction for the action named `action_name`.
  double ContactLossProbability(const std::string& action_name) const;
  /// Contact-loss counts by action name.
  const std::map<std::string, ContactLossCount>& contact_loss() const { return contact_loss_; }

  /// Versioned JSON ({"format": "grasp.tactile_predictor", "version": kVersion, ...}).
  nlohmann::json ToJson() const;
  /// Throws InputError naming `source` and the field on a malformed or wrong-version model.
  static TactilePredictor FromJson(const nlohmann::json& j, const std::string& source);
  /// Writes atomically (temporary file + rename); throws InputError naming the path.
  void Save(const std::filesystem::path& path) const;
  /// Throws InputError naming the path on a missing, corrupt or wrong-version file.
  static TactilePredictor Load(const std::filesystem::path& path);

  static constexpr const char* kFormat = "grasp.tactile_predictor";
  static constexpr int kVersion = 2;  ///< 2: contact-loss counts

 private:
  TactilePredictor() = default;

  TactileLayout layout_;
  double normal_gain_per_m_ = 0.0;
  EnteringModel entering_;
  Eigen::VectorXd taxel_variance_;
  Eigen::MatrixXd proprio_coefficients_;
  Eigen::VectorXd proprio_variance_;
  std::map<std::string, ContactLossCount> contact_loss_;
};

void to_json(nlohmann::json& j, const PredictorSettings& settings);

}  // namespace grasp
