#include "grasp_sim/hand/palm_face_frame.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace grasp::sim {

PalmFaceFrame::PalmFaceFrame(const HandDescription& hand) {
  if (hand.links.empty() || hand.links[0].boxes.empty()) {
    throw std::invalid_argument("PalmFaceFrame: hand '" + hand.name + "' has no palm box");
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
  // The palm link's frame is H itself (its boxes are not rotated in the project's hands).
  for (const HandBox& box : hand.links[0].boxes) {
    palm_face_m_ = std::max(palm_face_m_, box.X_LG.translation().z() + box.half_extents_m.z());
  }
  // The fingers at the open preshape: the deepest corner along z_H, the widest and thickest box.
  double width = 0.0, thickness = 0.0;
  for (std::size_t l = 1; l < hand.links.size(); ++l) {
    for (const HandBox& box : hand.links[l].boxes) {
      const Eigen::Isometry3d X_HG = X_HL[l] * box.X_LG;
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d s((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1,
                                (corner & 4) ? 1 : -1);
        fingertip_z_m_ = std::max(fingertip_z_m_, (X_HG * box.half_extents_m.cwiseProduct(s)).z());
      }
      width = std::max(width, 2.0 * box.half_extents_m.y());
      thickness = std::max(thickness, 2.0 * box.half_extents_m.x());
    }
  }
  HandGeometry& g = planner_geometry_;
  const Eigen::Vector3d& palm = hand.links[0].boxes[0].half_extents_m;
  g.palm_half_length_m = palm.x();
  g.palm_width_m = 2.0 * palm.y();
  g.palm_depth_m = 2.0 * palm.z();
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
