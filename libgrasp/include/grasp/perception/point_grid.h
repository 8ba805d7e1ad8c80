#pragma once
/// @file
/// A uniform hash grid over a fixed point set for radius and nearest-neighbour queries.

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace grasp {

/// Spatial index of a point set (any frame; queries are in the same frame). Immutable after
/// construction and safe to query from several threads.
class PointGrid {
 public:
  /// Indexes `points` in cubic cells of edge `cell_m` [m]. Queries are fastest when their radius
  /// is at most `cell_m`. Throws std::invalid_argument if cell_m <= 0 or a point is non-finite or
  /// farther than about 1e6 cells from the origin.
  PointGrid(std::vector<Eigen::Vector3d> points, double cell_m);

  /// Number of indexed points.
  int size() const { return static_cast<int>(points_.size()); }
  /// Point i as given to the constructor.
  const Eigen::Vector3d& point(int i) const { return points_[static_cast<std::size_t>(i)]; }
  /// True when some indexed point lies within `radius_m` of `p`.
  bool AnyWithin(const Eigen::Vector3d& p, double radius_m) const;
  /// Number of indexed points within `radius_m` of `p`.
  int CountWithin(const Eigen::Vector3d& p, double radius_m) const;
  /// Index of the nearest point within `radius_m` of `p` (ties: lowest index), or -1. Writes its
  /// distance [m] to `distance_m` when given.
  int Nearest(const Eigen::Vector3d& p, double radius_m, double* distance_m = nullptr) const;

 private:
  template <typename Visit>
  void ForEachNear(const Eigen::Vector3d& p, double radius_m, Visit&& visit) const;
  std::int64_t CellIndex(double x) const;
  static std::uint64_t Key(std::int64_t ix, std::int64_t iy, std::int64_t iz);

  std::vector<Eigen::Vector3d> points_;
  double cell_m_;
  std::vector<int> order_;  // point indices sorted by cell key
  std::unordered_map<std::uint64_t, std::pair<int, int>> cells_;  // key -> [begin, end) in order_
};

}  // namespace grasp
