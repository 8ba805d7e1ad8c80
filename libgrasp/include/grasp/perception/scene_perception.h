#pragma once
/// @file
/// The whole perception step of one single-view observation: depth image -> world cloud with
/// normals -> voxel grid -> support plane removed -> object points, plus the free-space model.

#include <optional>

#include "grasp/common/random.h"
#include "grasp/perception/depth_free_space.h"
#include "grasp/perception/depth_image.h"
#include "grasp/perception/plane_segmentation.h"
#include "grasp/perception/point_cloud.h"

namespace grasp {

/// Settings of PerceiveScene.
struct PerceptionSettings {
  PointCloudSettings cloud;                ///< depth image -> cloud
  double voxel_m = 0.004;                  ///< downsampling voxel edge [m]
  PlaneSegmentationSettings segmentation;  ///< support plane
  FreeSpaceSettings free_space;            ///< seen-empty test
  /// Throws std::invalid_argument naming the bad field.
  void Validate() const;
};

/// What the planner knows about a scene: only what one depth image shows.
struct PerceivedScene {
  PointCloud cloud_W;          ///< the downsampled cloud of everything seen
  PointCloud objects_W;        ///< points above the support plane
  std::optional<Plane> table;  ///< the support plane, if one was found
  DepthFreeSpace free_space;   ///< seen-empty queries on the original image
  Eigen::Vector3d camera_position_W() const { return free_space.camera_position_W(); }
};

/// Runs the perception pipeline on `image`; `rng` drives RANSAC. When no support plane is found,
/// `objects_W` holds the whole downsampled cloud. Throws InputError for a malformed image.
PerceivedScene PerceiveScene(const DepthImage& image, const PerceptionSettings& settings, Rng& rng);

}  // namespace grasp
