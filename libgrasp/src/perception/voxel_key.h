#pragma once
// Internal: exact 64-bit keys of integer voxel coordinates (21 bits per axis).

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include <Eigen/Core>

namespace grasp::internal {

/// Largest |voxel index| a key can hold.
inline constexpr std::int64_t kMaxVoxelIndex = (std::int64_t{1} << 20) - 1;

/// Integer voxel coordinate of `x` for voxels of edge `cell_m`; throws std::invalid_argument when
/// x is non-finite or too far from the origin to be keyed.
inline std::int64_t VoxelIndex(double x, double cell_m) {
  const double f = std::floor(x / cell_m);
  if (!std::isfinite(f) || std::abs(f) > static_cast<double>(kMaxVoxelIndex)) {
    std::ostringstream msg;
    msg << "point coordinate " << x << " m is non-finite or beyond the voxel range ("
        << kMaxVoxelIndex << " cells of " << cell_m << " m)";
    throw std::invalid_argument(msg.str());
  }
  return static_cast<std::int64_t>(f);
}

/// Exact key of voxel (ix, iy, iz); each |index| <= kMaxVoxelIndex.
inline std::uint64_t VoxelKey(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  constexpr std::int64_t kOffset = std::int64_t{1} << 20;
  return (static_cast<std::uint64_t>(ix + kOffset) << 42) |
         (static_cast<std::uint64_t>(iy + kOffset) << 21) |
         static_cast<std::uint64_t>(iz + kOffset);
}

/// Key of the voxel holding p.
inline std::uint64_t VoxelKeyOf(const Eigen::Vector3d& p, double cell_m) {
  return VoxelKey(VoxelIndex(p.x(), cell_m), VoxelIndex(p.y(), cell_m), VoxelIndex(p.z(), cell_m));
}

}  // namespace grasp::internal
