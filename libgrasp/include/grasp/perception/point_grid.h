#pragma once
/// @file
/// A uniform hash grid over a fixed point set for radius and nearest-neighbour queries.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace grasp {

/// Spatial index of a point set (any frame; queries are in the same frame). Immutable after
/// construction and safe to query from several threads.
class PointGrid {
 public:
  /// Indexes `points` in a dense grid of cubic cells of edge `cell_m` [m] over their bounding
  /// box (the edge grows when the box would need more than kMaxCells cells). AnyWithin and
  /// CountWithin scan every cell the ball reaches, so they are fastest with an edge about the
  /// radius; Nearest stops once no unvisited cell can hold a nearer point, so it is fastest with
  /// an edge near the typical nearest distance. Throws std::invalid_argument if cell_m <= 0 or a
  /// point is non-finite.
  PointGrid(std::vector<Eigen::Vector3d> points, double cell_m);

  /// Largest number of cells the dense grid allocates.
  static constexpr std::int64_t kMaxCells = std::int64_t{1} << 21;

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
  /// The cells a ball can reach, clipped to the grid, in lo..hi per axis; false when the ball
  /// misses the grid (or the query is bad: no points, non-finite p, negative radius).
  bool CellsOfBall(const Eigen::Vector3d& p, double radius_m, std::int64_t lo[3],
                   std::int64_t hi[3]) const;
  template <typename Visit>
  void ForEachNear(const Eigen::Vector3d& p, double radius_m, Visit&& visit) const;

  std::vector<Eigen::Vector3d> points_;
  double cell_m_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  // corner of cell (0, 0, 0)
  std::int64_t dims_[3] = {0, 0, 0};
  std::vector<int> order_;       // point indices grouped by cell
  std::vector<int> cell_start_;  // CSR offsets into order_, one per cell plus one
};

}  // namespace grasp
