#pragma once
/// @file
/// The steps every stage's trial shares (exploration, experience and paired test trials): the
/// single view, the line header, and the lift that ends a branch.

#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include "batch/batch_runner.h"
#include "grasp/perception/object_shape.h"
#include "grasp/perception/scene_perception.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "records/stage_line.h"
#include "trials/trial_setup.h"

namespace grasp::cli {

/// The segmented view of a scene: render with the scene's camera stream, then PerceiveScene with
/// the setup's perception settings and Rng(DeriveSeed(seed, "perception", view)); `view` is 0
/// for the first view of a trial and k for the view of a method row's k-th re-plan
/// (records/method_row.h). Deterministic per seed and view.
PerceivedScene ObserveScene(const TrialSetup& setup, sim::GraspScene& scene, int view = 0);

/// The view's shape context (grasp/perception/object_shape.h): the 2.5D solid of the segmented
/// object points on the support plane, with the planner's voxel edge as its cell; not valid when
/// no support plane was found.
ShapeContext ViewShapeContext(const TrialSetup& setup, const PerceivedScene& view);

/// Where the robot believes its hand is: where it placed it (`X_WH_planned`, the calibration
/// error unknown to it) moved by what its own kinematics measured since (`X_WH_measured` relative
/// to `X_WH_commanded`, the pose the placement actually commanded). Never the true pose.
Eigen::Isometry3d BelievedHandPose(const Eigen::Isometry3d& X_WH_planned,
                                   const Eigen::Isometry3d& X_WH_commanded,
                                   const Eigen::Isometry3d& X_WH_measured);

/// The shape context of the grasp `attempt` holds, at its reading: ShapeContext::Features at the
/// believed hand pose (the placement planned at `X_WH_planned` and commanded at
/// `X_WH_commanded`) and the reading's grasp centre.
Eigen::VectorXd GraspContext(const ShapeContext& context, const Eigen::Isometry3d& X_WH_planned,
                             const Eigen::Isometry3d& X_WH_commanded,
                             const sim::GraspAttempt& attempt);

/// The header of every stage's line (records/stage_line.h) of `key`, status "ok".
LineHeader MakeLineHeader(const TrialKey& key, std::uint64_t seed);

/// Every branch ends the same way: a closing that touches the object is lifted and judged
/// (docs/protocol.md); any other keeps its own outcome (no contact, a simulation fault) without
/// a lift. Returns the lift test's result, nullopt when nothing was lifted.
std::optional<sim::LiftResult> LiftIfTouching(sim::GraspScene& scene,
                                              const sim::ClosingResult& closing);
/// The same; `scene` may be null when `closing` does not touch the object.
std::optional<sim::LiftResult> LiftIfTouching(sim::GraspScene* scene,
                                              const sim::ClosingResult& closing);
/// The grasps the calling thread has judged since it began: every branch's outcome a trial asks
/// for (a lift test, or an outcome without one), whether simulated (LiftIfTouching) or reused
/// from a bit-identical branch already simulated (CountReusedGrasp). The grasps a trial
/// executed are the difference over it (docs/performance.md, "Accounting").
struct GraspCounts {
  long judged = 0;
  long simulated = 0;
};
GraspCounts ThreadGraspCounts();
/// Counts a judged grasp whose outcome was reused, not simulated.
void CountReusedGrasp();
/// LiftIfTouching's outcome: the lift's status, else the closing's own.
sim::GraspStatus LiftIfHeld(sim::GraspScene& scene, const sim::ClosingResult& closing);

}  // namespace grasp::cli
