#include "grasp/perception/point_cloud.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "grasp/common/error.h"
#include "voxel_key.h"

namespace grasp {
namespace {

void ValidateImage(const DepthImage& image) {
  const CameraIntrinsics& k = image.intrinsics;
  if (k.width <= 0 || k.height <= 0 || !(k.fx > 0) || !(k.fy > 0)) {
    std::ostringstream msg;
    msg << "depth image: intrinsics must be positive (width " << k.width << ", height " << k.height
        << ", fx " << k.fx << ", fy " << k.fy << ")";
    throw InputError(msg.str());
  }
  if (image.depth_m.rows() != k.height || image.depth_m.cols() != k.width) {
    std::ostringstream msg;
    msg << "depth image: depth_m is " << image.depth_m.rows() << " x " << image.depth_m.cols()
        << " but the intrinsics say " << k.height << " x " << k.width;
    throw InputError(msg.str());
  }
}

// Reads the image's pixels as camera-frame points, with the surface-continuity test.
class PixelReader {
 public:
  PixelReader(const DepthImage& image, double jump_ratio) : image_(image), jump_(jump_ratio) {}

  // Camera-frame point at (u, v) if measured and on the same surface as depth z0.
  std::optional<Eigen::Vector3d> At(int u, int v, double z0) const {
    if (u < 0 || v < 0 || u >= image_.intrinsics.width || v >= image_.intrinsics.height) {
      return std::nullopt;
    }
    const double z = image_.depth_m(v, u);
    if (!(z > 0) || !std::isfinite(z) || std::abs(z - z0) > jump_ * z0) return std::nullopt;
    return image_.Unproject(u, v, z);
  }

  // Tangent along (du, dv) through pixel (u, v): central difference, one-sided at edges.
  std::optional<Eigen::Vector3d> Tangent(int u, int v, int du, int dv,
                                         const Eigen::Vector3d& p) const {
    const auto plus = At(u + du, v + dv, p.z());
    const auto minus = At(u - du, v - dv, p.z());
    if (plus && minus) return *plus - *minus;
    if (plus) return *plus - p;
    if (minus) return p - *minus;
    return std::nullopt;
  }

 private:
  const DepthImage& image_;
  double jump_;
};

}  // namespace

void PointCloud::Validate() const {
  if (points_W.size() != normals_W.size()) {
    std::ostringstream msg;
    msg << "PointCloud: " << points_W.size() << " points but " << normals_W.size() << " normals";
    throw std::invalid_argument(msg.str());
  }
}

PointCloud PointCloudFromDepthImage(const DepthImage& image, const PointCloudSettings& settings) {
  ValidateImage(image);
  if (settings.pixel_stride < 1 || settings.normal_step_px < 1 ||
      !(settings.max_depth_jump_ratio > 0)) {
    throw std::invalid_argument(
        "PointCloudSettings: pixel_stride and normal_step_px must be >= 1 and "
        "max_depth_jump_ratio > 0");
  }
  const PixelReader reader(image, settings.max_depth_jump_ratio);
  const Eigen::Matrix3d R_WC = image.X_WC.linear();
  const int s = settings.normal_step_px;
  PointCloud cloud;
  const auto max_points = static_cast<std::size_t>(image.depth_m.size());
  cloud.points_W.reserve(max_points);
  cloud.normals_W.reserve(max_points);
  for (int v = 0; v < image.intrinsics.height; v += settings.pixel_stride) {
    for (int u = 0; u < image.intrinsics.width; u += settings.pixel_stride) {
      const double z = image.depth_m(v, u);
      if (!(z > 0) || !std::isfinite(z)) continue;
      const Eigen::Vector3d p_C = image.Unproject(u, v, z);
      const auto t_u = reader.Tangent(u, v, s, 0, p_C);
      const auto t_v = reader.Tangent(u, v, 0, s, p_C);
      if (!t_u || !t_v) continue;
      Eigen::Vector3d n_C = t_u->cross(*t_v);
      const double norm = n_C.norm();
      if (!(norm > 1e-12)) continue;
      n_C /= norm;
      if (n_C.dot(-p_C) < 0) n_C = -n_C;  // face the camera (its origin is at 0 in C)
      cloud.Append(image.X_WC * p_C, R_WC * n_C);
    }
  }
  return cloud;
}

PointCloud VoxelDownsample(const PointCloud& cloud, double voxel_m) {
  cloud.Validate();
  if (!(voxel_m > 0)) {
    throw std::invalid_argument("VoxelDownsample: voxel_m must be > 0, got " +
                                std::to_string(voxel_m));
  }
  struct Accumulator {
    Eigen::Vector3d p_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d n_sum = Eigen::Vector3d::Zero();
    int count = 0;
  };
  std::unordered_map<std::uint64_t, int> slot_of_voxel;
  std::vector<Accumulator> slots;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d& p = cloud.points_W[i];
    const std::uint64_t key = internal::VoxelKeyOf(p, voxel_m);
    const auto [it, inserted] = slot_of_voxel.try_emplace(key, static_cast<int>(slots.size()));
    if (inserted) slots.emplace_back();
    Accumulator& acc = slots[static_cast<std::size_t>(it->second)];
    acc.p_sum += p;
    acc.n_sum += cloud.normals_W[i];
    ++acc.count;
  }
  PointCloud out;
  out.points_W.reserve(slots.size());
  out.normals_W.reserve(slots.size());
  for (const Accumulator& acc : slots) {
    const double n_norm = acc.n_sum.norm();
    out.Append(acc.p_sum / acc.count,
               n_norm > 1e-12 ? Eigen::Vector3d(acc.n_sum / n_norm) : Eigen::Vector3d::UnitZ());
  }
  return out;
}

PointCloud SelectPoints(const PointCloud& cloud, const std::vector<int>& indices) {
  cloud.Validate();
  PointCloud out;
  out.points_W.reserve(indices.size());
  out.normals_W.reserve(indices.size());
  for (const int i : indices) {
    GRASP_DEMAND(i >= 0 && static_cast<std::size_t>(i) < cloud.size(), "SelectPoints: bad index");
    out.Append(cloud.points_W[static_cast<std::size_t>(i)],
               cloud.normals_W[static_cast<std::size_t>(i)]);
  }
  return out;
}

}  // namespace grasp
