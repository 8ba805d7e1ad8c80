#pragma once
/// @file
/// The steps every stage's trial shares (exploration, experience and paired test trials): the
/// trial's seed, the single view, the line header, the planner's diagnostics, and the lift that
/// ends a branch.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "batch_runner.h"
#include "grasp/perception/scene_perception.h"
#include "grasp/planner/grasp_planner.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "paired_trial_record.h"
#include "pipeline_context.h"

namespace grasp::cli {

/// Seed of a trial of `stage` ("explore", "experience", "test") on `key`.
std::uint64_t StageSeed(const PipelineContext& ctx, const std::string& stage, const TrialKey& key);

/// The segmented view of a scene: render with the seed's camera stream, then PerceiveScene with
/// Rng(DeriveSeed(seed, "perception", 0)). Deterministic per seed.
PerceivedScene ObserveScene(const PipelineContext& ctx, sim::GraspScene& scene);

/// The first fields of every stage's line (paired_trial_record.h's TrialLineHeader) of `key`.
nlohmann::json TrialLineHeader(const TrialKey& key, std::uint64_t seed);

/// Every branch ends the same way: a closing that touches the object is lifted and judged
/// (docs/protocol.md); any other keeps its own outcome (no contact, a simulation fault) without
/// a lift. Returns the branch's outcome.
sim::GraspStatus LiftIfHeld(sim::GraspScene& scene, const sim::ClosingResult& closing);

}  // namespace grasp::cli
