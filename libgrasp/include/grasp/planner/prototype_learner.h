#pragma once
/// @file
/// Learns a PrototypeDictionary from successful grasps: keeps each grasp's local part shape and
/// clusters them by a deterministic, seeded k-medoids on a shape-and-grasp distance.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/common/random.h"
#include "grasp/perception/point_cloud.h"
#include "grasp/perception/point_grid.h"
#include "grasp/planner/grasp_type.h"
#include "grasp/planner/hand_geometry.h"
#include "grasp/planner/prototype_dictionary.h"

namespace grasp {

/// Parameters of the learner. Lengths in metres.
struct PrototypeLearnerSettings {
  /// Local shape box in A: |x_A| <= opening/2 + finger_thickness + margin_x,
  /// |y_A| <= half_width_y, z_A in [-margin_z, finger_reach + margin_z].
  double shape_margin_x_m = 0.01;
  double shape_half_width_y_m = 0.03;
  double shape_margin_z_m = 0.01;
  double shape_voxel_m = 0.005;  ///< shapes are voxel-downsampled to this edge
  int min_shape_points = 10;     ///< fewer points in the box: the example is not kept
  /// Distance between examples: symmetric mean nearest-point distance of the centred shapes
  /// (each term capped at chamfer_cap_m) + grasp_weight * (|t_PA difference| + |opening diff|).
  /// + type_distance_m when the two grasps are of different types (grasp_type.h), so that a
  /// prototype's members share its medoid's type.
  double chamfer_cap_m = 0.03;
  double grasp_weight = 0.5;
  double type_distance_m = 0.1;
  int restarts = 8;               ///< k-medoids runs from different seeded starts; the best is kept
  int max_iterations = 50;        ///< assignment/update rounds per run
  int merge_icp_iterations = 10;  ///< ICP of each member's shape onto the medoid's
  double merge_icp_max_distance_m = 0.02;
  /// Threads for the distance matrix, the k-medoids restarts and the merges (0: all cores). The
  /// dictionary is the same bytes whatever the number (common/parallel_for.h).
  int num_threads = 1;
  /// Throws std::invalid_argument naming the bad field.
  void Validate() const;
};

/// One kept example: the local shape in its part frame and its grasp.
struct PrototypeExample {
  std::vector<Eigen::Vector3d> shape_P;                    ///< points in the example's part frame P
  Eigen::Isometry3d X_PA = Eigen::Isometry3d::Identity();  ///< hand in P
  double opening_m = 0.0;                                  ///< preshape opening [m]
  GraspType type = GraspType::kPinch;
};

/// Result of PrototypeLearner::Learn.
struct LearnedPrototypes {
  PrototypeDictionary dictionary;
  std::vector<int> example_prototype;  ///< prototype id of each example, in AddExample order
  double total_cost = 0.0;             ///< sum of example-to-medoid distances
};

/// Collects successful grasps, then clusters them. Not thread-safe (it accumulates).
class PrototypeLearner {
 public:
  /// Throws std::invalid_argument for a bad hand or settings.
  explicit PrototypeLearner(HandGeometry hand, PrototypeLearnerSettings settings = {});

  /// Keeps the part of `objects_W` (a segmented cloud) in the hand's shape box at the
  /// successful grasp (X_WA, opening_m) of kind `type`. Returns false (and keeps nothing) when the
  /// box holds fewer than min_shape_points. Throws std::invalid_argument when opening_m is outside
  /// (0, max_opening_m] or X_WA is not rigid.
  [[nodiscard]] bool AddExample(const PointCloud& objects_W, const Eigen::Isometry3d& X_WA,
                                double opening_m, GraspType type = GraspType::kPinch);

  int num_examples() const { return static_cast<int>(examples_.size()); }
  const std::vector<PrototypeExample>& examples() const { return examples_; }

  /// Clusters the examples into `num_prototypes` prototypes; `rng` picks the k-medoids starts.
  /// Each prototype takes its medoid's grasp and the union of its members' shapes aligned onto
  /// the medoid's. Prototype ids follow the medoids' example order. Throws std::invalid_argument
  /// when num_prototypes < 1 or exceeds num_examples().
  LearnedPrototypes Learn(int num_prototypes, Rng& rng) const;

  /// Distance between examples i and j (see PrototypeLearnerSettings).
  double ExampleDistance(int i, int j) const;

 private:
  Prototype MergeCluster(int medoid, const std::vector<int>& members, int id) const;

  HandGeometry hand_;
  PrototypeLearnerSettings settings_;
  std::vector<PrototypeExample> examples_;
  std::vector<PointGrid> grids_;  // one per example, over its shape_P
};

}  // namespace grasp
