#include "grasp/planner/candidate_grasps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "grasp/common/error.h"

namespace grasp {
namespace {

void RequireCandidateSetting(bool ok, const char* field, double value) {
  RequireSetting(ok, "CandidateGraspSettings", field, value);
}

// The x_A range and the number of the cloud points that lie in a box of the hand frame.
struct Extent {
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -std::numeric_limits<double>::infinity();
  int count = 0;
};

// The nearest and the farthest seen point along the approach (z_A) in the hand's footprint.
struct DepthRange {
  double z_top = std::numeric_limits<double>::infinity();
  double z_far = -std::numeric_limits<double>::infinity();
};

// The points between the pads for a palm at depth z0, and the y_A range of the part there.
struct PadSpan {
  Extent between;
  double y_min = std::numeric_limits<double>::infinity();
  double y_max = -std::numeric_limits<double>::infinity();
};

// Where the placement passes put the hand with orientation R_WA: the closing line's plane
// z_A = 0 passes through origin_W, the palm's face lies at z_A = z0, and `between` holds the
// points between the pads there.
struct HandPlacement {
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();
  double z0 = 0.0;
  Extent between;
};

constexpr int kPlacementPasses = 3;

// The depth range of the points in the footprint of the open hand (|x_A| <= half the maximum
// opening + the finger thickness, |y_A| <= half the palm width) in the frame (origin_W, R_WA);
// z_top is infinite when the footprint holds no point.
DepthRange FootprintDepthRange(const PointCloud& objects_W, const Eigen::Vector3d& origin_W,
                               const Eigen::Matrix3d& R_WA, const HandGeometry& hand) {
  const double half_open = hand.max_opening_m / 2;
  DepthRange range;
  for (const auto& p : objects_W.points_W) {
    const Eigen::Vector3d q = R_WA.transpose() * (p - origin_W);
    if (std::abs(q.x()) <= half_open + hand.finger_thickness_m &&
        std::abs(q.y()) <= hand.palm_width_m / 2) {
      range.z_top = std::min(range.z_top, q.z());
      range.z_far = std::max(range.z_far, q.z());
    }
  }
  return range;
}

// The width across the pads of the part within the fingers' reach of its first point z_top.
Extent FrontExtent(const PointCloud& objects_W, const Eigen::Vector3d& origin_W,
                   const Eigen::Matrix3d& R_WA, const HandGeometry& hand, double z_top) {
  const double half_open = hand.max_opening_m / 2;
  Extent front;
  for (const auto& p : objects_W.points_W) {
    const Eigen::Vector3d q = R_WA.transpose() * (p - origin_W);
    if (std::abs(q.y()) <= hand.finger_width_m / 2 && std::abs(q.x()) <= half_open &&
        q.z() >= z_top && q.z() <= z_top + hand.finger_reach_m) {
      front.x_min = std::min(front.x_min, q.x());
      front.x_max = std::max(front.x_max, q.x());
      ++front.count;
    }
  }
  return front;
}

// The palm's depth z0 along the approach. The pads aim at the part's middle along the approach:
// half its seen depth, or half its width (the far side of a part seen from the front is
// missing), whichever is deeper; the palm never comes nearer than palm_clearance_m. An
// encompassing grasp keeps the palm palm_clearance_m before the part's first point.
double PalmDepth(const HandGeometry& hand, GraspType type, const DepthRange& range,
                 const Extent& front) {
  const double depth = std::max(range.z_far - range.z_top, front.x_max - front.x_min) / 2;
  return type == GraspType::kEncompass ? range.z_top - hand.palm_clearance_m
                                       : std::min(range.z_top - hand.palm_clearance_m,
                                                  range.z_top + depth - hand.pad_center_z_m);
}

// The points between the pads (within the finger width of the closing line) for a palm at depth
// z0, and the part's y_A range within half the hand's maximum opening of the closing line.
PadSpan SpanBetweenPads(const PointCloud& objects_W, const Eigen::Vector3d& origin_W,
                        const Eigen::Matrix3d& R_WA, const HandGeometry& hand, double z0) {
  const double half_open = hand.max_opening_m / 2;
  PadSpan span;
  for (const auto& p : objects_W.points_W) {
    const Eigen::Vector3d q = R_WA.transpose() * (p - origin_W);
    if (std::abs(q.x()) > half_open || q.z() < z0 || q.z() > z0 + hand.finger_reach_m) continue;
    if (std::abs(q.y()) <= hand.finger_width_m / 2) {
      span.between.x_min = std::min(span.between.x_min, q.x());
      span.between.x_max = std::max(span.between.x_max, q.x());
      ++span.between.count;
    }
    if (std::abs(q.y()) <= half_open) {
      span.y_min = std::min(span.y_min, q.y());
      span.y_max = std::max(span.y_max, q.y());
    }
  }
  return span;
}

// Places the hand with orientation R_WA on the part around seed_W in kPlacementPasses passes,
// each re-placing it around the part found by the previous one: the palm at PalmDepth, the
// closing line centred on the points between the pads and, along y_A, on the part's extent.
// nullopt when the footprint is empty or fewer than `min_points_between` points lie in front of
// or between the pads.
std::optional<HandPlacement> PlaceOnPart(const PointCloud& objects_W, const Eigen::Vector3d& seed_W,
                                         const Eigen::Matrix3d& R_WA, const HandGeometry& hand,
                                         GraspType type, int min_points_between) {
  HandPlacement placed;
  placed.origin_W = seed_W;
  for (int pass = 0; pass < kPlacementPasses; ++pass) {
    const DepthRange range = FootprintDepthRange(objects_W, placed.origin_W, R_WA, hand);
    if (!std::isfinite(range.z_top)) return std::nullopt;
    const Extent front = FrontExtent(objects_W, placed.origin_W, R_WA, hand, range.z_top);
    if (front.count < min_points_between) return std::nullopt;
    placed.z0 = PalmDepth(hand, type, range, front);
    const PadSpan span = SpanBetweenPads(objects_W, placed.origin_W, R_WA, hand, placed.z0);
    placed.between = span.between;
    if (placed.between.count < min_points_between) return std::nullopt;
    placed.origin_W += R_WA.col(0) * ((placed.between.x_min + placed.between.x_max) / 2) +
                       R_WA.col(1) * ((span.y_min + span.y_max) / 2);
  }
  return placed;
}

// Moves a hand pose X_WA (orientation R_WA) that lies `deficit_m` too low above `table`: up along
// +-y_A when that axis is within 60 degrees of the table normal (side approaches), else back
// along its approach axis when the approach descends at least 0.1 m per metre. False when
// neither helps.
bool RaiseAboveTable(const Eigen::Matrix3d& R_WA, const Plane& table, double deficit_m,
                     Eigen::Isometry3d& X_WA) {
  const double rise = R_WA.col(1).dot(table.normal_W);      // height gained per metre along y_A
  const double descent = -R_WA.col(2).dot(table.normal_W);  // height lost per metre of approach
  if (std::abs(rise) > 0.5) {
    X_WA.translation() += R_WA.col(1) * (deficit_m / rise + std::copysign(1e-6, rise));
  } else if (descent >= 0.1) {
    X_WA.translation() -= R_WA.col(2) * (deficit_m / descent + 1e-6);
  } else {
    return false;
  }
  return true;
}

}  // namespace

void CandidateGraspSettings::Validate() const {
  RequireCandidateSetting(num_seed_points >= 1, "num_seed_points", num_seed_points);
  RequireCandidateSetting(num_yaw_angles >= 1, "num_yaw_angles", num_yaw_angles);
  RequireCandidateSetting(approach_from_above || approach_from_camera, "approach_from_above/camera",
                          0);
  RequireCandidateSetting(pca_radius_m > 0, "pca_radius_m", pca_radius_m);
  RequireCandidateSetting(min_points_between >= 1, "min_points_between", min_points_between);
  RequireCandidateSetting(max_collision_points >= 0, "max_collision_points", max_collision_points);
  RequireCandidateSetting(table_clearance_m >= 0, "table_clearance_m", table_clearance_m);
  RequireCandidateSetting(up_W.allFinite() && up_W.norm() > 1e-9, "up_W (norm)", up_W.norm());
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

std::optional<CandidateGrasp> CandidateGraspGenerator::Place(const PointCloud& objects_W,
                                                             const Eigen::Vector3d& seed_W,
                                                             const Eigen::Matrix3d& R_WA,
                                                             const std::optional<Plane>& table,
                                                             GraspType type) const {
  const std::optional<HandPlacement> placed =
      PlaceOnPart(objects_W, seed_W, R_WA, hand_, type, settings_.min_points_between);
  if (!placed) return std::nullopt;
  const double opening =
      placed->between.x_max - placed->between.x_min + 2 * hand_.preshape_margin_m;
  if (opening > hand_.max_opening_m) return std::nullopt;

  CandidateGrasp grasp;
  grasp.X_WA.linear() = R_WA;
  grasp.X_WA.translation() = placed->origin_W + R_WA.col(2) * placed->z0;
  grasp.opening_m = opening;
  if (table) {
    // A hand below the table is moved out of it (RaiseAboveTable); an encompassing grasp is
    // rejected instead.
    const double deficit =
        settings_.table_clearance_m - MinHeightAboveTable(grasp.X_WA, opening, *table);
    if (deficit > 0 &&
        (type == GraspType::kEncompass || !RaiseAboveTable(R_WA, *table, deficit, grasp.X_WA))) {
      return std::nullopt;
    }
  }
  for (const auto& p : objects_W.points_W) {
    grasp.num_points_between += hand_.InClosingRegion(grasp.X_WA.inverse() * p, opening) ? 1 : 0;
  }
  if (grasp.num_points_between < settings_.min_points_between) return std::nullopt;
  if (CountCollisions(objects_W, grasp.X_WA, opening) > settings_.max_collision_points) {
    return std::nullopt;
  }
  grasp.type = type;
  grasp.max_wrist_travel_m = WristTravel(objects_W, grasp.X_WA, opening);
  return grasp;
}

double CandidateGraspGenerator::WristTravel(const PointCloud& objects_W,
                                            const Eigen::Isometry3d& X_WA, double opening_m) const {
  const Eigen::Isometry3d X_AW = X_WA.inverse();
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& p : objects_W.points_W) {
    const Eigen::Vector3d q = X_AW * p;
    if (std::abs(q.x()) <= opening_m / 2 + hand_.finger_thickness_m &&
        std::abs(q.y()) <= hand_.palm_width_m / 2 && q.z() >= 0) {
      nearest = std::min(nearest, q.z());
    }
  }
  if (!std::isfinite(nearest)) return 0.0;
  return std::max(0.0, nearest - hand_.palm_clearance_m);
}

int CandidateGraspGenerator::CountCollisions(const PointCloud& objects_W,
                                             const Eigen::Isometry3d& X_WA,
                                             double opening_m) const {
  const Eigen::Isometry3d X_AW = X_WA.inverse();
  int count = 0;
  for (const auto& p : objects_W.points_W) count += hand_.InHand(X_AW * p, opening_m) ? 1 : 0;
  return count;
}

double CandidateGraspGenerator::MinHeightAboveTable(const Eigen::Isometry3d& X_WA, double opening_m,
                                                    const Plane& table) const {
  const Eigen::Matrix3Xd corners_A = hand_.OutlineCorners(opening_m);
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < corners_A.cols(); ++i) {
    lowest = std::min(lowest, table.SignedDistance(X_WA * Eigen::Vector3d(corners_A.col(i))));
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
        const Eigen::Matrix3d R_WA = HandRotation(z, x);
        const auto pinch = Place(objects_W, seed, R_WA, table, GraspType::kPinch);
        if (pinch) out.push_back(*pinch);
        const auto encompass = Place(objects_W, seed, R_WA, table, GraspType::kEncompass);
        // Where the pinch already has the palm at the part, the two are the same grasp.
        if (encompass && !(pinch && pinch->X_WA.isApprox(encompass->X_WA, 1e-9))) {
          out.push_back(*encompass);
        }
      }
    }
  }
  return out;
}

}  // namespace grasp
