#pragma once
/// @file
/// A pose as the stage lines hold it, and the field readers the records share for it and for a
/// grasp's type.

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "grasp/planner/grasp_type.h"
#include "records/json_field.h"

namespace grasp::cli {

/// A pose as a line holds it: position and unit quaternion (w, x, y, z), as PoseToJson writes.
struct PoseRecord {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();            ///< position [m]
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< orientation

  /// The numbers PoseToJson writes for `X`.
  static PoseRecord Of(const Eigen::Isometry3d& X);
  /// The pose, exactly as PoseFromJson reads the line's numbers (so a pose read back from a line
  /// is the one the stage that read the JSON used).
  Eigen::Isometry3d ToIsometry() const;
};

/// {"p": [x, y, z], "q": [w, x, y, z]}.
nlohmann::json PoseRecordJson(const PoseRecord& pose);
/// Reads a pose written by PoseRecordJson. @throws InputError naming the field.
PoseRecord ReadPose(const JsonField& field);
/// Reads a grasp type ("pinch", "encompass"). @throws InputError naming the field.
GraspType ReadGraspType(const JsonField& field);

}  // namespace grasp::cli
