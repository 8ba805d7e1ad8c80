#pragma once
/// @file
/// A single-view depth image as a robot's depth camera delivers it, and its pinhole model.
///
/// Camera frame C (OpenCV convention): origin at the optical centre, z_C along the optical axis
/// (into the scene), x_C to the right of the image, y_C down. Pixel (u, v) = (column, row).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp {

/// Pinhole intrinsics in pixels.
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 525.0;    ///< focal length along u [px]
  double fy = 525.0;    ///< focal length along v [px]
  double cx = 319.5;    ///< principal point u [px]
  double cy = 239.5;    ///< principal point v [px]
  double near_m = 0.1;  ///< closest measurable depth [m]
  double far_m = 3.0;   ///< farthest measurable depth [m]
};

/// A depth image: `depth_m(v, u)` is the z_C distance [m] of the surface seen at pixel (u, v), or
/// 0 where nothing was measured (no surface, out of range, or dropout).
struct DepthImage {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< camera pose in the world
  Eigen::MatrixXf depth_m;                                 ///< height x width

  /// Back-projects pixel (u, v) at depth z into the camera frame.
  Eigen::Vector3d Unproject(double u, double v, double z) const {
    return {(u - intrinsics.cx) * z / intrinsics.fx, (v - intrinsics.cy) * z / intrinsics.fy, z};
  }
  /// Projects a point in C to pixel coordinates (u, v); z must be > 0.
  Eigen::Vector2d Project(const Eigen::Vector3d& p_C) const {
    return {intrinsics.fx * p_C.x() / p_C.z() + intrinsics.cx,
            intrinsics.fy * p_C.y() / p_C.z() + intrinsics.cy};
  }
};

}  // namespace grasp
