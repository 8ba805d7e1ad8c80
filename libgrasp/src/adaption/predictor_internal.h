#pragma once
// Pieces shared by TactilePredictor and NaivePredictor (not part of the public API): the pad
// shift geometry, the variance-by-level table, JSON helpers and the atomic file write.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "grasp/adaption/reading_predictor.h"

namespace grasp::internal {

/// What the shifted image says about one taxel of the next reading.
struct CellShift {
  double known = 0.0;    ///< bilinear value of the current image at the nearest in-grid point
  double outside = 0.0;  ///< how far the source point lies outside the grid [taxels], in [0, 1]
};

/// The hand's translation p_H expressed in pad frame P (X_HP: pad in hand). Components below
/// kRoundOffM are set to 0 so that a rotation's round-off does not turn an in-plane action into
/// a tiny normal one.
Eigen::Vector3d DisplacementInPad(const Eigen::Isometry3d& X_HP, const Eigen::Vector3d& p_H);
inline constexpr double kRoundOffM = 1e-12;

/// Image shift of one pad for a hand displacement d_P (frame P): taxel (r, c) of the next image
/// sees what the current image has at (r + d_P.y / pitch, c + d_P.x / pitch) (the object does not
/// move, so it moves by -d_P relative to the pad). Shifts within kSnapTaxels of an integer are
/// rounded so that an integer shift copies values exactly. Fills `cells` (row-major).
void ShiftPad(const Eigen::MatrixXd& pad, const Eigen::Vector3d& d_P, double pitch_m,
              std::vector<CellShift>& cells);
inline constexpr double kSnapTaxels = 1e-9;

/// A variance that depends on the predicted level of a taxel (its mean in [0, 1]), learned as the
/// mean squared residual per level bin, shrunk toward the pooled value (prior_samples pseudo
/// counts) and floored at min_variance.
class VarianceByLevel {
 public:
  VarianceByLevel() = default;
  VarianceByLevel(int num_bins, double prior_samples, double min_variance);
  void Add(double level, double squared_residual);
  /// Turns the sums into variances; throws InputError if nothing was added.
  void Finish(const std::string& what);
  double operator()(double level) const;
  const Eigen::VectorXd& variances() const { return variances_; }
  static VarianceByLevel FromVariances(const Eigen::VectorXd& variances);

 private:
  int Bin(double level) const;
  Eigen::VectorXd sums_, counts_, variances_;
  double prior_samples_ = 0.0;
  double min_variance_ = 0.0;
};

/// Proprioception model delta = C [1, p_H] + noise (C: P x 4), least squares; with
/// `use_action` false, C is zero (the naive model) and only the noise variance is learned.
struct ProprioceptionModel {
  Eigen::MatrixXd coefficients;  ///< P x 4
  Eigen::VectorXd variance;      ///< P
  static ProprioceptionModel Fit(const std::vector<Transition>& data, int size, bool use_action,
                                 double min_variance);
  Eigen::VectorXd Mean(const Eigen::VectorXd& current, const Eigen::Vector3d& p_H) const;
};

/// Throws std::invalid_argument naming the transition and reading if any transition does not
/// have `layout`, or if `data` is empty.
void CheckTransitions(const std::vector<Transition>& data, const TactileLayout& layout);

nlohmann::json VectorToJson(const Eigen::VectorXd& v);
/// Reads an array of `size` finite numbers (size < 0: any size); throws InputError naming `what`.
Eigen::VectorXd VectorFromJson(const nlohmann::json& j, int size, const std::string& what);
/// Throws InputError("<what>: ...") if the variances are not all finite and > 0.
void CheckVariances(const Eigen::VectorXd& v, const std::string& what);
/// Throws InputError unless j["format"] == format and j["version"] == version.
void CheckFormat(const nlohmann::json& j, const std::string& format, int version,
                 const std::string& source);

}  // namespace grasp::internal
