#pragma once
/// @file
/// Helpers for sim tests of the hand: the project's hand, a top-down hand pose, a box on the table.

#include <filesystem>
#include <functional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp_sim/hand/hand.h"
#include "grasp_sim/hand/urdf_hand_loader.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "grasp_sim/scene/grasp_executor.h"
#include "grasp_sim/scene/sim_config.h"
#include "grasp_sim/world/world.h"
#include "test_utilities/test_utilities.h"

namespace grasp::testing {

/// The project's hand description file.
inline std::filesystem::path HandYaml() {
  return SourceDir() / "assets/hands/two_finger_adaptive.yaml";
}
/// The earlier hand of rigid parallel fingers (<mimic>), kept as the mimic example.
inline std::filesystem::path ParallelHandYaml() {
  return SourceDir() / "assets/hands/two_finger_parallel.yaml";
}
/// The project's simulation config file.
inline std::filesystem::path SimYaml() { return SourceDir() / "assets/configs/sim.yaml"; }

/// A hand pose looking straight down (z_H = -z_W, x_H = x_W) with the palm centre at p_WH.
inline Eigen::Isometry3d TopDownPose(const Eigen::Vector3d& p_WH) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = p_WH;
  return X;
}

/// Pose of an object standing on the table at (x, y) with its lowest point at z_W = 0.
inline Eigen::Isometry3d RestingPose(const sim::ObjectModel& model, double x, double y) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, sim::LowestPointBelowOrigin(model));
  return X;
}

/// One trial of `description` on a 5 x 5 x 10 cm, 0.3 kg box standing at the origin: its scripted
/// top-down grasp, closed, lifted, held and shaken by the executor from the project's sim config.
/// `inspect` sees the hand after the trial.
inline sim::GraspTrialResult GraspAndLiftABox(
    const sim::HandDescription& description,
    const std::function<void(const sim::Hand&)>& inspect = {}) {
  const sim::SimConfig config = sim::LoadSimConfig(SimYaml());
  sim::World world(config.physics);
  const sim::ObjectModel model = sim::MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8);
  const sim::ObjectHandle object = world.AddObject(model, RestingPose(model, 0, 0));
  const Eigen::Isometry3d X_WH =
      sim::TopDownGraspPose(model, world.object_pose(object), description);
  sim::Hand hand(world, description,
                 X_WH * Eigen::Translation3d(0, 0, -config.executor.pregrasp_distance_m),
                 description.actuator.open_position_rad);
  sim::GraspExecutor executor(world, hand, object, config.executor);
  const sim::GraspTrialResult out = executor.Run(X_WH, description.actuator.open_position_rad);
  if (inspect) inspect(hand);
  return out;
}

}  // namespace grasp::testing
