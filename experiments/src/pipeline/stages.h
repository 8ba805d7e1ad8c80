#pragma once
/// @file
/// The stages of the paper reproduction (docs/experiment.md), shared by `grasp reproduce`,
/// `grasp learn-prototypes`, `grasp train` and `grasp evaluate`:
///
///   1. explore    training objects at random poses: render, segment, candidate grasps, execute,
///                 lift; the successful grasps are the prototype learner's experience
///   2. prototypes cluster them into the dictionary (K prototypes)
///   3. experience planned grasps on training objects: (prototype, reading, label) for the
///                 classifiers, (reading, random action, next reading) for the tactile predictor
///   4. train      per-prototype KLR + pooled; shift predictor; naive predictor; held-out metrics
///   5. test       42 objects x seeds, paired branches from the identical state (replay)
///
/// Every stage writes its result into the output folder and is skipped when the result exists,
/// so a rerun resumes; the batch stages resume trial by trial from their logs.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/adaption/naive_predictor.h"
#include "grasp/adaption/residual_predictor.h"
#include "grasp/adaption/tactile_predictor.h"
#include "grasp/planner/prototype_dictionary.h"
#include "grasp/planner/prototype_learner.h"
#include "grasp/regrasp/test_lift.h"
#include "grasp/stability/prototype_stability_model.h"
#include "pipeline/pipeline_context.h"

namespace grasp::cli {

/// The trained method: what a robot would carry from its experience.
struct MethodModels {
  std::optional<PrototypeDictionary> dictionary;
  std::optional<PrototypeStabilityModel> stability;
  std::optional<TactilePredictor> predictor;  ///< the shift model (predictor.json)
  std::optional<ResidualPredictor> residual;  ///< residual_predictor.json
  std::optional<NaivePredictor> naive;
  /// The vision method's classifier (vision_stability_model.json): the pad summary and the
  /// grasp's shape context (docs/vision.md).
  std::optional<PrototypeStabilityModel> vision;
  /// The test-lift rows' turn detector (turn_detector.json; docs/test_lift.md).
  std::optional<TurnDetector> turn;

  /// The predictor of the method's "with" branch, by name (adaption.predictor: "residual" or
  /// "shift"). Aborts if that model is not loaded.
  const ReadingPredictor& MethodPredictor(const std::string& name) const;
  /// What a paired trial uses of the models, with `planner` (over `dictionary`) and the
  /// method's predictor `predictor_name` (MethodPredictor). Aborts unless every model is loaded.
  TestMethod ForTrials(const GraspPlanner& planner, const std::string& predictor_name) const;
};

/// Stage 1+2: exploration on the training objects and the prototype dictionary
/// (<out>/prototypes.json). Returns the dictionary.
PrototypeDictionary LearnPrototypesStage(const PipelineContext& ctx);

/// Stage 1 alone: the exploration trials (<out>/exploration.jsonl). Returns the canonical lines.
/// `sharded`: only the command line's --shard of them (`grasp explore`, a Slurm array task).
std::vector<nlohmann::json> ExplorationStage(const PipelineContext& ctx, bool sharded = false);

/// A stable exploration grasp with the segmented cloud it was planned on.
struct ExplorationSuccess {
  PointCloud objects_W;
  Eigen::Isometry3d X_WA;
  double opening_m = 0.0;
  GraspType type = GraspType::kPinch;
};
/// The stable grasps of exploration `lines` on the training objects that are not held out, each
/// with its view re-observed from the trial's seed.
std::vector<ExplorationSuccess> SuccessfulExplorationGrasps(
    const PipelineContext& ctx, const std::vector<nlohmann::json>& lines);
/// Stage 2: the dictionary of `num_prototypes` prototypes learned from `successes` with
/// `settings` and the base seed's "prototypes" stream. Throws InputError for too few examples.
PrototypeDictionary LearnDictionary(const PipelineContext& ctx,
                                    const std::vector<ExplorationSuccess>& successes,
                                    int num_prototypes, const PrototypeLearnerSettings& settings);
/// The planner's settings on the held-out training objects (`grasp validate-planner`): from the
/// folder's exploration, a dictionary per row of a one-at-a-time grid around the run's settings
/// (K, empty_weight, collision_weight, the part box's width), each planned and executed once per
/// experience placement of every held-out object (the experience trials' seeds), resumable as
/// <out>/validation_<row>.jsonl. Prints the table; writes <out>/planner_validation.json. `rows`
/// (names as printed, e.g. "default", "K=4") selects rows; empty: all. Throws InputError for an
/// unknown name.
nlohmann::json ValidatePlanner(const PipelineContext& ctx, const std::vector<std::string>& rows);

/// Stage 3 alone: the experience trials with `dictionary` (<out>/experience.jsonl); `sharded` as
/// ExplorationStage's (`grasp experience`). Returns the canonical lines.
std::vector<nlohmann::json> ExperienceStage(const PipelineContext& ctx,
                                            const PrototypeDictionary& dictionary, bool sharded);

/// Stage 3+4: experience with the dictionary, then the classifiers and predictors
/// (<out>/stability_model.json, predictor.json, residual_predictor.json, naive_predictor.json,
/// vision_stability_model.json, training_report.json).
MethodModels TrainStage(const PipelineContext& ctx, const PrototypeDictionary& dictionary);
/// Stage 5: the paired test trials (<out>/trials.jsonl). Returns the canonical lines.
std::vector<nlohmann::json> TestStage(const PipelineContext& ctx, const MethodModels& models);
/// Stage 5's trials of `keys` on `setup` with `settings` (ctx.trial_setup() and
/// ctx.paired_trial_settings(), or a sweep level's scene assets and ceiling depth) into
/// <dir>/trials.log.jsonl and trials.jsonl under `config_hash`, the command line's --shard applied:
/// what TestStage runs, and each sweep level (pipeline/sweep_stage.h). Returns the canonical lines
/// of the selected keys.
std::vector<nlohmann::json> RunTestTrials(const PipelineContext& ctx, const TrialSetup& setup,
                                          const PairedTrialSettings& settings,
                                          const MethodModels& models,
                                          const std::filesystem::path& dir,
                                          const std::string& config_hash,
                                          const std::vector<TrialKey>& keys);

/// After the test stage: replays the first `count` test trials in key order (every one when
/// count < 0; the command line's shard applies) with snapshots into SnapshotDir
/// (records/run_settings.h) (sheet.png and one PNG per panel). Resumable through
/// <out>/snapshots.log.jsonl and snapshots.jsonl, which hold the replayed lines; each must be its
/// trial's line in <out>/trials.jsonl byte for byte (CheckReplaysMatch), so that the sheets show
/// exactly the trials that were counted.
/// @throws std::runtime_error naming the keys whose replay differs (the run fails: exit status 1).
void SnapshotStage(const PipelineContext& ctx, const MethodModels& models, int count);

/// The snapshot stage's check: every line of `replayed` must be, byte for byte (json::dump), the
/// line of the same key in `counted` (the test stage's canonical lines). `where` names the two
/// files in the message.
/// @throws std::runtime_error naming every key whose replay differs or has no counted line.
void CheckReplaysMatch(const std::vector<nlohmann::json>& replayed,
                       const std::vector<nlohmann::json>& counted, const std::string& where);

}  // namespace grasp::cli
