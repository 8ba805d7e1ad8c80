#pragma once
/// @file
/// What one trial of any stage needs, and nothing more: the shared assets, the object library,
/// the planner's hand frame, the action set, the perception settings and the base seed. The
/// pipeline (pipeline/pipeline_context.h) makes one from its configs; a unit test makes one from
/// built-in objects. Every member is immutable and shared by the worker threads.

#include <cstdint>
#include <string>

#include "batch/batch_runner.h"
#include "grasp/adaption/action_set.h"
#include "grasp/perception/scene_perception.h"
#include "grasp/planner/grasp_planner.h"
#include "grasp/planner/hand_geometry.h"
#include "grasp_sim/hand/palm_face_frame.h"
#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "trials/test_lift_steps.h"

namespace grasp::cli {

/// The shared, immutable part of every trial.
struct TrialSetup {
  const sim::SceneAssets& assets;  ///< hand, sim, camera and scene configs
  const sim::ObjectLibrary& library;
  /// The planner's hand frame A and model of the hand, and the one conversion X_WA -> X_WH.
  const sim::PalmFaceFrame& hand_frame;
  const ActionSet& actions;  ///< the adaption's action set A
  /// How a depth image becomes the segmented cloud: the planner's own settings
  /// (GraspPlannerSettings::perception), so every command perceives as the planner does.
  PerceptionSettings perception;
  std::uint64_t base_seed = 0;  ///< every trial's seed derives from it (StageSeed)
  TestLiftSettings test_lift;   ///< the test lift of the experience and the test-lift rows

  /// The planner's model of the hand (hand_frame's).
  const HandGeometry& planner_hand() const { return hand_frame.planner_geometry(); }
};

/// The planner's settings in the reproduction: the library's defaults, except that the best fit
/// is taken whatever its score (a grasp on a poor fit is still a grasp; refusing to grasp fails
/// the trial in both branches, so a robot would rather try).
GraspPlannerSettings PlannerSettings();

/// Seed of a trial of `stage` ("explore", "experience", "test") on `key`:
/// DeriveSeed(base_seed, "<stage>/<object>", seed index).
std::uint64_t StageSeed(const TrialSetup& setup, const std::string& stage, const TrialKey& key);

}  // namespace grasp::cli
