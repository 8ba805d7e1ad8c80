#pragma once
/// @file
/// One trial of each batch stage (pipeline.h); the steps they share are in trial_steps.h. Each
/// is deterministic per key and thread-safe: it builds its own GraspScenes from the key's seed
/// and touches only immutable shared state.

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "batch_runner.h"
#include "grasp/adaption/naive_predictor.h"
#include "grasp/adaption/tactile_predictor.h"
#include "grasp/perception/scene_perception.h"
#include "grasp/planner/grasp_planner.h"
#include "grasp/stability/prototype_stability_model.h"
#include "paired_trial_record.h"
#include "pipeline_context.h"
#include "trial_snapshots.h"

namespace grasp::cli {

/// Stage 1: candidate grasps from the single view, each executed from the identical state (a
/// fresh scene of the same seed) and lifted. Line: {"grasps": [{"X_WH", "opening_m", "outcome"}]}
/// with X_WH the planner's pose X_WA (frame A, hand_geometry.h: what the robot believes it
/// commanded).
nlohmann::json ExplorationTrial(const PipelineContext& ctx, const TrialKey& key);

/// Stage 3: a planned grasp, its reading and lift label; from the identical state again, the
/// same grasp plus one random action of A, that reading and its lift label.
nlohmann::json ExperienceTrial(const PipelineContext& ctx, const GraspPlanner& planner,
                               const TrialKey& key);

/// The trained models a test trial uses.
struct TestMethod {
  const GraspPlanner& planner;
  const PrototypeStabilityModel& stability;
  const ReadingPredictor& predictor;  ///< the method's g (MethodModels::MethodPredictor)
  const TactilePredictor& shift;      ///< the shift baseline, for the prediction checks
  const NaivePredictor& naive;
};

/// Stage 5: plan, grasp, estimate; branch "without" lifts at once; branch "with" adapts then
/// lifts, from the identical state; the baselines likewise (paired_trial_record.h). `snapshots`
/// takes the trial's panels (trial_snapshots.h): initial grasp, branch A's lift, each correction
/// with its action's arrow, the final grasp and branch B's lift (the caller writes the sheet).
/// The record is the same whatever `snapshots` records.
PairedTrialRecord RunPairedTrial(const PipelineContext& ctx, const TestMethod& method,
                                 const TrialKey& key, TrialSnapshots& snapshots);

/// RunPairedTrial's line (the batch stage's trial function). With a `snapshot_dir`, also writes
/// the trial's snapshot sheet there; the line is the same with or without snapshots.
nlohmann::json PairedTrial(const PipelineContext& ctx, const TestMethod& method,
                           const TrialKey& key, const std::filesystem::path& snapshot_dir = {});

}  // namespace grasp::cli
