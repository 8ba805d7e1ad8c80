#pragma once
/// @file
/// Table (support plane) segmentation by RANSAC plane fitting on a point cloud.

#include <Eigen/Core>

#include "grasp/common/random.h"
#include "grasp/perception/point_cloud.h"

namespace grasp {

/// The plane {p : normal_W . p + offset_m = 0}; `normal_W` is a unit vector pointing to the side
/// the objects stand on (the camera's side).
struct Plane {
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();  ///< unit normal in W
  double offset_m = 0.0;                                ///< [m]

  /// Signed distance [m] of p_W from the plane, positive on the normal's side.
  double SignedDistance(const Eigen::Vector3d& p_W) const { return normal_W.dot(p_W) + offset_m; }
};

/// Parameters of the support-plane search. Defaults suit a tabletop seen from 0.5-1.5 m with
/// millimetre depth noise.
struct PlaneSegmentationSettings {
  int ransac_iterations = 200;       ///< plane hypotheses drawn
  double inlier_distance_m = 0.006;  ///< |distance| counted as "on the plane" [m]
  /// The support plane's normal must be within this angle [rad] of `up_W` (a table is roughly
  /// horizontal; this keeps a box's side face from winning).
  double max_tilt_rad = 0.35;
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();  ///< gravity-up direction in W
  int min_plane_points = 100;                       ///< fewer inliers: no support plane found
  /// Object points lie between these heights [m] above the plane. The lower bound sits above the
  /// inlier band so that the plane's noisy points do not leak into the object.
  double min_height_m = 0.008;
  double max_height_m = 0.6;
  /// Outlier removal on the object points: a point needs `min_neighbors` others within
  /// `neighbor_radius_m` to be kept (speckle above the table is not an object).
  double neighbor_radius_m = 0.012;
  int min_neighbors = 3;

  /// Throws std::invalid_argument naming the bad field.
  void Validate() const;
};

/// Result of SegmentSupportPlane.
struct PlaneSegmentation {
  bool plane_found = false;  ///< false: no plane with enough inliers; `objects` is then empty
  Plane plane;               ///< the support plane (least-squares refit on its inliers)
  int num_plane_points = 0;  ///< inliers of the final plane
  PointCloud objects;        ///< points above the plane, outliers removed
};

/// Finds the dominant near-horizontal plane by RANSAC (hypotheses from 3 points drawn with `rng`),
/// refits it by least squares on its inliers, and returns the points above it. Uses only the
/// cloud (no simulator state). Deterministic for a given rng state.
/// Throws std::invalid_argument for bad settings or an invalid cloud.
PlaneSegmentation SegmentSupportPlane(const PointCloud& cloud_W,
                                      const PlaneSegmentationSettings& settings, Rng& rng);

}  // namespace grasp
