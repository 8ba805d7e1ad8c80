#pragma once
// A known scene for the render tests: a table (top at z = 0) and a yawed box standing on it,
// seen by the default viewpoint (0.7 m from the table centre, 45 degrees elevation).

#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Geometry>

#include "grasp_sim/render/camera_pose.h"
#include "grasp_sim/render/depth_camera.h"
#include "grasp_sim/render/primitive_meshes.h"
#include "grasp_sim/render/render_scene.h"

namespace grasp::sim::testing {

inline const Eigen::Vector3d kBoxHalfExtents{0.03, 0.05, 0.08};  // [m]
inline const Eigen::Vector3d kTableHalfExtents{0.4, 0.4, 0.02};  // [m]

inline Eigen::Isometry3d BoxPose() {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WB.translation() = Eigen::Vector3d(0.01, -0.02, kBoxHalfExtents.z());
  return X_WB;
}

struct BoxScene {
  RenderScene scene;
  int table = -1;
  int box = -1;
};

inline BoxScene MakeBoxScene() {
  BoxScene s;
  s.table = s.scene.AddItem("table", MakeBoxMesh(kTableHalfExtents, {0.6, 0.45, 0.3}),
                            Eigen::Isometry3d(Eigen::Translation3d(0, 0, -kTableHalfExtents.z())));
  s.box = s.scene.AddItem("box", MakeBoxMesh(kBoxHalfExtents, {0.2, 0.4, 0.8}), BoxPose());
  return s;
}

/// The default viewpoint of assets/configs/camera.yaml, noise off.
inline DepthCameraConfig NoiseFreeCamera(int width = 640, int height = 480) {
  DepthCameraConfig config;
  config.intrinsics.width = width;
  config.intrinsics.height = height;
  config.intrinsics.fx = config.intrinsics.fy = 525.0 * width / 640.0;
  config.intrinsics.cx = 0.5 * width - 0.5;
  config.intrinsics.cy = 0.5 * height - 0.5;
  const Eigen::Vector3d target(0, 0, 0.05);
  config.X_WC = LookAt(OrbitEye(target, 0.7, 0.3, std::numbers::pi / 4), target);
  config.noise.enabled = false;
  return config;
}

/// Ray parameter t >= 0 where p + t d first enters the axis-aligned box |x_i| <= h_i, or nullopt.
inline std::optional<double> RayBox(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                                    const Eigen::Vector3d& h) {
  double t_in = 0.0;
  double t_out = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(p[i]) > h[i]) return std::nullopt;
      continue;
    }
    double t0 = (-h[i] - p[i]) / d[i];
    double t1 = (h[i] - p[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
  }
  if (t_in > t_out) return std::nullopt;
  return t_in;
}

}  // namespace grasp::sim::testing
