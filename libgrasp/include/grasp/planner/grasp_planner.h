#pragma once
/// @file
/// The prototype grasp planner (paper section III-A, after Detry et al. 2013): fit every
/// prototype of a dictionary to a single-view observation and execute the grasp of the best fit.
///
/// For a prototype rho with shape S (points in its part frame P) and a part pose X_WP, the fit is
///   score = (n_explained - w_empty n_empty) / |S| - w_collision n_collision,
/// where n_explained counts shape points with an observed object point within match_radius_m,
/// n_empty counts shape points the camera sees as empty (DepthFreeSpace), and n_collision counts
/// observed points inside the palm or finger boxes at X_WA = X_WP X_PA with the prototype's
/// preshape. Shape points that are neither (hidden behind the seen surface) are the prototype's
/// hypothesis about the unseen side and cost nothing. Poses whose hand outline would dip below
/// the table are infeasible. The search: the geometric candidates (candidate_grasps.h) give
/// initial hand poses; each prototype is scored at all of them, its best few are refined by ICP of
/// the shape onto the cloud, then by seeded random perturbations; the best (prototype, pose)
/// overall is the plan. The planner sees only the image: never the object's true pose.

#include <string_view>

#include <Eigen/Geometry>

#include "grasp/common/random.h"
#include "grasp/perception/depth_image.h"
#include "grasp/perception/point_grid.h"
#include "grasp/perception/scene_perception.h"
#include "grasp/planner/candidate_grasps.h"
#include "grasp/planner/prototype_dictionary.h"

namespace grasp {

/// Outcome of planning (an expected result, not an error).
enum class GraspPlanStatus {
  kOk,           ///< a grasp was found
  kEmptyCloud,   ///< the image holds (almost) no measured points
  kNoCandidate,  ///< nothing graspable above the table, or no fit reached min_score
};

/// "ok", "empty_cloud", "no_candidate".
std::string_view ToString(GraspPlanStatus status);

/// The planned grasp.
struct GraspPlan {
  GraspPlanStatus status = GraspPlanStatus::kNoCandidate;
  Eigen::Isometry3d X_WA = Eigen::Isometry3d::Identity();  ///< hand pose in W (valid when kOk)
  int prototype_id = -1;                     ///< the prototype whose fit won (-1 unless kOk)
  double score = 0.0;                        ///< its fit score (see file comment), <= 1
  double preshape_opening_m = 0.0;           ///< the prototype's preshape [m]
  GraspType grasp_type = GraspType::kPinch;  ///< the prototype's kind of grasp
  /// How far the wrist may follow the fingertips' rise while closing, from the cloud at X_WA
  /// (CandidateGraspGenerator::WristTravel) [m].
  double max_wrist_travel_m = 0.0;
  int num_candidates = 0;     ///< geometric candidate poses searched
  int num_object_points = 0;  ///< segmented object points the fit used
};

/// Planner parameters. Lengths in metres, angles in radians.
struct GraspPlannerSettings {
  PerceptionSettings perception;      ///< image -> segmented cloud
  CandidateGraspSettings candidates;  ///< initial poses
  int min_object_points = 20;         ///< fewer segmented points: kNoCandidate
  int min_image_points = 100;         ///< fewer measured cloud points: kEmptyCloud
  double match_radius_m = 0.006;      ///< a shape point is explained by a point this close
  double empty_weight = 1.0;          ///< w_empty: cost of a shape point in seen-empty space
  double collision_weight = 0.02;     ///< w_collision: cost per observed point inside the hand
  double table_clearance_m = 0.001;   ///< hand outline must stay this high above the table
  int num_refined = 3;                ///< best initial poses per prototype refined by ICP
  int icp_iterations = 6;             ///< ICP rounds per refinement
  double icp_max_distance_m = 0.015;  ///< ICP pairs farther apart are ignored
  int num_perturbations = 12;         ///< random poses tried around each prototype's best
  double perturbation_translation_m = 0.006;  ///< std. dev. per axis
  double perturbation_rotation_rad = 0.08;    ///< std. dev. per axis (rotation vector)
  double min_score = 0.25;                    ///< a best fit below this: kNoCandidate
  /// Throws std::invalid_argument naming the bad field.
  void Validate() const;
};

/// Plans grasps with a fixed dictionary. Immutable; one planner may serve several threads, each
/// with its own Rng.
class GraspPlanner {
 public:
  /// Throws std::invalid_argument for bad settings.
  GraspPlanner(PrototypeDictionary dictionary, GraspPlannerSettings settings = {});

  /// Perceives `image` and plans on it; `rng` drives RANSAC, candidate seeds and perturbations,
  /// so the same image and seed give the same plan. Throws InputError for a malformed image.
  GraspPlan Plan(const DepthImage& image, Rng& rng) const;
  /// Plans on an already perceived scene.
  GraspPlan PlanInScene(const PerceivedScene& scene, Rng& rng) const;

  /// Fit score of prototype `prototype_id` at part pose X_WP in `scene` (-infinity when the hand
  /// would hit the table). `objects` indexes scene.objects_W.
  double Score(const PerceivedScene& scene, const PointGrid& objects, int prototype_id,
               const Eigen::Isometry3d& X_WP) const;

  const PrototypeDictionary& dictionary() const { return dictionary_; }
  const GraspPlannerSettings& settings() const { return settings_; }

 private:
  struct Fit {
    double score;
    Eigen::Isometry3d X_WP;
  };
  Fit FitPrototype(const PerceivedScene& scene, const PointGrid& objects, int prototype_id,
                   const std::vector<CandidateGrasp>& candidates, Rng& rng) const;

  PrototypeDictionary dictionary_;
  GraspPlannerSettings settings_;
  CandidateGraspGenerator generator_;
};

}  // namespace grasp
