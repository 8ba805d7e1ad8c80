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
#include "grasp/adaption/tactile_predictor.h"
#include "grasp/planner/prototype_dictionary.h"
#include "grasp/stability/prototype_stability_model.h"
#include "pipeline_context.h"

namespace grasp::cli {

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

}  // namespace grasp::cli
