#include "grasp_sim/hand/hand_description.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp::sim {

Eigen::Matrix3Xd HandLink::CollisionPoints_L() const {
  std::vector<Eigen::Vector3d> points;
  for (const HandBox& box : boxes) {
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d s((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
      points.push_back(box.X_LG * box.half_extents_m.cwiseProduct(s));
    }
  }
  constexpr int kRim = 16;  // points per cylinder rim
  for (const ConvexPart& part : parts) {
    switch (part.kind) {
      case ConvexPart::Kind::kHull:
        for (int i = 0; i < part.points_P.cols(); ++i) {
          points.push_back(part.X_OP * Eigen::Vector3d(part.points_P.col(i)));
        }
        break;
      case ConvexPart::Kind::kBox:
        for (int corner = 0; corner < 8; ++corner) {
          const Eigen::Vector3d s((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1,
                                  (corner & 4) ? 1 : -1);
          points.push_back(part.X_OP * part.half_extents_m.cwiseProduct(s));
        }
        break;
      case ConvexPart::Kind::kSphere:
        for (int axis = 0; axis < 3; ++axis) {
          for (const double sign : {1.0, -1.0}) {
            points.push_back(part.X_OP.translation() +
                             sign * part.radius_m * Eigen::Vector3d::Unit(axis));
          }
        }
        break;
      case ConvexPart::Kind::kCylinder:
        for (int k = 0; k < kRim; ++k) {
          const double a = 2.0 * M_PI * k / kRim;
          for (const double z : {part.half_height_m, -part.half_height_m}) {
            points.push_back(part.X_OP * Eigen::Vector3d(part.radius_m * std::cos(a),
                                                         part.radius_m * std::sin(a), z));
          }
        }
        break;
    }
  }
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = points[i];
  return out;
}

Eigen::Isometry3d HandLink::X_LCm() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p_LLcm;
  X.linear() = R_LI;
  return X;
}

Eigen::Isometry3d HandJoint::Motion(double q) const {
  if (prismatic()) return Eigen::Isometry3d(Eigen::Translation3d(q * axis_J));
  return Eigen::Isometry3d(Eigen::AngleAxisd(q, axis_J));
}

LinkFrame HandDescription::FindLinkFrame(const std::string& link_name) const {
  for (const auto& [merged, frame] : merged_links) {  // first: the palm may be re-framed
    if (merged == link_name) return frame;
  }
  if (const int k = FindLink(link_name); k >= 0) return {k, Eigen::Isometry3d::Identity()};
  return {};
}

int HandDescription::FindLink(const std::string& link_name) const {
  for (size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

int HandDescription::FindJoint(const std::string& joint_name) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<Eigen::Isometry3d> HandDescription::LinkPosesInHand(const Eigen::VectorXd& q) const {
  if (q.size() != static_cast<int>(joints.size())) {
    throw std::invalid_argument("LinkPosesInHand: q has " + std::to_string(q.size()) +
                                " entries, the hand " + std::to_string(joints.size()) + " joints");
  }
  std::vector<Eigen::Isometry3d> X_HL(links.size(), Eigen::Isometry3d::Identity());
  for (size_t k = 0; k < joints.size(); ++k) {  // parents precede children
    const HandJoint& j = joints[k];
    X_HL[static_cast<size_t>(j.child_link)] =
        X_HL[static_cast<size_t>(j.parent_link)] * j.X_PJ * j.Motion(q[static_cast<int>(k)]);
  }
  return X_HL;
}

std::vector<Eigen::Isometry3d> HandDescription::PadPosesInHand(const Eigen::VectorXd& q) const {
  const std::vector<Eigen::Isometry3d> X_HL = LinkPosesInHand(q);
  std::vector<Eigen::Isometry3d> X_HP;
  for (const PadMount& pad : pads) X_HP.push_back(X_HL[static_cast<size_t>(pad.link)] * pad.X_LP);
  return X_HP;
}

double SkinSpec::torsional_friction_length_m() const {
  return 8.0 * std::sqrt(patch_semi_axis_a_m * patch_semi_axis_b_m) / 15.0;
}

double HandDescription::FingerCurl(int f, const Eigen::VectorXd& q) const {
  const AdaptiveFinger& finger = fingers.at(static_cast<size_t>(f));
  return q[finger.proximal_joint] + q[finger.distal_joint];
}

double HandDescription::FingerDrive(int f, const Eigen::VectorXd& q) const {
  const AdaptiveFinger& finger = fingers.at(static_cast<size_t>(f));
  return q[finger.proximal_joint] + mechanism.transmission_ratio * FingerCurl(f, q);
}

double HandDescription::ActuatorPosition(const Eigen::VectorXd& q) const {
  if (!adaptive()) return q[actuator.joint];
  double sum = 0.0;
  for (size_t f = 0; f < fingers.size(); ++f) sum += FingerDrive(static_cast<int>(f), q);
  return sum / static_cast<double>(fingers.size());
}

double HandDescription::FingertipJointDepth(const Eigen::VectorXd& q) const {
  std::vector<bool> has_child(links.size(), false);
  for (const HandJoint& j : joints) has_child[static_cast<size_t>(j.parent_link)] = true;
  const std::vector<Eigen::Isometry3d> X_HL = LinkPosesInHand(q);
  double sum = 0.0;
  int count = 0;
  for (size_t l = 1; l < links.size(); ++l) {
    if (has_child[l]) continue;
    sum += X_HL[l].translation().z();
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

double HandDescription::ProximalLength(int f) const {
  const AdaptiveFinger& finger = fingers.at(static_cast<size_t>(f));
  return joints[static_cast<size_t>(finger.distal_joint)].X_PJ.translation().norm();
}

Eigen::VectorXd HandDescription::JointPositionsForActuator(double actuator_rad) const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<int>(joints.size()));
  std::function<double(int)> value = [&](int k) -> double {
    if (k == actuator.joint) return actuator_rad;
    for (const AdaptiveFinger& finger : fingers) {
      if (k == finger.proximal_joint) return actuator_rad;
      if (k == finger.distal_joint) return -actuator_rad;
    }
    const HandJoint& j = joints[static_cast<size_t>(k)];
    if (j.mimic_leader < 0) return 0.0;
    return j.mimic_multiplier * value(j.mimic_leader) + j.mimic_offset_rad;
  };
  for (int k = 0; k < q.size(); ++k) q[k] = value(k);
  return q;
}

}  // namespace grasp::sim
