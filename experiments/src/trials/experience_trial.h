#pragma once
/// @file
/// Stage 3's trial (pipeline/stages.h): a planned grasp, its reading and lift label; from the
/// identical state again, the same grasp plus one random action of A, that reading and its lift
/// label. Deterministic per key and thread-safe.

#include <nlohmann/json.hpp>

#include "batch/batch_runner.h"
#include "grasp/planner/grasp_planner.h"
#include "trials/trial_setup.h"

namespace grasp::cli {

/// The experience line of `key` with `planner` (docs/batch.md).
nlohmann::json ExperienceTrial(const TrialSetup& setup, const GraspPlanner& planner,
                               const TrialKey& key);

}  // namespace grasp::cli
