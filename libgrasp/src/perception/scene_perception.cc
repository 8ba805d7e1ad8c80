#include "grasp/perception/scene_perception.h"

#include <stdexcept>
#include <string>

namespace grasp {

void PerceptionSettings::Validate() const {
  if (!(voxel_m > 0)) {
    throw std::invalid_argument("PerceptionSettings: voxel_m must be > 0, got " +
                                std::to_string(voxel_m));
  }
  segmentation.Validate();
}

PerceivedScene PerceiveScene(const DepthImage& image, const PerceptionSettings& settings,
                             Rng& rng) {
  settings.Validate();
  DepthFreeSpace free_space(image, settings.free_space);
  PointCloud cloud =
      VoxelDownsample(PointCloudFromDepthImage(image, settings.cloud), settings.voxel_m);
  PlaneSegmentation segmentation = SegmentSupportPlane(cloud, settings.segmentation, rng);
  std::optional<Plane> table;
  PointCloud objects;
  if (segmentation.plane_found) {
    table = segmentation.plane;
    objects = std::move(segmentation.objects);
  } else {
    objects = cloud;
  }
  return PerceivedScene{std::move(cloud), std::move(objects), table, std::move(free_space)};
}

}  // namespace grasp
