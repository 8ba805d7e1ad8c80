#pragma once
/// @file
/// Stage 1's trial (pipeline/stages.h): candidate grasps from the single view, each executed from
/// the identical state (a fresh scene of the same seed) and lifted. Deterministic per key and
/// thread-safe: it builds its own GraspScenes from the key's seed.

#include <nlohmann/json.hpp>

#include "batch/batch_runner.h"
#include "trials/trial_setup.h"

namespace grasp::cli {

/// The first `num_grasps` candidates (in a seeded shuffled order) of the key's view, each
/// executed and lifted. Line: {"num_candidates", "grasps": [{"X_WH", "opening_m", "grasp_type",
/// "wrist_travel_m", "outcome"}]} with X_WH the planner's pose X_WA (frame A, hand_geometry.h:
/// what the robot believes it commanded).
nlohmann::json ExplorationTrial(const TrialSetup& setup, const TrialKey& key, int num_grasps);

}  // namespace grasp::cli
