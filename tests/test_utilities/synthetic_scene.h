#pragma once
/// @file
/// Synthetic single-view depth images for perception and planner tests: exact ray casting of a
/// table (finite horizontal square at z = 0) with upright boxes and cylinders standing on it.
/// Header-only and free of GoogleTest so the benchmarks can use it too.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/common/random.h"
#include "grasp/perception/depth_image.h"

namespace grasp::testing {

/// An upright box standing on the table: centre of its footprint, yaw about z_W.
struct SceneBox {
  Eigen::Vector2d center_xy{0.0, 0.0};  ///< [m]
  double yaw_rad = 0.0;
  Eigen::Vector3d size{0.05, 0.05, 0.1};  ///< full extents along its x, y, z [m]
};

/// An upright cylinder standing on the table.
struct SceneCylinder {
  Eigen::Vector2d center_xy{0.0, 0.0};  ///< axis position [m]
  double radius_m = 0.03;
  double height_m = 0.15;
};

/// The scene: a table top (z = 0, |x|, |y| <= table_half_size_m) and objects on it.
struct SyntheticScene {
  bool has_table = true;
  double table_half_size_m = 0.5;
  std::vector<SceneBox> boxes;
  std::vector<SceneCylinder> cylinders;
};

/// Camera pose looking from `eye_W` at `target_W`, image "down" (y_C) toward -z_W.
inline Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W) {
  const Eigen::Vector3d z = (target_W - eye_W).normalized();
  Eigen::Vector3d x = z.cross(-Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = x;
  X_WC.linear().col(1) = z.cross(x);
  X_WC.linear().col(2) = z;
  X_WC.translation() = eye_W;
  return X_WC;
}

namespace internal {
constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Ray o + t d against an axis-aligned box [lo, hi] (slab method); smallest t > 0 or kNoHit.
inline double RayAabb(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
                      const Eigen::Vector3d& hi) {
  double t0 = 0.0;
  double t1 = kNoHit;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (o[a] < lo[a] || o[a] > hi[a]) return kNoHit;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a];
    double tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return kNoHit;
  }
  return t0 > 0 ? t0 : kNoHit;
}

inline double RayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const SceneBox& b) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(b.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d c(b.center_xy.x(), b.center_xy.y(), b.size.z() / 2);
  return RayAabb(R.transpose() * (o - c), R.transpose() * d, -b.size / 2, b.size / 2);
}

inline double RayCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                          const SceneCylinder& c) {
  double best = kNoHit;
  const Eigen::Vector2d oc = o.head<2>() - c.center_xy;
  const Eigen::Vector2d dh = d.head<2>();
  const double a = dh.squaredNorm();
  if (a > 1e-15) {  // side
    const double b = 2 * oc.dot(dh);
    const double disc = b * b - 4 * a * (oc.squaredNorm() - c.radius_m * c.radius_m);
    if (disc >= 0) {
      for (const double t : {(-b - std::sqrt(disc)) / (2 * a), (-b + std::sqrt(disc)) / (2 * a)}) {
        const double z = o.z() + t * d.z();
        if (t > 0 && z >= 0 && z <= c.height_m) best = std::min(best, t);
      }
    }
  }
  if (std::abs(d.z()) > 1e-15) {  // top cap
    const double t = (c.height_m - o.z()) / d.z();
    if (t > 0 && (oc + t * dh).norm() <= c.radius_m) best = std::min(best, t);
  }
  return best;
}
}  // namespace internal

/// Renders the depth image of `scene` seen from X_WC: depth z_C of the first surface along each
/// pixel's ray, 0 where nothing is hit or out of range. With `noise_stddev_m` > 0 and an rng,
/// each depth gets Gaussian noise of that standard deviation.
inline DepthImage RenderDepth(const SyntheticScene& scene, const Eigen::Isometry3d& X_WC,
                              const CameraIntrinsics& k = {}, double noise_stddev_m = 0.0,
                              Rng* rng = nullptr) {
  DepthImage image;
  image.intrinsics = k;
  image.X_WC = X_WC;
  image.depth_m = Eigen::MatrixXf::Zero(k.height, k.width);
  const Eigen::Vector3d o = X_WC.translation();
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      // With d_C = (x, y, 1) the ray parameter t is the depth z_C itself.
      const Eigen::Vector3d d = X_WC.linear() * image.Unproject(u, v, 1.0);
      double t = internal::kNoHit;
      if (scene.has_table && std::abs(d.z()) > 1e-15) {
        const double tt = -o.z() / d.z();
        const Eigen::Vector3d p = o + tt * d;
        if (tt > 0 && std::abs(p.x()) <= scene.table_half_size_m &&
            std::abs(p.y()) <= scene.table_half_size_m) {
          t = tt;
        }
      }
      for (const auto& b : scene.boxes) t = std::min(t, internal::RayBox(o, d, b));
      for (const auto& c : scene.cylinders) t = std::min(t, internal::RayCylinder(o, d, c));
      if (!(t >= k.near_m && t <= k.far_m)) continue;
      if (noise_stddev_m > 0 && rng != nullptr) t += rng->Normal(0.0, noise_stddev_m);
      image.depth_m(v, u) = static_cast<float>(t);
    }
  }
  return image;
}

/// Half-VGA intrinsics (320 x 240, same field of view as the 640 x 480 default): a quarter of
/// the rays, which keeps unit tests fast; at 0.7 m a pixel still spans under the 4 mm voxel.
inline CameraIntrinsics TestIntrinsics() {
  CameraIntrinsics k;
  k.width = 320;
  k.height = 240;
  k.fx = k.fy = 262.5;
  k.cx = 159.5;
  k.cy = 119.5;
  return k;
}

/// A standard viewpoint: 0.7 m from the origin, 45 degrees above the table, looking at
/// (0, 0, 0.05) from direction `azimuth_rad` about z_W.
inline Eigen::Isometry3d StandardCamera(double azimuth_rad = 0.0) {
  const double r = 0.7 / std::sqrt(2.0);
  const Eigen::Vector3d eye(r * std::cos(azimuth_rad), r * std::sin(azimuth_rad), 0.05 + r);
  return LookAt(eye, Eigen::Vector3d(0, 0, 0.05));
}

}  // namespace grasp::testing
