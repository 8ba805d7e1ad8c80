#pragma once
/// @file
/// Camera placement helpers in the OpenCV camera convention of grasp::DepthImage
/// (z_C forward along the optical axis, x_C right, y_C down in the image).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp::sim {

/// Pose X_WC of a camera at `p_WEye` whose optical axis points at `p_WTarget`, with image "up"
/// (-y_C) as close to `up_W` as possible. Throws std::invalid_argument if eye and target
/// coincide or the viewing direction is parallel to `up_W`.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& p_WEye, const Eigen::Vector3d& p_WTarget,
                         const Eigen::Vector3d& up_W = Eigen::Vector3d::UnitZ());

/// Eye position at `distance_m` from `p_WTarget`, seen from `azimuth_rad` about z_W (0 = from
/// -x_W toward +x_W) and `elevation_rad` above the x_W-y_W plane.
Eigen::Vector3d OrbitEye(const Eigen::Vector3d& p_WTarget, double distance_m, double azimuth_rad,
                         double elevation_rad);

}  // namespace grasp::sim
