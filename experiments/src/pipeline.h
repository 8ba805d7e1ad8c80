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

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "batch_runner.h"
#include "grasp/adaption/action_set.h"
#include "grasp/adaption/naive_predictor.h"
#include "grasp/adaption/tactile_predictor.h"
#include "grasp/common/error.h"
#include "grasp/perception/scene_perception.h"
#include "grasp/planner/grasp_planner.h"
#include "grasp/planner/hand_geometry.h"
#include "grasp/stability/prototype_stability_model.h"
#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "reproduce_config.h"

namespace grasp::cli {

/// The planner's model of the hand (hand_geometry.h), measured from the hand's description at
/// its open preshape. The planner's frame has its origin on the palm's face; the simulator's H
/// on the palm's centre: PlannerToHandFrame converts.
HandGeometry PlannerHandGeometry(const sim::HandDescription& hand);
/// Distance from the palm centre (sim H origin) to the palm face along z_H [m].
double PalmFaceOffset(const sim::HandDescription& hand);
/// X_WH of the simulator's hand frame for a planner pose X_WH_planner.
Eigen::Isometry3d PlannerToHandFrame(const Eigen::Isometry3d& X_WH_planner, double palm_face_m);

/// Everything a stage needs; immutable once built, shared by the worker threads.
struct PipelineContext {
  ReproduceConfig config;
  sim::SceneAssets assets;
  std::unique_ptr<sim::ObjectLibrary> library;
  HandGeometry planner_hand;
  double palm_face_m = 0.0;
  PerceptionSettings perception;
  ActionSet actions;
  std::filesystem::path out_dir;
  std::string config_hash;  ///< of every config file that shapes the results
  BatchOptions batch;       ///< jobs, shard and progress from the command line

  std::vector<std::string> training_objects;
  std::vector<std::string> test_objects;
};

/// Loads configs, assets, the object library and the object sets. `ycb_dir` empty means the
/// flag was not given (GRASP_YCB_DIR is then used, else stand-ins).
PipelineContext MakePipelineContext(const std::filesystem::path& assets_dir,
                                    const std::filesystem::path& config_file, bool quick,
                                    const std::optional<std::filesystem::path>& ycb_dir,
                                    const std::filesystem::path& out_dir,
                                    const BatchOptions& batch);

/// The assets folder: GRASP_ASSETS_DIR, else the first "assets" holding configs/reproduce.yaml
/// walking up from the working directory, then from the program's folder. Throws InputError.
std::filesystem::path FindAssetsDir();

/// The planner's settings in the reproduction: the library's defaults, except that the best fit
/// is taken whatever its score (a grasp on a poor fit is still a grasp; refusing to grasp fails
/// the trial in both branches, so a robot would rather try).
GraspPlannerSettings PlannerSettings();

/// The trained method: what a robot would carry from its experience.
struct MethodModels {
  std::optional<PrototypeDictionary> dictionary;
  std::optional<PrototypeStabilityModel> stability;
  std::optional<TactilePredictor> predictor;
  std::optional<NaivePredictor> naive;
};

/// Stage 1+2: exploration on the training objects and the prototype dictionary
/// (<out>/prototypes.json). Returns the dictionary.
PrototypeDictionary LearnPrototypesStage(const PipelineContext& ctx);
/// Stage 3+4: experience with the dictionary, then the classifiers and predictors
/// (<out>/stability_model.json, predictor.json, naive_predictor.json, training_report.json).
MethodModels TrainStage(const PipelineContext& ctx, const PrototypeDictionary& dictionary);
/// Stage 5: the paired test trials (<out>/trials.jsonl). Returns the canonical lines.
std::vector<nlohmann::json> TestStage(const PipelineContext& ctx, const MethodModels& models);

/// The folder of a test trial's snapshot sheet: <out>/snapshots/<key, '#' replaced by '_'>
/// (e.g. results/reproduce/snapshots/035_power_drill_003).
std::filesystem::path SnapshotDir(const PipelineContext& ctx, const std::string& key);

/// After the test stage: replays the first `count` test trials in key order (every one when
/// count < 0; the command line's shard applies) with snapshots into SnapshotDir (sheet.png and
/// one PNG per panel). Resumable through <out>/snapshots.log.jsonl and snapshots.jsonl, which
/// hold the replayed lines; each is compared with the trial's line in <out>/trials.jsonl.
/// Returns the number of replayed lines that differ from trials.jsonl (0: the snapshots show
/// exactly the trials that were counted).
int SnapshotStage(const PipelineContext& ctx, const MethodModels& models, int count);

/// Runs one batch stage into <out>/<name>.log.jsonl (resumable) and <out>/<name>.jsonl
/// (canonical); `sharded` applies the command line's --shard (test trials only). Returns the
/// canonical lines of the selected keys.
std::vector<nlohmann::json> RunStage(const PipelineContext& ctx, const std::string& name,
                                     const std::vector<TrialKey>& keys, const TrialFunction& trial,
                                     bool sharded);

/// Calls `use`, which reads the canonical lines of stage `name`: on a resumed run they come back
/// from <out>/<name>.jsonl, which may have been edited by hand, so a line without the fields its
/// stage writes (or holds one of the wrong type) is an InputError naming that file rather than an
/// internal error.
template <typename Use>
decltype(auto) ReadingStageLines(const PipelineContext& ctx, const std::string& name, Use&& use) {
  try {
    return use();
  } catch (const nlohmann::json::exception& e) {
    throw InputError((ctx.out_dir / (name + ".jsonl")).string() +
                     ": a line is not as its stage writes it (" + e.what() +
                     "); delete the file and its .log.jsonl to rerun the stage");
  }
}

/// JSON of a pose as {"p": [...], "q": [...]} (grasp::PoseToJson), re-exported for lines.
nlohmann::json PoseJson(const Eigen::Isometry3d& X);

}  // namespace grasp::cli
