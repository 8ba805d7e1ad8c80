#pragma once
/// @file
/// Stage 5's trial (pipeline/stages.h): plan, grasp, estimate; branch "without" lifts at once;
/// then every method row (records/method_row.h), the paper's "with" first, runs its policy from
/// the identical state and lifts (records/paired_trial_record.h). Deterministic per key and
/// thread-safe: every row builds its own GraspScene from the key's seed and replays the planned
/// grasp, and a replay that does not read exactly as branch A did is an error (std::logic_error
/// naming the trial), never a line.
///
/// One function runs every row (RunRow in the .cc): the adapter's loop with the row's chooser
/// (eq. 5 with a predictor, or a random action; one set of stop rules, GraspAdapter::Run), or
/// the oracle's tries, and the re-plan on lost contact for rows that have it. The random
/// streams of a row: its k-th grasp (0: the initial, k: after the k-th re-plan) decides with
/// the adapter seed DeriveSeed(seed, "adaption/<predictor name>", k) (eq. 5) or the random
/// actions of Rng(DeriveSeed(seed, "random-actions", k)); the k-th re-plan perceives with
/// ObserveScene(..., view k) and plans with Rng(DeriveSeed(seed, "plan", k)), the initial plan
/// having k = 0. So the paper's row and paper+replan decide alike on the initial grasp.

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch/batch_runner.h"
#include "grasp/adaption/grasp_adapter.h"
#include "grasp/adaption/naive_predictor.h"
#include "grasp/adaption/tactile_predictor.h"
#include "grasp/planner/grasp_planner.h"
#include "grasp/regrasp/test_lift.h"
#include "grasp/stability/prototype_stability_model.h"
#include "records/method_row.h"
#include "records/paired_trial_record.h"
#include "trials/trial_setup.h"
#include "trials/trial_snapshots.h"

namespace grasp::cli {

/// The trained models a test trial uses.
struct TestMethod {
  const GraspPlanner& planner;  ///< plans the initial grasp, and every re-plan
  const PrototypeStabilityModel& stability;
  const ReadingPredictor& predictor;  ///< the method's g (MethodModels::MethodPredictor)
  const TactilePredictor& shift;      ///< the shift baseline, for the prediction checks
  const NaivePredictor& naive;
  /// The vision rows' classifier of [x; shape context] (docs/vision.md); null when the run has
  /// none, and then a config that lists a vision row is an error.
  const PrototypeStabilityModel* vision = nullptr;
  /// The test-lift rows' turn detector (docs/test_lift.md); null when the run has none, and then
  /// a config that lists a test-lift row is an error.
  const TurnDetector* turn = nullptr;
};

/// The test stage's settings (reproduce config: `adaption`, `test.methods`,
/// `test.replan_attempts`, `test.ceiling_depth`).
struct PairedTrialSettings {
  GraspAdapterSettings adaption;  ///< the loop's settings; its seed is derived per row
  /// The method rows beside the paper's, which always runs (test.methods), in the config's order.
  std::vector<MethodRow> methods;
  /// How often a re-planning row may re-plan in one trial (test.replan_attempts).
  int replan_attempts = 2;
  /// The action set's ceiling (CeilingRecord) on every trial whose branch without corrections
  /// fails: every sequence of up to this many actions; 0 leaves it out.
  int ceiling_depth = 2;
};

/// The paired trial of `key`. `snapshots` takes the trial's panels (trial_snapshots.h): initial
/// grasp, branch A's lift, each correction with its action's arrow, the final grasp and branch
/// B's lift (the caller writes the sheet). The record is the same whatever `snapshots` records.
/// @throws std::logic_error when a branch's replay of the initial grasp reads differently.
PairedTrialRecord RunPairedTrial(const TrialSetup& setup, const TestMethod& method,
                                 const PairedTrialSettings& settings, const TrialKey& key,
                                 TrialSnapshots& snapshots);

/// RunPairedTrial's line (the batch stage's trial function). With a `snapshot_dir`, also writes
/// the trial's snapshot sheet there; the line is the same with or without snapshots.
nlohmann::json PairedTrial(const TrialSetup& setup, const TestMethod& method,
                           const PairedTrialSettings& settings, const TrialKey& key,
                           const std::filesystem::path& snapshot_dir = {});

}  // namespace grasp::cli
