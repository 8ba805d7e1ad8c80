#pragma once
/// @file
/// Sensing the turn in a short test lift, and the regrasp toward the centre of mass (issue 29;
/// docs/test_lift.md). The family of Feng et al., ICRA 2020 ("Center-of-Mass-based Robust Grasp
/// Planning for Unknown Objects Using Tactile-Visual Sensors"), beside the paper's method, which
/// decides without lifting.
///
/// What the robot has after a test lift (lift 1-2 cm, pause, set down): the reading at rest and
/// at the top, and the wrist sensor's load at the top, w = (f, tau) in H (force, and torque
/// about H's origin). Nothing of the simulator's truth.
///
/// The turn detector classifies the test lift as no slip, rotation or translation from the
/// change of each pad's contact patch between rest and top (its area, its centroid, its
/// orientation, its sum) and the load. Three kernel logistic regressions (klr_classifier.h)
/// learned on training objects: p(rotation | z); for the rest, p(translation | z); and, on the
/// rotations, the sense: p(the centre of mass lies at +y_H | z). An object held off its centre
/// of mass turns its heavy side down; when it hangs free, the static load puts the centre of
/// mass on the line r x f = tau, so its offset from the grasp perpendicular to f is
/// r = (f x tau) / |f|^2, whose y_H component is the lever along the move axis (in z). When the
/// far end stays on the table the load is not the weight and r says little; the sense
/// classifier learns that from the pads' change.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "grasp/stability/klr_classifier.h"
#include "grasp/tactile/tactile_reading.h"

namespace grasp {

/// A wrist load in H: force [N], then torque about H's origin [N m].
using WristLoad = Eigen::Matrix<double, 6, 1>;

/// What one test lift gave the robot.
struct TestLiftReading {
  TactileReading rest;  ///< the reading before the lift (the grasp's reading point)
  TactileReading top;   ///< the reading at the top of the lift
  WristLoad load_top = WristLoad::Zero();  ///< the wrist sensor at the top
};

/// The classes of a test lift.
enum class TurnClass { kNoSlip, kRotation, kTranslation };
/// "no_slip", "rotation", "translation".
std::string ToString(TurnClass c);

/// One pad's contact patch: the taxels above the contact threshold, weighted by their values.
struct ContactPatch {
  double sum = 0.0;    ///< of the patch's taxels (normalised units)
  double area = 0.0;   ///< taxels in the patch
  double u_m = 0.0;    ///< the centroid along x_P (the finger) [m]; 0 for an empty patch
  double v_m = 0.0;    ///< ... along y_P [m]
  double angle = 0.0;  ///< the patch's major axis from x_P, in (-pi/2, pi/2] [rad]
};

/// The patch of `pad` (taxels at `pitch_m`), taxels above `threshold`.
ContactPatch PatchOf(const Eigen::MatrixXd& pad, double pitch_m, double threshold);

/// The detector's input z: per pad, the patch at rest (sum, area) and its change to the top
/// (sum, area, centroid u and v, angle wrapped to (-pi/2, pi/2]); then the load at the top
/// (f, tau), |f| and the lever r = (f x tau) / |f|^2 (zero when |f| is below
/// `min_force_n`). Names in TurnFeatureNames.
Eigen::VectorXd TurnFeatures(const TestLiftReading& reading, double pitch_m,
                             double contact_threshold, double min_force_n);
std::vector<std::string> TurnFeatureNames(int num_pads);

/// The centre of mass's offset from H's origin perpendicular to the sensed load,
/// (f x tau) / |f|^2 in H; nullopt when |f| < min_force_n (the hand carries nothing it can
/// weigh: the object stayed on the table or is too light to tell).
std::optional<Eigen::Vector3d> CentreOfMassOffset(const WristLoad& load, double min_force_n);

/// The detector's verdict on one test lift.
struct TurnEstimate {
  TurnClass turn = TurnClass::kNoSlip;
  double p_rotation = 0.0;
  double p_translation = 0.0;  ///< given no rotation
  double p_plus = 0.5;         ///< p(the centre of mass lies at +y_H)
  int sense = 1;  ///< +1: the centre of mass lies at +y_H (that side sank), -1: at -y_H
};

/// What the detector's classifiers read of z.
enum class TurnInputs {
  kSigned,  ///< z as it is
  /// z, then the magnitude of each of its signed changes (per pad the sum, area, centroid and
  /// angle changes; the load's f_x, f_y, tau, lever): a turn either way is a turn, and an RBF
  /// kernel on standardised signed values sees the two senses as far apart.
  kWithMagnitudes,
};
/// "signed", "with_magnitudes".
std::string ToString(TurnInputs inputs);

/// The classifiers' input of `z` under `inputs`.
Eigen::VectorXd TurnInputsOf(const Eigen::VectorXd& z, TurnInputs inputs);

/// Training settings of the turn detector.
struct TurnDetectorSettings {
  TurnInputs inputs = TurnInputs::kWithMagnitudes;  ///< chosen on held-out training objects
  double contact_threshold = 0.02;                  ///< a taxel above this is in the patch
  double min_force_n = 0.5;                         ///< below this load the lever is not read [N]
  KlrTrainingSettings klr;                          ///< both classifiers'
};

/// One labelled test lift of the experience: its input z and the truth's class.
struct TurnExample {
  Eigen::VectorXd z;
  TurnClass truth = TurnClass::kNoSlip;
  int group = 0;     ///< the object it was grasped on (grouped cross-validation folds)
  int com_side = 1;  ///< the truth's side of y_H of the centre of mass at rest: +1 / -1
};

class TurnDetector {
 public:
  /// Fits p(rotation) on every example, p(translation) on those that did not rotate and the
  /// sense on those that did (on every example when none or all did).
  /// Throws std::invalid_argument on no examples or inputs of different sizes.
  static TurnDetector Train(const std::vector<TurnExample>& examples,
                            const TurnDetectorSettings& settings);

  /// The verdict on `z` (TurnFeatures), a rotation when p(rotation) > 0.5, else a translation
  /// when p(translation) > 0.5; the sense +1 when p_plus > 0.5.
  TurnEstimate Classify(const Eigen::VectorXd& z) const;
  TurnEstimate Classify(const TestLiftReading& reading, double pitch_m) const;

  const TurnDetectorSettings& settings() const { return settings_; }

  nlohmann::json ToJson() const;
  /// Throws InputError naming `where` and the bad field.
  static TurnDetector FromJson(const nlohmann::json& j, const std::string& where);
  void Save(const std::filesystem::path& path) const;
  /// Throws InputError naming the file for a missing or malformed one.
  static TurnDetector Load(const std::filesystem::path& path);

 private:
  TurnDetector(TurnDetectorSettings settings, KlrClassifier rotation, KlrClassifier translation,
               KlrClassifier sense);
  TurnDetectorSettings settings_;
  KlrClassifier rotation_;
  KlrClassifier translation_;
  KlrClassifier sense_;
};

/// The detector's verdicts against the truth: counts[truth][verdict], in TurnClass order.
struct TurnConfusion {
  std::array<std::array<int, 3>, 3> counts{};

  void Add(TurnClass truth, TurnClass verdict) {
    ++counts[static_cast<std::size_t>(truth)][static_cast<std::size_t>(verdict)];
  }
  int total() const;
  /// Share of verdicts equal to the truth; nullopt without any.
  std::optional<double> accuracy() const;
  /// Of "rotation": precision, recall and F-score; nullopt when undefined (no verdict or no
  /// truth of it).
  std::optional<double> rotation_precision() const;
  std::optional<double> rotation_recall() const;
  std::optional<double> rotation_f1() const;
  /// {"rows": "truth", "columns": "detector", "order": [...], "counts": [[...], ...]}.
  nlohmann::json ToJson() const;
};

/// How a test-lift row chooses the regrasp's move along y_H after a detected rotation.
enum class RegraspRule {
  /// To the centre of mass the load gives (CentreOfMassOffset) when it lies on the sensed side;
  /// else to the view's centroid when that does; else halfway to the end on the sensed side.
  kWrench,
  kHalfway,  ///< halfway to the object's end on the sensed side (Feng's fixed rule)
  kRandom,   ///< uniform between the object's two ends
};

/// A regrasp shorter than this is not made [m]: the hand would open and close where it is (an
/// object narrow along y_H leaves no room inside its ends), and reclosing on an object set down
/// is a new grasp with its own risk, for nothing. Half the paper's lateral step (8 mm).
inline constexpr double kMinRegraspMoveM = 0.004;

/// The move along y_H [m] of `rule`, with the object's two ends along y_H from the grasp
/// (`ends`, from the view: ShapeContext::EndsAlongY), the view's centroid offset
/// (`centroid_offset_m`) and the load; kept `margin_m` inside the ends. `uniform01` is a draw
/// in [0, 1) (used by kRandom only).
double RegraspMove(RegraspRule rule, const TurnEstimate& turn, const WristLoad& load,
                   double min_force_n, std::pair<double, double> ends, double centroid_offset_m,
                   double margin_m, double uniform01);

}  // namespace grasp
