#pragma once
/// @file
/// One experience trial's line (<out>/experience.jsonl; trials/experience_trial.h writes it, the
/// train stage and the summary read it back): the plan, the planned grasp's reading x0 and lift
/// label, and, from the identical state, one random action's reading x1 and label, and the
/// planned grasp's test lift. `to_json`
/// writes the line; ReadExperienceRecord reads it back and throws InputError naming the file, the
/// trial and the field for a line the program would not write.

#include <optional>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "grasp/planner/grasp_type.h"
#include "grasp/tactile/tactile_reading.h"
#include "grasp_sim/scene/grasp_executor.h"
#include "records/paired_trial_record.h"
#include "records/pose_record.h"
#include "records/stage_line.h"
#include "records/test_lift_record.h"

namespace grasp::cli {

/// The planned grasp of an experience line (flat keys: prototype, X_WH, opening_m, grasp_type,
/// wrist_travel_m).
struct ExperiencePlanRecord {
  int prototype = -1;      ///< the winning prototype
  PoseRecord X_WA;         ///< the planned pose of the planner's frame A in W (key "X_WH")
  double opening_m = 0.0;  ///< the prototype's preshape opening [m]
  GraspType grasp_type = GraspType::kPinch;  ///< the prototype's kind of grasp
  double wrist_travel_m = 0.0;               ///< how far the wrist may follow the fingertips [m]
};

/// A reading and the lift label of the grasp that gave it, with the grasp's shape context from
/// the single view (grasp/perception/object_shape.h; absent when no support plane was seen).
struct LabelledReading {
  TactileReading x;
  sim::GraspStatus label = sim::GraspStatus::kSimFault;
  std::optional<Eigen::VectorXd> context;  ///< ShapeContext::Features at the believed hand pose
};

/// One experience line. Header status "ok", or "no_grasp_planned" (then only plan_status is set).
struct ExperienceRecord {
  LineHeader header;
  PlanStatusRecord plan_status;              ///< the planner's status and diagnostics
  std::optional<ExperiencePlanRecord> plan;  ///< when a grasp was planned
  std::optional<LabelledReading> initial;    ///< x0, label0: the planned grasp
  bool closed0 = false;                      ///< the planned grasp's closing touched the object
  std::optional<std::string> action;         ///< the random action's name, when executed
  std::optional<LabelledReading> after;      ///< x1, label1: after it (when executed)
  /// From the identical state a third time: the planned grasp's test lift, the turn detector's
  /// experience (docs/test_lift.md; when the grasp touched the object).
  std::optional<TurnSampleRecord> test_lift;
};

void to_json(nlohmann::json& j, const ExperienceRecord& record);
/// @throws InputError "<where>: trial '<key>'.<field>: <problem>".
ExperienceRecord ReadExperienceRecord(const nlohmann::json& line, const std::string& where);

}  // namespace grasp::cli
