#include "grasp/perception/depth_free_space.h"

#include <cmath>
#include <sstream>

#include "grasp/common/error.h"

namespace grasp {

DepthFreeSpace::DepthFreeSpace(DepthImage image, FreeSpaceSettings settings)
    : image_(std::move(image)), X_CW_(image_.X_WC.inverse()), settings_(settings) {
  const CameraIntrinsics& k = image_.intrinsics;
  if (image_.depth_m.rows() != k.height || image_.depth_m.cols() != k.width || !(k.fx > 0) ||
      !(k.fy > 0)) {
    std::ostringstream msg;
    msg << "depth image: depth_m is " << image_.depth_m.rows() << " x " << image_.depth_m.cols()
        << " but the intrinsics say " << k.height << " x " << k.width << " (fx " << k.fx << ", fy "
        << k.fy << ")";
    throw InputError(msg.str());
  }
  if (!(settings_.margin_m >= 0)) {
    throw InputError("FreeSpaceSettings: margin_m must be >= 0, got " +
                     std::to_string(settings_.margin_m));
  }
}

bool DepthFreeSpace::IsSeenEmpty(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_C = X_CW_ * p_W;
  if (!(p_C.z() > image_.intrinsics.near_m)) return false;
  const Eigen::Vector2d uv = image_.Project(p_C);
  const double u = std::round(uv.x());
  const double v = std::round(uv.y());
  if (!(u >= 0 && v >= 0 && u < image_.intrinsics.width && v < image_.intrinsics.height)) {
    return false;
  }
  const double measured = image_.depth_m(static_cast<int>(v), static_cast<int>(u));
  if (!(measured > 0)) return settings_.missing_is_empty;
  return measured > p_C.z() + settings_.margin_m;
}

}  // namespace grasp
