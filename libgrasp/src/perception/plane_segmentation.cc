#include "grasp/perception/plane_segmentation.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "grasp/common/error.h"
#include "grasp/perception/point_grid.h"

namespace grasp {
namespace {

void RequirePlaneSetting(bool ok, const char* field, double value) {
  RequireSetting(ok, "PlaneSegmentationSettings", field, value);
}

// Plane through three points, normal flipped toward `up`; nullopt when they are (nearly) collinear.
std::optional<Plane> PlaneThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c, const Eigen::Vector3d& up) {
  Eigen::Vector3d n = (b - a).cross(c - a);
  const double norm = n.norm();
  if (!(norm > 1e-9)) return std::nullopt;
  n /= norm;
  if (n.dot(up) < 0) n = -n;
  return Plane{n, -n.dot(a)};
}

int CountInliers(const PointCloud& cloud, const Plane& plane, double tol) {
  int count = 0;
  for (const auto& p : cloud.points_W) count += std::abs(plane.SignedDistance(p)) <= tol ? 1 : 0;
  return count;
}

// Least-squares plane (smallest principal axis) through the inliers of `plane`.
Plane Refit(const PointCloud& cloud, const Plane& plane, double tol, const Eigen::Vector3d& up) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& p : cloud.points_W) {
    if (std::abs(plane.SignedDistance(p)) <= tol) {
      mean += p;
      ++n;
    }
  }
  if (n < 3) return plane;
  mean /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : cloud.points_W) {
    if (std::abs(plane.SignedDistance(p)) <= tol) cov += (p - mean) * (p - mean).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d normal = eig.eigenvectors().col(0);
  if (normal.dot(up) < 0) normal = -normal;
  return Plane{normal, -normal.dot(mean)};
}

std::optional<Plane> RansacPlane(const PointCloud& cloud, const PlaneSegmentationSettings& s,
                                 const Eigen::Vector3d& up, Rng& rng) {
  const double cos_tilt = std::cos(s.max_tilt_rad);
  std::optional<Plane> best;
  int best_count = -1;
  const auto n = static_cast<std::uint64_t>(cloud.size());
  for (int it = 0; it < s.ransac_iterations; ++it) {
    const auto& a = cloud.points_W[rng.UniformInt(n)];
    const auto& b = cloud.points_W[rng.UniformInt(n)];
    const auto& c = cloud.points_W[rng.UniformInt(n)];
    const auto plane = PlaneThrough(a, b, c, up);
    if (!plane || plane->normal_W.dot(up) < cos_tilt) continue;
    const int count = CountInliers(cloud, *plane, s.inlier_distance_m);
    if (count > best_count) {
      best_count = count;
      best = plane;
    }
  }
  if (!best || best_count < s.min_plane_points) return std::nullopt;
  return best;
}

}  // namespace

void PlaneSegmentationSettings::Validate() const {
  RequirePlaneSetting(ransac_iterations >= 1, "ransac_iterations", ransac_iterations);
  RequirePlaneSetting(inlier_distance_m > 0, "inlier_distance_m", inlier_distance_m);
  RequirePlaneSetting(max_tilt_rad >= 0 && max_tilt_rad < std::numbers::pi / 2, "max_tilt_rad",
                      max_tilt_rad);
  RequirePlaneSetting(up_W.allFinite() && up_W.norm() > 1e-9, "up_W (norm)", up_W.norm());
  RequirePlaneSetting(min_plane_points >= 3, "min_plane_points", min_plane_points);
  RequirePlaneSetting(min_height_m >= 0, "min_height_m", min_height_m);
  RequirePlaneSetting(max_height_m > min_height_m, "max_height_m", max_height_m);
  RequirePlaneSetting(neighbor_radius_m > 0, "neighbor_radius_m", neighbor_radius_m);
  RequirePlaneSetting(min_neighbors >= 0, "min_neighbors", min_neighbors);
}

PlaneSegmentation SegmentSupportPlane(const PointCloud& cloud_W,
                                      const PlaneSegmentationSettings& settings, Rng& rng) {
  settings.Validate();
  cloud_W.Validate();
  PlaneSegmentation result;
  if (static_cast<int>(cloud_W.size()) < settings.min_plane_points) return result;
  const Eigen::Vector3d up = settings.up_W.normalized();
  const auto coarse = RansacPlane(cloud_W, settings, up, rng);
  if (!coarse) return result;
  result.plane_found = true;
  result.plane = Refit(cloud_W, *coarse, settings.inlier_distance_m, up);
  result.num_plane_points = CountInliers(cloud_W, result.plane, settings.inlier_distance_m);

  std::vector<int> above;
  for (std::size_t i = 0; i < cloud_W.size(); ++i) {
    const double h = result.plane.SignedDistance(cloud_W.points_W[i]);
    if (h > settings.min_height_m && h < settings.max_height_m)
      above.push_back(static_cast<int>(i));
  }
  const PointCloud candidates = SelectPoints(cloud_W, above);
  const PointGrid grid(candidates.points_W, settings.neighbor_radius_m);
  std::vector<int> kept;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    // CountWithin includes the point itself.
    if (grid.CountWithin(candidates.points_W[i], settings.neighbor_radius_m) >
        settings.min_neighbors) {
      kept.push_back(static_cast<int>(i));
    }
  }
  result.objects = SelectPoints(candidates, kept);
  return result;
}

}  // namespace grasp
