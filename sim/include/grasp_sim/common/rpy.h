#pragma once
/// @file
/// URDF's rotation convention, used by every pose the project reads as roll, pitch, yaw (a URDF's
/// origins, a pad's or palm frame's `origin_rpy`, `grasp trial --grasp-pose`): rotations about
/// the fixed axes x, y, z in that order, R = Rz(yaw) Ry(pitch) Rx(roll).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp::sim {

inline Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace grasp::sim
