#include "grasp_sim/hand/palm_face_frame.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace grasp::sim {

PalmFaceFrame::PalmFaceFrame(const HandDescription& hand) {
  if (hand.links.empty() || (hand.links[0].boxes.empty() && hand.links[0].parts.empty())) {
    throw std::invalid_argument("PalmFaceFrame: hand '" + hand.name +
                                "' has no palm collision geometry");
  }
  const Eigen::VectorXd q = hand.JointPositionsForActuator(hand.actuator.open_position_rad);
  const std::vector<Eigen::Isometry3d> X_HL = hand.LinkPosesInHand(q);
  const std::vector<Eigen::Isometry3d> X_HP = hand.PadPosesInHand(q);
  // Pads 0 and 1 are the fingertip pads; a hand may add pads on other phalanges after them.
  if (X_HP.size() < 2) {
    throw std::invalid_argument(
        "PalmFaceFrame: the planner's hand model needs two fingertip pads, '" + hand.name +
        "' has " + std::to_string(X_HP.size()));
  }
  // The palm link's frame is H itself: its face is the highest point of its geometry.
  const Eigen::Matrix3Xd palm_points = hand.links[0].CollisionPoints_L();
  palm_face_m_ = std::max(0.0, palm_points.row(2).maxCoeff());
  // The fingers at the open preshape: the deepest point along z_H, the widest and thickest box
  // (or, for other geometry, link's extent along y_L and x_L).
  double width = 0.0, thickness = 0.0;
  for (std::size_t l = 1; l < hand.links.size(); ++l) {
    const HandLink& link = hand.links[l];
    const Eigen::Matrix3Xd p_L = link.CollisionPoints_L();
    if (p_L.cols() > 0)
      fingertip_z_m_ = std::max(fingertip_z_m_, (X_HL[l] * p_L).row(2).maxCoeff());
    for (const HandBox& box : link.boxes) {
      width = std::max(width, 2.0 * box.half_extents_m.y());
      thickness = std::max(thickness, 2.0 * box.half_extents_m.x());
    }
    if (!link.parts.empty()) {
      HandLink parts_only;
      parts_only.parts = link.parts;
      const Eigen::Matrix3Xd part_points = parts_only.CollisionPoints_L();
      width = std::max(width, part_points.row(1).maxCoeff() - part_points.row(1).minCoeff());
      thickness =
          std::max(thickness, part_points.row(0).maxCoeff() - part_points.row(0).minCoeff());
    }
  }
  HandGeometry& g = planner_geometry_;
  if (!hand.links[0].boxes.empty()) {
    const Eigen::Vector3d& palm = hand.links[0].boxes[0].half_extents_m;
    g.palm_half_length_m = palm.x();
    g.palm_width_m = 2.0 * palm.y();
    g.palm_depth_m = 2.0 * palm.z();
  } else {  // the palm's extent in H, symmetric about its centre
    g.palm_half_length_m = palm_points.row(0).cwiseAbs().maxCoeff();
    g.palm_width_m = 2.0 * palm_points.row(1).cwiseAbs().maxCoeff();
    g.palm_depth_m = palm_face_m_ - palm_points.row(2).minCoeff();
  }
  g.max_opening_m = std::abs(X_HP[0].translation().x() - X_HP[1].translation().x());
  g.pad_center_z_m = X_HP[0].translation().z() - palm_face_m_;
  g.finger_reach_m = fingertip_z_m_ - palm_face_m_;
  g.finger_width_m = width;
  g.finger_thickness_m = thickness;
  g.Validate();
}

Eigen::Isometry3d PalmFaceFrame::X_HA() const {
  return Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, palm_face_m_));
}

Eigen::Isometry3d PalmFaceFrame::HandPose(const Eigen::Isometry3d& X_WA) const {
  return X_WA * Eigen::Translation3d(0.0, 0.0, -palm_face_m_);
}

}  // namespace grasp::sim
