#pragma once
/// @file
/// A geometric grasp generator: hand poses and preshapes placed directly on a segmented cloud,
/// without any learned prototype. The experiments use it to explore grasps on training objects
/// before a dictionary exists; the planner uses it to seed its pose search.

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/common/random.h"
#include "grasp/perception/plane_segmentation.h"
#include "grasp/perception/point_cloud.h"
#include "grasp/planner/grasp_type.h"
#include "grasp/planner/hand_geometry.h"

namespace grasp {

/// One hand pose with its preshape.
struct CandidateGrasp {
  Eigen::Isometry3d X_WA = Eigen::Isometry3d::Identity();  ///< hand in W (frame A: hand_geometry.h)
  double opening_m = 0.0;      ///< the part's width across the pads plus two preshape margins [m]
  int num_points_between = 0;  ///< cloud points in the closing region at this pose
  GraspType type = GraspType::kPinch;
  /// How far the wrist may follow the fingertips' rise while closing (WristTravel) [m].
  double max_wrist_travel_m = 0.0;
};

/// Parameters of the generator.
struct CandidateGraspSettings {
  int num_seed_points = 30;          ///< cloud points (drawn with the rng) the grasps centre on
  int num_yaw_angles = 4;            ///< closing axes per approach: the local minor axis + k*pi/n
  bool approach_from_above = true;   ///< z_A = -up_W
  bool approach_from_camera = true;  ///< z_A = horizontal direction from the camera to the seed
  double pca_radius_m = 0.04;        ///< neighbourhood whose spread picks the closing axis [m]
  int min_points_between = 8;        ///< fewer cloud points between the pads: rejected
  int max_collision_points = 0;      ///< more cloud points inside palm/fingers: rejected
  /// Every hand corner stays this high above the table [m]. The acceptance test's top pinch of
  /// the flat tools leaves 1.5 mm under the open fingertips (docs/acceptance.md); the approach is
  /// a guarded move, so a lower table stops the hand instead of pushing it through.
  double table_clearance_m = 0.002;
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();  ///< gravity-up in W
  /// Throws std::invalid_argument naming the bad field.
  void Validate() const;
};

/// Places hands on a cloud. Immutable; thread-safe.
class CandidateGraspGenerator {
 public:
  /// Throws std::invalid_argument for a bad hand or settings.
  CandidateGraspGenerator(HandGeometry hand, CandidateGraspSettings settings = {});

  /// Candidates around `num_seed_points` seeds drawn from `objects_W` with `rng`, for each
  /// enabled approach and yaw, a pinch and (where it differs and fits) an encompassing grasp;
  /// infeasible ones (too wide, too few points, collision, table) are left out. `camera_position_W`
  /// is the viewpoint, `table` the support plane if known.
  std::vector<CandidateGrasp> Generate(const PointCloud& objects_W,
                                       const Eigen::Vector3d& camera_position_W,
                                       const std::optional<Plane>& table, Rng& rng) const;

  /// Places the hand with orientation R_WA on the part around `seed_W`: the pads' centre line
  /// aims at the part's middle along the approach (half its seen depth or half its width,
  /// whichever is deeper, beyond its first point in the footprint) while the palm stays
  /// palm_clearance_m before that first point; the closing line is centred on the points between
  /// the pads and, along y_A, on the part's extent within half the opening; the pads open by the
  /// part's width plus 2 preshape_margin_m. A hand below the table slides up along y_A (side
  /// approaches) or backs off along z_A. nullopt when the part is wider than the hand, too few
  /// points lie between the pads, the hand would touch the cloud or the table.
  /// An encompassing grasp (`type` kEncompass) keeps the palm palm_clearance_m before the part's
  /// first point instead of aiming the pads at its middle, and is nullopt where the table would
  /// push it back.
  std::optional<CandidateGrasp> Place(const PointCloud& objects_W, const Eigen::Vector3d& seed_W,
                                      const Eigen::Matrix3d& R_WA,
                                      const std::optional<Plane>& table,
                                      GraspType type = GraspType::kPinch) const;

  /// How far the wrist may follow the fingertips' rise while closing at (X_WA, opening_m): the
  /// room between the palm's face and the nearest cloud point in the hand's footprint (|x_A| <=
  /// opening/2 + finger thickness, |y_A| <= palm width/2), less palm_clearance_m; 0 when no point
  /// lies in the footprint or the room is smaller. The robot knows it from the cloud alone.
  double WristTravel(const PointCloud& objects_W, const Eigen::Isometry3d& X_WA,
                     double opening_m) const;

  /// Number of cloud points inside the palm or finger boxes at (X_WA, opening_m).
  int CountCollisions(const PointCloud& objects_W, const Eigen::Isometry3d& X_WA,
                      double opening_m) const;
  /// Lowest height [m] of the hand's outline corners above `table`.
  double MinHeightAboveTable(const Eigen::Isometry3d& X_WA, double opening_m,
                             const Plane& table) const;

  const HandGeometry& hand() const { return hand_; }
  const CandidateGraspSettings& settings() const { return settings_; }

 private:
  // Closing axis (in W, orthogonal to approach) along which the seed's neighbourhood is thinnest.
  Eigen::Vector3d MinorAxis(const PointCloud& objects_W, const Eigen::Vector3d& seed_W,
                            const Eigen::Vector3d& approach_W) const;

  HandGeometry hand_;
  CandidateGraspSettings settings_;
};

}  // namespace grasp
