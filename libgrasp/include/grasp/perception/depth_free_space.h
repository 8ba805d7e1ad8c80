#pragma once
/// @file
/// Free space as one depth image sees it: a point is "seen empty" when the camera looked through
/// it and measured a surface clearly behind it.

#include <Eigen/Core>

#include "grasp/perception/depth_image.h"

namespace grasp {

/// Parameters of the free-space test.
struct FreeSpaceSettings {
  /// The measured depth must exceed the point's depth by more than this [m] for the point to be
  /// empty; it absorbs depth noise and the surface thickness a point sample stands for.
  double margin_m = 0.01;
  /// Pixels without a measurement (depth 0: dropout, out of range) count as empty when true and
  /// as unknown when false. Dropout is common at silhouettes, so the default is unknown.
  bool missing_is_empty = false;
};

/// Answers "is world point p seen as empty by the camera?" from a copy of one depth image.
/// Immutable and thread-safe after construction.
class DepthFreeSpace {
 public:
  /// Throws InputError when the depth matrix does not match the intrinsics.
  DepthFreeSpace(DepthImage image, FreeSpaceSettings settings = {});

  /// True when p_W projects into the image in front of the camera and the depth measured at its
  /// pixel (nearest pixel) is farther than p's depth plus the margin. Points outside the view,
  /// behind the camera, or behind a measured surface are not seen empty (unknown or occupied).
  bool IsSeenEmpty(const Eigen::Vector3d& p_W) const;

  /// The camera's optical centre in W [m].
  Eigen::Vector3d camera_position_W() const { return image_.X_WC.translation(); }
  const DepthImage& image() const { return image_; }
  const FreeSpaceSettings& settings() const { return settings_; }

 private:
  DepthImage image_;
  Eigen::Isometry3d X_CW_;
  FreeSpaceSettings settings_;
};

}  // namespace grasp
