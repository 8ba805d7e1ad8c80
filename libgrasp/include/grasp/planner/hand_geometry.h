#pragma once
/// @file
/// The gripper's geometry as the planner models it: boxes for the palm and the two fingers at a
/// given preshape opening, in the planner's hand frame A.
///
/// A, the planner's hand frame: the axes of the hand frame H (tactile_reading.h: origin at the
/// palm centre), its origin on the palm's face toward the object. z_A the approach axis (palm
/// toward object); x_A the closing axis (finger 0 at +x, finger 1 at -x); y_A = z_A x x_A. At
/// opening w the inner faces of the fingers (the pads) lie at x_A = +-w/2 and the fingers span
/// z_A in [0, finger_reach_m]. The palm is the box |x_A| <= palm_half_length_m,
/// |y_A| <= palm_width_m/2, z_A in [-palm_depth_m, 0]. Every planner pose is X_WA; the simulator
/// converts it to its X_WH once (grasp_sim/hand/palm_face_frame.h, which also measures this model
/// from a hand's description).
///
/// The defaults are the project's hand (assets/hands/two_finger_adaptive) as PalmFaceFrame measures
/// it at the open preshape; a test (tests/sim/hand/palm_face_frame_test.cc) keeps them so.

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

namespace grasp {

/// Planner-side hand model. All lengths in metres.
struct HandGeometry {
  double max_opening_m = 0.146;       ///< largest distance between the pads
  double finger_width_m = 0.0204;     ///< finger (pad) extent along y_A
  double finger_thickness_m = 0.016;  ///< finger extent along x_A, outward from the pad
  double finger_reach_m = 0.14;       ///< fingertip distance from the palm along z_A
  double pad_center_z_m = 0.1162;     ///< z_A of the pads' centres (where the closing line runs)
  double palm_clearance_m = 0.01;     ///< gap kept between the palm and the object at preshape
  double preshape_margin_m = 0.01;    ///< opening beyond the object's width, per side
  double palm_half_length_m = 0.1;    ///< palm half extent along x_A
  double palm_width_m = 0.06;         ///< palm extent along y_A
  double palm_depth_m = 0.05;         ///< palm extent along -z_A

  /// Throws std::invalid_argument naming the bad field (non-positive lengths, pad centre outside
  /// the fingers' reach).
  void Validate() const;

  /// True when p_A lies between the pads at opening `opening_m`: |x| < w/2, |y| <= width/2,
  /// z in [0, reach].
  bool InClosingRegion(const Eigen::Vector3d& p_A, double opening_m) const;
  /// True when p_A lies inside a finger box at opening `opening_m`.
  bool InFingers(const Eigen::Vector3d& p_A, double opening_m) const;
  /// True when p_A lies inside the palm box.
  bool InPalm(const Eigen::Vector3d& p_A) const;
  /// InFingers || InPalm.
  bool InHand(const Eigen::Vector3d& p_A, double opening_m) const {
    return InFingers(p_A, opening_m) || InPalm(p_A);
  }
  /// The 16 corners (in A) of the finger boxes at opening `opening_m` followed by the 8 palm
  /// corners: the hand's convex outline, used for table clearance.
  Eigen::Matrix3Xd OutlineCorners(double opening_m) const;

  bool operator==(const HandGeometry&) const = default;
};

void to_json(nlohmann::json& j, const HandGeometry& hand);
/// Throws InputError naming the missing or bad field.
void from_json(const nlohmann::json& j, HandGeometry& hand);

/// Hand orientation in W from an approach axis z_A and a closing axis (orthogonalised against
/// z_A): columns x_A, y_A = z_A x x_A, z_A. Throws std::invalid_argument if the axes are
/// (nearly) parallel or zero.
Eigen::Matrix3d HandRotation(const Eigen::Vector3d& approach_W, const Eigen::Vector3d& closing_W);

}  // namespace grasp
