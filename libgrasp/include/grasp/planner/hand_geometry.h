#pragma once
/// @file
/// The gripper's geometry as the planner models it: boxes for the palm and the two fingers at a
/// given preshape opening, in the hand frame H of tactile_reading.h.
///
/// H: origin at the palm centre; z_H the approach axis (palm toward object); x_H the closing
/// axis (finger 0 at +x, finger 1 at -x); y_H = z_H x x_H. At opening w the inner faces of the
/// fingers (the pads) lie at x_H = +-w/2 and the fingers span z_H in [0, finger_reach_m].
/// The palm is the box |x_H| <= palm_half_length_m, |y_H| <= palm_width_m/2,
/// z_H in [-palm_depth_m, 0].

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

namespace grasp {

/// Planner-side hand model. All lengths in metres.
struct HandGeometry {
  double max_opening_m = 0.14;        ///< largest distance between the pads
  double finger_width_m = 0.025;      ///< finger (pad) extent along y_H
  double finger_thickness_m = 0.015;  ///< finger extent along x_H, outward from the pad
  double finger_reach_m = 0.05;       ///< fingertip distance from the palm along z_H
  double pad_center_z_m = 0.035;      ///< z_H of the pads' centres (where the closing line runs)
  double palm_clearance_m = 0.01;     ///< gap kept between the palm and the object at preshape
  double preshape_margin_m = 0.01;    ///< opening beyond the object's width, per side
  double palm_half_length_m = 0.09;   ///< palm half extent along x_H
  double palm_width_m = 0.05;         ///< palm extent along y_H
  double palm_depth_m = 0.04;         ///< palm extent along -z_H

  /// Throws std::invalid_argument naming the bad field (non-positive lengths, pad centre outside
  /// the fingers' reach).
  void Validate() const;

  /// True when p_H lies between the pads at opening `opening_m`: |x| < w/2, |y| <= width/2,
  /// z in [0, reach].
  bool InClosingRegion(const Eigen::Vector3d& p_H, double opening_m) const;
  /// True when p_H lies inside a finger box at opening `opening_m`.
  bool InFingers(const Eigen::Vector3d& p_H, double opening_m) const;
  /// True when p_H lies inside the palm box.
  bool InPalm(const Eigen::Vector3d& p_H) const;
  /// InFingers || InPalm.
  bool InHand(const Eigen::Vector3d& p_H, double opening_m) const {
    return InFingers(p_H, opening_m) || InPalm(p_H);
  }
  /// The 16 corners (in H) of the finger boxes at opening `opening_m` followed by the 8 palm
  /// corners: the hand's convex outline, used for table clearance.
  Eigen::Matrix3Xd OutlineCorners(double opening_m) const;

  bool operator==(const HandGeometry&) const = default;
};

void to_json(nlohmann::json& j, const HandGeometry& hand);
/// Throws InputError naming the missing or bad field.
void from_json(const nlohmann::json& j, HandGeometry& hand);

/// Hand orientation in W from an approach axis z_H and a closing axis (orthogonalised against
/// z_H): columns x_H, y_H = z_H x x_H, z_H. Throws std::invalid_argument if the axes are
/// (nearly) parallel or zero.
Eigen::Matrix3d HandRotation(const Eigen::Vector3d& approach_W, const Eigen::Vector3d& closing_W);

}  // namespace grasp
