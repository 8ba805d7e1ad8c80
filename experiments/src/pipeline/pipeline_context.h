#pragma once
/// @file
/// What every stage of the paper reproduction (pipeline/stages.h) shares: the configs, the assets,
/// the object library and sets, the config hash, the command line's batch options; and the runner
/// of one batch stage.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "batch/batch_runner.h"
#include "batch/run_lock.h"
#include "grasp/adaption/action_set.h"
#include "grasp/common/error.h"
#include "grasp/planner/grasp_planner.h"
#include "grasp/planner/hand_geometry.h"
#include "grasp_sim/hand/palm_face_frame.h"
#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "pipeline/reproduce_config.h"
#include "records/run_settings.h"
#include "trials/paired_trial.h"
#include "trials/trial_setup.h"

namespace grasp::cli {

/// Everything a stage needs; immutable once built, shared by the worker threads.
struct PipelineContext {
  /// Holds `config_in` and `assets_in` and measures the planner's hand frame from the hand.
  PipelineContext(ReproduceConfig config_in, sim::SceneAssets assets_in);

  ReproduceConfig config;
  sim::SceneAssets assets;
  /// The planner's hand frame A and model of the hand, and the one conversion X_WA -> X_WH.
  sim::PalmFaceFrame hand_frame;
  std::unique_ptr<sim::ObjectLibrary> library;
  ActionSet actions;
  std::filesystem::path out_dir;
  std::string config_hash;  ///< of every config file that shapes the results (hashed_files)
  /// The files config_hash covers, as the loaders report them (SceneAssets::source_files,
  /// ObjectLibrary::config_files, the object sets), beside the reproduce config's content.
  std::vector<std::filesystem::path> hashed_files;
  /// How the context was made (written into <out>/run.json by the commands that run stages).
  RunSettings run;
  BatchOptions batch;  ///< jobs, shard and progress from the command line
  /// The lock on out_dir of the command that writes it (MakeCommandContext), held while the
  /// context lives; empty for a context that writes no run folder.
  std::shared_ptr<const RunFolderLock> folder_lock;

  std::vector<std::string> training_objects;
  std::vector<std::string> test_objects;

  /// The planner's model of the hand (hand_frame's).
  const HandGeometry& planner_hand() const { return hand_frame.planner_geometry(); }
  /// What one trial needs of this context (its members, by reference; the planner's perception
  /// settings, PlannerSettings().perception).
  TrialSetup trial_setup() const { return trial_setup_on(assets); }
  /// trial_setup() with other scene assets (a sweep level's), which must outlive the setup.
  TrialSetup trial_setup_on(const sim::SceneAssets& scene_assets) const;
  /// The test stage's settings of a paired trial (config adaption, test.methods,
  /// test.replan_attempts, test.ceiling_depth).
  PairedTrialSettings paired_trial_settings() const;
  /// Every holdout_every-th training object in sorted order: neither the prototypes nor the
  /// held-out evaluation's classifiers learn from them, so their planned grasps (experience) and
  /// readings measure the method on objects it has not seen.
  std::set<std::string> HeldOutObjects() const;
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

/// Runs one batch stage into <out>/<name>.log.jsonl (resumable) and <out>/<name>.jsonl
/// (canonical) under the run's config hash; `sharded` applies the command line's --shard (test
/// trials only). Returns the canonical lines of the selected keys.
std::vector<nlohmann::json> RunStage(const PipelineContext& ctx, const std::string& name,
                                     const std::vector<TrialKey>& keys, const TrialFunction& trial,
                                     bool sharded);
/// RunStage into <dir>/<name>.log.jsonl and <dir>/<name>.jsonl, every line stamped with
/// `config_hash` (a sweep level's: its folder and its own hash, pipeline/sweep_stage.h).
std::vector<nlohmann::json> RunStageIn(const PipelineContext& ctx, const std::filesystem::path& dir,
                                       const std::string& config_hash, const std::string& name,
                                       const std::vector<TrialKey>& keys,
                                       const TrialFunction& trial, bool sharded);

}  // namespace grasp::cli
