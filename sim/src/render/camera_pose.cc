#include "grasp_sim/render/camera_pose.h"

#include <cmath>
#include <stdexcept>

namespace grasp::sim {

Eigen::Isometry3d LookAt(const Eigen::Vector3d& p_WEye, const Eigen::Vector3d& p_WTarget,
                         const Eigen::Vector3d& up_W) {
  const Eigen::Vector3d forward = p_WTarget - p_WEye;
  if (!(forward.norm() > 0.0) || !forward.allFinite()) {
    throw std::invalid_argument("LookAt: eye and target coincide (or are not finite)");
  }
  const Eigen::Vector3d z_C = forward.normalized();
  const Eigen::Vector3d x_C_raw = z_C.cross(up_W);  // right = forward x up
  if (!(x_C_raw.norm() > 1e-9)) {
    throw std::invalid_argument("LookAt: viewing direction is parallel to the up vector");
  }
  const Eigen::Vector3d x_C = x_C_raw.normalized();
  const Eigen::Vector3d y_C = z_C.cross(x_C);  // down in the image
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = x_C;
  X_WC.linear().col(1) = y_C;
  X_WC.linear().col(2) = z_C;
  X_WC.translation() = p_WEye;
  return X_WC;
}

Eigen::Vector3d OrbitEye(const Eigen::Vector3d& p_WTarget, double distance_m, double azimuth_rad,
                         double elevation_rad) {
  const double c = std::cos(elevation_rad);
  return p_WTarget + distance_m * Eigen::Vector3d(-c * std::cos(azimuth_rad),
                                                  -c * std::sin(azimuth_rad),
                                                  std::sin(elevation_rad));
}

}  // namespace grasp::sim
