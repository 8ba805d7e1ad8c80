#include "grasp/perception/point_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "voxel_key.h"

namespace grasp {

PointGrid::PointGrid(std::vector<Eigen::Vector3d> points, double cell_m)
    : points_(std::move(points)), cell_m_(cell_m) {
  if (!(cell_m_ > 0)) {
    throw std::invalid_argument("PointGrid: cell_m must be > 0, got " + std::to_string(cell_m_));
  }
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    keyed.emplace_back(internal::VoxelKeyOf(points_[i], cell_m_), static_cast<int>(i));
  }
  std::sort(keyed.begin(), keyed.end());
  order_.reserve(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    order_.push_back(keyed[i].second);
    auto [it, inserted] = cells_.try_emplace(keyed[i].first, static_cast<int>(i),
                                             static_cast<int>(i) + 1);
    if (!inserted) it->second.second = static_cast<int>(i) + 1;
  }
}

std::int64_t PointGrid::CellIndex(double x) const {
  const double f = std::floor(x / cell_m_);
  // Queries far outside the key range simply find nothing there; clamp to stay representable.
  const double limit = static_cast<double>(internal::kMaxVoxelIndex);
  return static_cast<std::int64_t>(std::clamp(f, -limit, limit));
}

template <typename Visit>
void PointGrid::ForEachNear(const Eigen::Vector3d& p, double radius_m, Visit&& visit) const {
  if (points_.empty() || !p.allFinite() || !(radius_m >= 0)) return;
  const double r2 = radius_m * radius_m;
  std::int64_t lo[3];
  std::int64_t hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = CellIndex(p[a] - radius_m);
    hi[a] = CellIndex(p[a] + radius_m);
  }
  for (std::int64_t ix = lo[0]; ix <= hi[0]; ++ix) {
    for (std::int64_t iy = lo[1]; iy <= hi[1]; ++iy) {
      for (std::int64_t iz = lo[2]; iz <= hi[2]; ++iz) {
        const auto it = cells_.find(Key(ix, iy, iz));
        if (it == cells_.end()) continue;
        for (int k = it->second.first; k < it->second.second; ++k) {
          const int i = order_[static_cast<std::size_t>(k)];
          const double d2 = (points_[static_cast<std::size_t>(i)] - p).squaredNorm();
          if (d2 <= r2 && visit(i, d2)) return;
        }
      }
    }
  }
}

std::uint64_t PointGrid::Key(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  return internal::VoxelKey(ix, iy, iz);
}

bool PointGrid::AnyWithin(const Eigen::Vector3d& p, double radius_m) const {
  bool found = false;
  ForEachNear(p, radius_m, [&](int, double) { return found = true; });
  return found;
}

int PointGrid::CountWithin(const Eigen::Vector3d& p, double radius_m) const {
  int count = 0;
  ForEachNear(p, radius_m, [&](int, double) {
    ++count;
    return false;
  });
  return count;
}

int PointGrid::Nearest(const Eigen::Vector3d& p, double radius_m, double* distance_m) const {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  ForEachNear(p, radius_m, [&](int i, double d2) {
    if (d2 < best_d2 || (d2 == best_d2 && i < best)) {
      best = i;
      best_d2 = d2;
    }
    return false;
  });
  if (distance_m != nullptr) *distance_m = best >= 0 ? std::sqrt(best_d2) : radius_m;
  return best;
}

}  // namespace grasp
