#pragma once
/// @file
/// Point-set tools shared by the prototype learner and the planner: rigid alignment (Kabsch and
/// trimmed point-to-point ICP) and a truncated chamfer distance.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/perception/point_grid.h"

namespace grasp {

/// The rigid transform X minimising sum |X * source[i] - target[i]|^2 (Kabsch, with reflection
/// guard). The two sets must have the same, non-zero length.
Eigen::Isometry3d KabschAlign(const std::vector<Eigen::Vector3d>& source,
                              const std::vector<Eigen::Vector3d>& target);

/// Trimmed point-to-point ICP: starting from `X_init`, repeatedly pairs each transformed source
/// point with its nearest target point within `max_distance_m` and re-solves Kabsch. Stops after
/// `iterations` or when fewer than 3 pairs are found. Returns the transform target <- source.
Eigen::Isometry3d AlignIcp(const std::vector<Eigen::Vector3d>& source, const PointGrid& target,
                           const Eigen::Isometry3d& X_init, int iterations, double max_distance_m);

/// Mean over `a` of the distance to the nearest point of `b`, each distance capped at `cap_m`
/// (a point with no neighbour within cap_m counts cap_m). 0 for empty `a`.
double MeanCappedDistance(const std::vector<Eigen::Vector3d>& a, const PointGrid& b, double cap_m);

}  // namespace grasp
