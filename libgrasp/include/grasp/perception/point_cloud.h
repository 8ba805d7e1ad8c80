#pragma once
/// @file
/// A point cloud with normals in the world frame, built from a single-view depth image, and voxel
/// downsampling.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "grasp/perception/depth_image.h"

namespace grasp {

/// Points and unit normals, both in the world frame W. `normals_W[i]` belongs to `points_W[i]`
/// and points toward the side the camera saw the surface from.
struct PointCloud {
  std::vector<Eigen::Vector3d> points_W;   ///< positions [m] in W
  std::vector<Eigen::Vector3d> normals_W;  ///< unit normals in W, same length as points_W

  std::size_t size() const { return points_W.size(); }
  bool empty() const { return points_W.empty(); }
  /// Appends one point and its normal.
  void Append(const Eigen::Vector3d& p_W, const Eigen::Vector3d& n_W) {
    points_W.push_back(p_W);
    normals_W.push_back(n_W);
  }
  /// Throws std::invalid_argument when the two arrays differ in length.
  void Validate() const;
};

/// How a depth image becomes a cloud.
struct PointCloudSettings {
  /// Use every `pixel_stride`-th pixel in u and v (1 = all pixels).
  int pixel_stride = 1;
  /// Distance [px] to the neighbours whose difference spans the surface tangents; 2 averages
  /// over a 5 x 5 patch, which keeps normals steady under millimetre depth noise.
  int normal_step_px = 2;
  /// Two pixels lie on one surface when their depths differ by at most this fraction of the
  /// depth (silhouette edges jump by much more).
  double max_depth_jump_ratio = 0.03;
};

/// Back-projects every measured pixel (depth > 0) of `image` into the world frame and estimates
/// its normal from image-grid neighbours (cross product of the u and v tangents, one-sided at
/// edges), oriented toward the camera. Pixels whose normal cannot be estimated (isolated pixels)
/// are dropped. Points come out in row-major pixel order.
/// Throws InputError when the depth matrix does not match the intrinsics or the intrinsics are
/// not positive; std::invalid_argument for bad settings.
PointCloud PointCloudFromDepthImage(const DepthImage& image,
                                    const PointCloudSettings& settings = {});

/// Replaces the points of each cubic voxel of edge `voxel_m` [m] by their mean (normals are
/// averaged and renormalised). Voxels are emitted in the order their first point appears, so the
/// result is deterministic. Throws std::invalid_argument if voxel_m <= 0 or the cloud is invalid.
PointCloud VoxelDownsample(const PointCloud& cloud, double voxel_m);

/// Selects the points with the given indices (in that order). Indices must be in range.
PointCloud SelectPoints(const PointCloud& cloud, const std::vector<int>& indices);

}  // namespace grasp
