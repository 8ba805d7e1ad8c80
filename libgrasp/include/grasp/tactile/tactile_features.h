#pragma once
/// @file
/// The inputs of the stability classifier: the raw reading, or a low-dimensional description of
/// each pad's contact that carries over to objects never trained on (docs/stability.md).
///
/// Raw taxels: x itself (TactileReading::ToFeatureVector order). Every taxel is a feature, so a
/// taxel that training rarely saw pressed dominates the distance of a test reading that presses
/// it, and the RBF classifier falls back to its bias.
///
/// Pad summary: for every pad k, from its taxel values v(r, c) in [0, 1] at the pad-frame
/// positions (x_c, y_r) of tactile_reading.h, and the contact threshold t:
///
///   total     sum v                                  (the normal force, in normalised units)
///   area      #{v > t} / (rows cols)                  (the share of the pad in contact)
///   peak      max v
///   cx, cy    sum v (x, y) / total                    (the pressure centroid [m]; 0 if total = 0)
///   major, minor  the square roots of the eigenvalues of the pressure-weighted covariance of
///             (x, y) about the centroid [m], major >= minor
///   axis_cos, axis_sin  (cos 2 theta, sin 2 theta) (major - minor) / (major + minor): the
///             principal axis angle theta to x_P, weighted by how elongated the contact is (so
///             the feature is continuous where the angle is undefined)
///   edge      the share of the total on the taxels of the grid's border
///   contact   1 if some v > t, else 0
///
/// then the proprioception as it is. 11 features per pad: 22 + proprioception for the hand's two
/// pads, against 168 + proprioception raw ones.
///
/// Context: a map may name features that follow the reading in its input (e.g. the shape context
/// of perception/object_shape.h, appended with WithContext); they pass through unchanged after
/// the reading's features.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "grasp/tactile/tactile_reading.h"

namespace grasp {

/// Which inputs the classifier sees.
enum class TactileFeatureSet { kRawTaxels, kPadSummary };
/// "raw_taxels", "pad_summary".
std::string ToString(TactileFeatureSet set);
/// Inverse of ToString; throws InputError naming the unknown value and the accepted ones.
TactileFeatureSet TactileFeatureSetFromString(const std::string& name);

/// x -> phi(x): the map from a raw feature vector to the classifier's inputs. Immutable,
/// thread-safe. The default map is the identity on vectors of any size (raw taxels without a
/// layout: toy data and old model files).
class TactileFeatureMap {
 public:
  TactileFeatureMap() = default;
  /// Throws std::invalid_argument if the layout is bad or the threshold is not in [0, 1).
  TactileFeatureMap(TactileFeatureSet set, const TactileLayout& layout,
                    double contact_threshold = 0.02, std::vector<std::string> context = {});

  /// phi(x). Throws std::invalid_argument if x.size() differs from input_dim() (when it is known).
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const;
  /// The same for the rows of X (one example per row).
  Eigen::MatrixXd Rows(const Eigen::MatrixXd& X) const;

  TactileFeatureSet set() const { return set_; }
  /// Size of x (the reading's features, then the context's), or -1 for the layout-free identity.
  int input_dim() const {
    return has_layout_ ? layout_.feature_dim() + static_cast<int>(context_.size()) : -1;
  }
  /// The names of the context features that follow the reading in x (empty: none).
  const std::vector<std::string>& context() const { return context_; }
  /// Size of phi(x), or -1 for the layout-free identity.
  int output_dim() const;
  /// Names of the outputs ("pad0.total", ..., "proprio3"; "x17" for raw taxels; then the
  /// context's names).
  std::vector<std::string> Names() const;

  /// {"set", "layout" (absent for the layout-free identity), "contact_threshold", "context" (only
  /// when not empty)}.
  nlohmann::json ToJson() const;
  /// Throws InputError naming `where` and the field.
  static TactileFeatureMap FromJson(const nlohmann::json& j, const std::string& where);

  static constexpr int kPerPad = 11;  ///< pad-summary features per pad

 private:
  TactileFeatureSet set_ = TactileFeatureSet::kRawTaxels;
  bool has_layout_ = false;
  TactileLayout layout_;
  double contact_threshold_ = 0.02;
  std::vector<std::string> context_;
};

}  // namespace grasp
