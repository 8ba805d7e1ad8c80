#pragma once
/// @file
/// A grasp prototype (Detry et al. 2013): the local shape of an object part between the fingers
/// and the grasp that worked on it.
///
/// Part frame P: origin at the centroid of the member shapes' points, axes parallel to the hand
/// axes of the prototype's representative grasp. The grasp is the hand pose X_PA in P plus the
/// preshape opening. To grasp a scene, the planner finds the part pose X_WP that fits `shape_P`
/// to the cloud and executes X_WA = X_WP * X_PA.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

#include "grasp/planner/grasp_type.h"

namespace grasp {

/// One prototype of a PrototypeDictionary.
struct Prototype {
  int id = 0;                                              ///< index in its dictionary
  std::vector<Eigen::Vector3d> shape_P;                    ///< part surface points in P [m]
  Eigen::Isometry3d X_PA = Eigen::Isometry3d::Identity();  ///< the grasp: hand in P
  double preshape_opening_m = 0.0;           ///< opening between the pads before closing [m]
  GraspType grasp_type = GraspType::kPinch;  ///< the medoid's kind of grasp
  int num_members = 0;                       ///< successful grasps merged into it
};

/// JSON: {"id", "num_members", "grasp_type", "preshape_opening_m", "X_PH": pose,
/// "shape_P": [[x,y,z], ...]}.
void to_json(nlohmann::json& j, const Prototype& prototype);
/// Throws InputError naming the missing or malformed field.
void from_json(const nlohmann::json& j, Prototype& prototype);

}  // namespace grasp
