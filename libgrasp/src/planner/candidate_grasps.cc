#include "grasp/planner/candidate_grasps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace grasp {
namespace {

void Require(bool ok, const char* field, double value) {
  if (!ok) {
    std::ostringstream msg;
    msg << "CandidateGraspSettings: bad " << field << " = " << value;
    throw std::invalid_argument(msg.str());
  }
}

// The points between the pads for a palm at depth z0 in the frame (origin, R).
struct Extent {
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -std::numeric_limits<double>::infinity();
  int count = 0;
};

}  // namespace

void CandidateGraspSettings::Validate() const {
  Require(num_seed_points >= 1, "num_seed_points", num_seed_points);
  Require(num_yaw_angles >= 1, "num_yaw_angles", num_yaw_angles);
  Require(approach_from_above || approach_from_camera, "approach_from_above/camera", 0);
  Require(pca_radius_m > 0, "pca_radius_m", pca_radius_m);
  Require(min_points_between >= 1, "min_points_between", min_points_between);
  Require(max_collision_points >= 0, "max_collision_points", max_collision_points);
  Require(table_clearance_m >= 0, "table_clearance_m", table_clearance_m);
  Require(up_W.allFinite() && up_W.norm() > 1e-9, "up_W (norm)", up_W.norm());
}

CandidateGraspGenerator::CandidateGraspGenerator(HandGeometry hand, CandidateGraspSettings settings)
    : hand_(hand), settings_(std::move(settings)) {
  hand_.Validate();
  settings_.Validate();
  settings_.up_W.normalize();
}

Eigen::Vector3d CandidateGraspGenerator::MinorAxis(const PointCloud& objects_W,
                                                   const Eigen::Vector3d& seed_W,
                                                   const Eigen::Vector3d& approach_W) const {
  // Any basis (e1, e2) of the plane orthogonal to the approach.
  const Eigen::Vector3d helper =
      std::abs(approach_W.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = approach_W.cross(helper).normalized();
  const Eigen::Vector3d e2 = approach_W.cross(e1);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> local;
  const double r2 = settings_.pca_radius_m * settings_.pca_radius_m;
  for (const auto& p : objects_W.points_W) {
    const Eigen::Vector3d d = p - seed_W;
    if (d.squaredNorm() > r2) continue;
    local.emplace_back(d.dot(e1), d.dot(e2));
    mean += local.back();
  }
  if (local.size() < 3) return e1;
  mean /= static_cast<double>(local.size());
  for (const auto& q : local) cov += (q - mean) * (q - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d minor = eig.eigenvectors().col(0);  // smallest eigenvalue first
  return minor.x() * e1 + minor.y() * e2;
}

std::optional<CandidateGrasp> CandidateGraspGenerator::Place(
    const PointCloud& objects_W, const Eigen::Vector3d& seed_W, const Eigen::Matrix3d& R_WH,
    const std::optional<Plane>& table) const {
  const double half_open = hand_.max_opening_m / 2;
  Eigen::Vector3d origin = seed_W;
  double z0 = 0.0;
  Extent extent;
  // Two passes: the second re-places the palm around the re-centred closing line.
  for (int pass = 0; pass < 2; ++pass) {
    double z_top = std::numeric_limits<double>::infinity();
    for (const auto& p : objects_W.points_W) {
      const Eigen::Vector3d q = R_WH.transpose() * (p - origin);
      if (std::abs(q.x()) <= half_open + hand_.finger_thickness_m &&
          std::abs(q.y()) <= hand_.palm_width_m / 2) {
        z_top = std::min(z_top, q.z());
      }
    }
    if (!std::isfinite(z_top)) return std::nullopt;
    z0 = z_top - hand_.palm_clearance_m;
    extent = Extent{};
    for (const auto& p : objects_W.points_W) {
      const Eigen::Vector3d q = R_WH.transpose() * (p - origin);
      if (std::abs(q.y()) <= hand_.finger_width_m / 2 && std::abs(q.x()) <= half_open &&
          q.z() >= z0 && q.z() <= z0 + hand_.finger_reach_m) {
        extent.x_min = std::min(extent.x_min, q.x());
        extent.x_max = std::max(extent.x_max, q.x());
        ++extent.count;
      }
    }
    if (extent.count < settings_.min_points_between) return std::nullopt;
    origin += R_WH.col(0) * ((extent.x_min + extent.x_max) / 2);
  }
  const double opening = extent.x_max - extent.x_min + 2 * hand_.preshape_margin_m;
  if (opening > hand_.max_opening_m) return std::nullopt;

  CandidateGrasp grasp;
  grasp.X_WH.linear() = R_WH;
  grasp.X_WH.translation() = origin + R_WH.col(2) * z0;
  grasp.opening_m = opening;
  if (table) {
    // Back the hand off along its approach axis until it clears the table, if that can help.
    const double deficit =
        settings_.table_clearance_m - MinHeightAboveTable(grasp.X_WH, opening, *table);
    const double descent = -R_WH.col(2).dot(table->normal_W);  // height lost per metre of approach
    if (deficit > 0) {
      if (descent < 0.1) return std::nullopt;
      grasp.X_WH.translation() -= R_WH.col(2) * (deficit / descent + 1e-6);
    }
  }
  for (const auto& p : objects_W.points_W) {
    grasp.num_points_between +=
        hand_.InClosingRegion(grasp.X_WH.inverse() * p, opening) ? 1 : 0;
  }
  if (grasp.num_points_between < settings_.min_points_between) return std::nullopt;
  if (CountCollisions(objects_W, grasp.X_WH, opening) > settings_.max_collision_points) {
    return std::nullopt;
  }
  return grasp;
}

int CandidateGraspGenerator::CountCollisions(const PointCloud& objects_W,
                                             const Eigen::Isometry3d& X_WH,
                                             double opening_m) const {
  const Eigen::Isometry3d X_HW = X_WH.inverse();
  int count = 0;
  for (const auto& p : objects_W.points_W) count += hand_.InHand(X_HW * p, opening_m) ? 1 : 0;
  return count;
}

double CandidateGraspGenerator::MinHeightAboveTable(const Eigen::Isometry3d& X_WH,
                                                    double opening_m, const Plane& table) const {
  const Eigen::Matrix3Xd corners_H = hand_.OutlineCorners(opening_m);
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < corners_H.cols(); ++i) {
    lowest = std::min(lowest, table.SignedDistance(X_WH * Eigen::Vector3d(corners_H.col(i))));
  }
  return lowest;
}

std::vector<CandidateGrasp> CandidateGraspGenerator::Generate(
    const PointCloud& objects_W, const Eigen::Vector3d& camera_position_W,
    const std::optional<Plane>& table, Rng& rng) const {
  objects_W.Validate();
  std::vector<CandidateGrasp> out;
  if (objects_W.empty()) return out;
  const Eigen::Vector3d up = settings_.up_W;
  for (int s = 0; s < settings_.num_seed_points; ++s) {
    const Eigen::Vector3d& seed = objects_W.points_W[rng.UniformInt(objects_W.size())];
    std::vector<Eigen::Vector3d> approaches;
    if (settings_.approach_from_above) approaches.push_back(-up);
    if (settings_.approach_from_camera) {
      const Eigen::Vector3d d = seed - camera_position_W;
      const Eigen::Vector3d horizontal = d - d.dot(up) * up;
      if (horizontal.norm() > 0.1 * d.norm()) approaches.push_back(horizontal.normalized());
    }
    for (const Eigen::Vector3d& z : approaches) {
      const Eigen::Vector3d minor = MinorAxis(objects_W, seed, z);
      for (int k = 0; k < settings_.num_yaw_angles; ++k) {
        const double yaw = std::numbers::pi * k / settings_.num_yaw_angles;
        const Eigen::Vector3d x = Eigen::AngleAxisd(yaw, z) * minor;
        const auto grasp = Place(objects_W, seed, HandRotation(z, x), table);
        if (grasp) out.push_back(*grasp);
      }
    }
  }
  return out;
}

}  // namespace grasp
