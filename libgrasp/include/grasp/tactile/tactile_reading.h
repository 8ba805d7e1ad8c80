#pragma once
/// @file
/// One tactile + proprioceptive reading of the hand: the input x of every classifier and predictor.
///
/// Frames (docs/conventions.md):
/// - H, the hand frame: origin at the palm centre; z_H is the approach axis (palm toward object);
///   x_H is the closing axis (finger 0 sits at +x, finger 1 at -x); y_H = z_H x x_H is the axis
///   perpendicular to the approach axis and to the pad normals.
/// - P, a pad frame: origin at the centre of the sensing surface; z_P is the pad's outward normal
///   (into the grasp); x_P runs along the finger from its base toward its tip; y_P = z_P x x_P.
/// Taxel (r, c) of a rows x cols pad sits at p_P = ((c - (cols-1)/2) pitch, (r - (rows-1)/2) pitch,
/// 0): columns run along x_P (the finger's length), rows along y_P.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

namespace grasp {

/// Shape of a reading: how many pads, their taxel grids and the proprioception size.
struct TactileLayout {
  int num_pads = 2;            ///< number of pads
  int rows = 6;                ///< taxel rows per pad (along y_P)
  int cols = 14;               ///< taxel columns per pad (along x_P)
  double pitch_m = 0.0034;     ///< centre-to-centre taxel distance [m]
  int num_proprioception = 0;  ///< length of the proprioception vector

  int taxels_per_pad() const { return rows * cols; }
  /// Length of the flattened feature vector x.
  int feature_dim() const { return num_pads * taxels_per_pad() + num_proprioception; }
  /// Throws std::invalid_argument naming the bad field.
  void Validate() const;
  bool operator==(const TactileLayout&) const = default;
};

/// One reading. `pads[k](r, c)` is taxel (r, c) of pad k, normalised to [0, 1] (the 12-bit count
/// divided by 4095: 1 is saturation). `X_HP[k]` is pad k's frame in the hand frame as the robot's
/// forward kinematics computes it from the measured joint angles (not ground truth of the object).
/// `proprioception` holds the hand's joint positions [rad], actuator position and opening [m], in
/// the order the hand's description declares (sim::HandProprioceptionNames()).
struct TactileReading {
  std::vector<Eigen::MatrixXd> pads;
  std::vector<Eigen::Isometry3d> X_HP;
  Eigen::VectorXd proprioception;

  /// An all-zero reading of the given layout with identity pad poses.
  static TactileReading Zero(const TactileLayout& layout);

  /// The layout this reading has; `pitch_m` cannot be read from data and is copied from `pitch_m`.
  TactileLayout layout(double pitch_m = 0.0034) const;

  /// The feature vector x: pad 0 row-major (index r * cols + c), then pad 1, ..., then
  /// proprioception. Pad poses are not part of x.
  Eigen::VectorXd ToFeatureVector() const;

  /// Inverse of ToFeatureVector (pad poses set to identity).
  /// Throws std::invalid_argument if `x.size() != layout.feature_dim()`.
  static TactileReading FromFeatureVector(const Eigen::VectorXd& x, const TactileLayout& layout);

  /// Sum of all taxels of pad k (normalised units).
  double PadSum(int k) const;
  /// True when every pad has at least one taxel above `threshold`.
  bool AllPadsInContact(double threshold) const;
  /// True when at least one pad has a taxel above `threshold`.
  bool AnyPadInContact(double threshold) const;
};

/// The one definition of a grasp that touches with its pads (the "touching" grasps of the
/// summaries, the training report and trial_stats.py): some pad's sum of taxels is above 0.
/// Taxel values are >= 0, so this is exactly "some taxel of some pad reads above 0"; the sums
/// are what a trial line keeps (`initial.pad_sums`).
bool TouchesWithPads(const std::vector<double>& pad_sums);
/// TouchesWithPads of the reading's pad sums.
bool TouchesWithPads(const TactileReading& reading);

/// JSON round trip (exact for doubles: nlohmann writes shortest round-trip representation).
void to_json(nlohmann::json& j, const TactileReading& reading);
void from_json(const nlohmann::json& j, TactileReading& reading);
void to_json(nlohmann::json& j, const TactileLayout& layout);
void from_json(const nlohmann::json& j, TactileLayout& layout);

/// Pose <-> JSON as {"p": [x, y, z], "q": [w, x, y, z]}.
nlohmann::json PoseToJson(const Eigen::Isometry3d& X);
/// Throws InputError if the object is malformed (wrong sizes, non-finite values, zero quaternion).
Eigen::Isometry3d PoseFromJson(const nlohmann::json& j);

}  // namespace grasp
