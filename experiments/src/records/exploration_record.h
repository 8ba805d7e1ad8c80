#pragma once
/// @file
/// One exploration trial's line (<out>/exploration.jsonl; trials/exploration_trial.h writes it,
/// the prototype stage and the summary read it back): the view's candidate count and each tried
/// candidate with its lift outcome. `to_json` writes the line; ReadExplorationRecord reads it back
/// and throws InputError naming the file, the trial and the field for a line the program would
/// not write.

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "grasp/planner/grasp_type.h"
#include "grasp_sim/scene/grasp_executor.h"
#include "records/paired_trial_record.h"
#include "records/stage_line.h"

namespace grasp::cli {

/// One executed candidate grasp ("grasps[]").
struct ExplorationGraspRecord {
  PoseRecord X_WA;         ///< the candidate's pose of the planner's hand frame A in W (key "X_WH")
  double opening_m = 0.0;  ///< the candidate's opening [m]
  GraspType grasp_type = GraspType::kPinch;  ///< pinch or encompassing
  double wrist_travel_m = 0.0;               ///< how far the wrist may follow the fingertips [m]
  sim::GraspStatus outcome = sim::GraspStatus::kSimFault;  ///< its lift's outcome
};

/// One exploration line.
struct ExplorationRecord {
  LineHeader header;
  std::size_t num_candidates = 0;              ///< candidates the generator found in the view
  std::vector<ExplorationGraspRecord> grasps;  ///< the tried ones, in the order tried
};

void to_json(nlohmann::json& j, const ExplorationRecord& record);
/// @throws InputError "<where>: trial '<key>'.<field>: <problem>".
ExplorationRecord ReadExplorationRecord(const nlohmann::json& line, const std::string& where);

}  // namespace grasp::cli
