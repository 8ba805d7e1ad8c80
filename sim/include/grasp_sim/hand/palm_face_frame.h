#pragma once
/// @file
/// The one bridge between the planner's hand frame and the simulator's. Both have the same axes
/// (z the approach axis, x the closing axis, y = z x x); their origins differ:
///   H  the simulator's hand frame: the palm link's frame (link 0 of the hand's URDF), at the
///      palm centre; every reading (X_HP), action (p_H) and measured pose (X_WH) is in H;
///   A  the planner's hand frame (grasp/planner/hand_geometry.h): on the palm's face toward the
///      object; every planned pose (X_WA: candidates, prototypes, plans) is in A.
/// A sits at p_HA = (0, 0, palm_face_m). PalmFaceFrame measures that offset and the planner's
/// model of the hand (HandGeometry) from the hand's description, i.e. from the hand files (URDF
/// collision boxes and pads at the open preshape), never from constants.

#include <Eigen/Geometry>

#include "grasp/planner/hand_geometry.h"
#include "grasp_sim/hand/hand_description.h"

namespace grasp::sim {

/// The planner's frame A of one hand, and the planner's model of the hand in it. Immutable.
class PalmFaceFrame {
 public:
  /// Measures `hand` at its open preshape (actuator.open_position_rad).
  /// Throws std::invalid_argument if the hand has no palm box or fewer than two pads (pads 0 and 1
  /// are the fingertip pads: the planner models a two-finger gripper), or if the measured model is
  /// not valid.
  explicit PalmFaceFrame(const HandDescription& hand);

  /// z_H of the palm's face: the highest z_H of the palm link's boxes [m].
  double palm_face_m() const { return palm_face_m_; }
  /// z_H of the deepest point of the open fingers (the corners of every finger link's boxes) [m].
  double fingertip_z_m() const { return fingertip_z_m_; }
  /// The planner's frame in H: a translation by palm_face_m along z_H.
  Eigen::Isometry3d X_HA() const;
  /// X_WH of the simulator's hand frame for the planner's pose `X_WA` (X_WA * X_AH).
  Eigen::Isometry3d HandPose(const Eigen::Isometry3d& X_WA) const;
  /// The planner's model of this hand in A: the palm box, the open fingers' reach, width and
  /// thickness, the pads' opening and depth; palm_clearance_m and preshape_margin_m are the
  /// planner's own choices (HandGeometry's defaults).
  const HandGeometry& planner_geometry() const { return planner_geometry_; }

 private:
  double palm_face_m_ = 0.0;
  double fingertip_z_m_ = 0.0;
  HandGeometry planner_geometry_;
};

}  // namespace grasp::sim
