#pragma once
/// @file
/// What every stage of the paper reproduction (pipeline.h) shares: the configs, the assets, the
/// object library and sets, the config hash, the command line's batch options; and the runner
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

#include "batch_runner.h"
#include "grasp/adaption/action_set.h"
#include "grasp/common/error.h"
#include "grasp/perception/scene_perception.h"
#include "grasp/planner/grasp_planner.h"
#include "grasp/planner/hand_geometry.h"
#include "grasp_sim/hand/palm_face_frame.h"
#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "reproduce_config.h"
#include "run_settings.h"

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
  PerceptionSettings perception;
  ActionSet actions;
  std::filesystem::path out_dir;
  std::string config_hash;  ///< of every config file that shapes the results
  /// How the context was made (written into <out>/run.json by the commands that run stages).
  RunSettings run;
  BatchOptions batch;  ///< jobs, shard and progress from the command line

  std::vector<std::string> training_objects;
  std::vector<std::string> test_objects;

  /// The planner's model of the hand (hand_frame's).
  const HandGeometry& planner_hand() const { return hand_frame.planner_geometry(); }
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

/// The planner's settings in the reproduction: the library's defaults, except that the best fit
/// is taken whatever its score (a grasp on a poor fit is still a grasp; refusing to grasp fails
/// the trial in both branches, so a robot would rather try).
GraspPlannerSettings PlannerSettings();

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
