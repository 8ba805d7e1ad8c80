#include "grasp/perception/point_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace grasp {

PointGrid::PointGrid(std::vector<Eigen::Vector3d> points, double cell_m)
    : points_(std::move(points)), cell_m_(cell_m) {
  if (!(cell_m_ > 0) || !std::isfinite(cell_m_)) {
    throw std::invalid_argument("PointGrid: cell_m must be > 0, got " + std::to_string(cell_m_));
  }
  if (points_.empty()) return;
  Eigen::Vector3d lo = points_[0];
  Eigen::Vector3d hi = points_[0];
  for (const auto& p : points_) {
    if (!p.allFinite()) throw std::invalid_argument("PointGrid: non-finite point");
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  origin_ = lo;
  // Grow the cell edge until the dense grid fits the cell budget.
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) cells *= std::floor((hi[a] - lo[a]) / cell_m_) + 1;
    if (cells <= static_cast<double>(kMaxCells)) break;
    cell_m_ *= 1.5;
  }
  for (int a = 0; a < 3; ++a) {
    dims_[a] = static_cast<std::int64_t>(std::floor((hi[a] - lo[a]) / cell_m_)) + 1;
  }
  auto cell_of = [&](const Eigen::Vector3d& p) {
    std::int64_t id = 0;
    for (int a = 0; a < 3; ++a) {
      const auto i = std::min<std::int64_t>(
          static_cast<std::int64_t>((p[a] - origin_[a]) / cell_m_), dims_[a] - 1);
      id = id * dims_[a] + i;
    }
    return static_cast<std::size_t>(id);
  };
  cell_start_.assign(static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]) + 1, 0);
  for (const auto& p : points_) ++cell_start_[cell_of(p) + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  order_.assign(points_.size(), 0);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    order_[static_cast<std::size_t>(fill[cell_of(points_[i])]++)] = static_cast<int>(i);
  }
}

bool PointGrid::CellsOfBall(const Eigen::Vector3d& p, double radius_m, std::int64_t lo[3],
                            std::int64_t hi[3]) const {
  if (points_.empty() || !p.allFinite() || !(radius_m >= 0)) return false;
  for (int a = 0; a < 3; ++a) {
    const double l = std::floor((p[a] - radius_m - origin_[a]) / cell_m_);
    const double h = std::floor((p[a] + radius_m - origin_[a]) / cell_m_);
    if (h < 0 || l > static_cast<double>(dims_[a] - 1)) return false;  // the ball misses the grid
    lo[a] = static_cast<std::int64_t>(std::max(l, 0.0));
    hi[a] = static_cast<std::int64_t>(std::min(h, static_cast<double>(dims_[a] - 1)));
  }
  return true;
}

template <typename Visit>
void PointGrid::ForEachNear(const Eigen::Vector3d& p, double radius_m, Visit&& visit) const {
  std::int64_t lo[3];
  std::int64_t hi[3];
  if (!CellsOfBall(p, radius_m, lo, hi)) return;
  const double r2 = radius_m * radius_m;
  for (std::int64_t ix = lo[0]; ix <= hi[0]; ++ix) {
    for (std::int64_t iy = lo[1]; iy <= hi[1]; ++iy) {
      const std::int64_t row = (ix * dims_[1] + iy) * dims_[2];
      const auto begin =
          static_cast<std::size_t>(cell_start_[static_cast<std::size_t>(row + lo[2])]);
      const auto end =
          static_cast<std::size_t>(cell_start_[static_cast<std::size_t>(row + hi[2] + 1)]);
      for (std::size_t k = begin; k < end; ++k) {
        const int i = order_[k];
        const double d2 = (points_[static_cast<std::size_t>(i)] - p).squaredNorm();
        if (d2 <= r2 && visit(i, d2)) return;
      }
    }
  }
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

// The cells are visited in shells of growing Chebyshev distance around the query's cell, and the
// search stops once every cell not yet visited lies farther than the best point found: the same
// point as a scan of the whole ball (ties included), after a few cells when the nearest is close.
int PointGrid::Nearest(const Eigen::Vector3d& p, double radius_m, double* distance_m) const {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  auto write_distance = [&] {
    if (distance_m != nullptr) *distance_m = best >= 0 ? std::sqrt(best_d2) : radius_m;
    return best;
  };
  std::int64_t lo[3];
  std::int64_t hi[3];
  if (!CellsOfBall(p, radius_m, lo, hi)) return write_distance();
  const double r2 = radius_m * radius_m;
  std::int64_t centre[3];  // the query's cell, clamped into the ball's cells
  for (int a = 0; a < 3; ++a) {
    const double c = std::floor((p[a] - origin_[a]) / cell_m_);
    centre[a] = static_cast<std::int64_t>(
        std::clamp(c, static_cast<double>(lo[a]), static_cast<double>(hi[a])));
  }
  // A point's cell comes from a rounded division, so it may sit a rounding error outside the
  // cell's planes: the bound on the unvisited cells is lowered by a margin far above that error.
  const double margin = 1e-9 * (cell_m_ + (p - origin_).cwiseAbs().maxCoeff());
  auto visit_row = [&](std::int64_t ix, std::int64_t iy, std::int64_t z0, std::int64_t z1) {
    const std::int64_t row = (ix * dims_[1] + iy) * dims_[2];
    const auto begin = static_cast<std::size_t>(cell_start_[static_cast<std::size_t>(row + z0)]);
    const auto end = static_cast<std::size_t>(cell_start_[static_cast<std::size_t>(row + z1 + 1)]);
    for (std::size_t k = begin; k < end; ++k) {
      const int i = order_[k];
      const double d2 = (points_[static_cast<std::size_t>(i)] - p).squaredNorm();
      if (d2 <= r2 && (d2 < best_d2 || (d2 == best_d2 && i < best))) {
        best = i;
        best_d2 = d2;
      }
    }
  };
  for (std::int64_t s = 0;; ++s) {
    std::int64_t slo[3];  // this shell's box, within the ball's
    std::int64_t shi[3];
    for (int a = 0; a < 3; ++a) {
      slo[a] = std::max(lo[a], centre[a] - s);
      shi[a] = std::min(hi[a], centre[a] + s);
    }
    for (std::int64_t ix = slo[0]; ix <= shi[0]; ++ix) {
      for (std::int64_t iy = slo[1]; iy <= shi[1]; ++iy) {
        if (ix == centre[0] - s || ix == centre[0] + s || iy == centre[1] - s ||
            iy == centre[1] + s) {
          visit_row(ix, iy, slo[2], shi[2]);  // a face of the shell: its whole z row
        } else {  // inside in x and y: only the two z ends belong to the shell
          if (centre[2] - s >= lo[2]) visit_row(ix, iy, centre[2] - s, centre[2] - s);
          if (centre[2] + s <= hi[2]) visit_row(ix, iy, centre[2] + s, centre[2] + s);
        }
      }
    }
    // Distance from p to the nearest cell outside the visited box that the ball still reaches.
    double next = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      if (centre[a] - s > lo[a]) {
        next = std::min(next, p[a] - (origin_[a] + static_cast<double>(centre[a] - s) * cell_m_));
      }
      if (centre[a] + s < hi[a]) {
        next = std::min(next, origin_[a] + static_cast<double>(centre[a] + s + 1) * cell_m_ - p[a]);
      }
    }
    if (next == std::numeric_limits<double>::infinity()) break;  // the whole ball is visited
    next = std::max(next - margin, 0.0);
    if (next * next > std::min(best_d2, r2)) break;
  }
  return write_distance();
}

}  // namespace grasp
