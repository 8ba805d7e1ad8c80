#include "grasp_sim/grasp_executor.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "test_utilities/hand_scene.h"

namespace grasp::sim {
namespace {

using grasp::testing::HandYaml;
using grasp::testing::RestingPose;
using grasp::testing::SimYaml;

// One scene: the project's hand and config, one object resting at the origin.
struct Scene {
  explicit Scene(const ObjectModel& model, const Eigen::Isometry3d& X_WH_grasp_offset = Eigen::Isometry3d::Identity())
      : config(LoadSimConfig(SimYaml())), world(config.physics) {
    const HandDescription description = LoadHandDescription(HandYaml());
    object = world.AddObject(model, RestingPose(model, 0, 0));
    X_WH_grasp = TopDownGraspPose(model, world.object_pose(object), description) * X_WH_grasp_offset;
    const Eigen::Isometry3d X_WH_pre = X_WH_grasp * Eigen::Translation3d(0, 0, -config.executor.pregrasp_distance_m);
    hand = std::make_unique<Hand>(world, description, X_WH_pre, description.actuator.open_position_rad);
    executor = std::make_unique<GraspExecutor>(world, *hand, object, config.executor);
  }
  GraspOutcome Run() { return executor->Run(X_WH_grasp, hand->description().actuator.open_position_rad); }

  SimConfig config;
  World world;
  ObjectHandle object;
  Eigen::Isometry3d X_WH_grasp;
  std::unique_ptr<Hand> hand;
  std::unique_ptr<GraspExecutor> executor;
};

Eigen::Isometry3d Shift(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

TEST(GraspExecutor, CentredGraspLiftsABox) {
  Scene scene(MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8));
  const GraspOutcome out = scene.Run();
  EXPECT_EQ(ToString(out.status), "stable");
  EXPECT_TRUE(out.stalled);
  EXPECT_EQ(out.contact_links_at_reading.size(), 2u);
  EXPECT_LT(out.displacement_m, scene.config.executor.success_max_displacement_m);
  // The object really went up with the hand: 15 cm lift, less the slip allowed.
  const double lifted = scene.world.object_pose(scene.object).translation().z() - 0.05;
  EXPECT_GT(lifted, scene.config.executor.lift_height_m - scene.config.executor.success_max_displacement_m);
  ASSERT_EQ(out.phases.size(), 7u);
  EXPECT_EQ(out.phases[0].name, "place");
  EXPECT_EQ(out.phases[6].name, "shake");
}

TEST(GraspExecutor, GraspCatchingFiveMillimetresOfAnEdgeFails) {
  // The fingers are 30 mm wide along y_H; shifting the hand by 25 + 15 - 5 mm along y_H leaves
  // 5 mm of the 50 mm box face between the pads.
  Scene scene(MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8), Shift(0, 0.035, 0));
  const GraspOutcome out = scene.Run();
  EXPECT_NE(out.status, GraspStatus::kStable) << ToString(out.status);
  EXPECT_NE(out.status, GraspStatus::kSimFault);
}

TEST(GraspExecutor, GraspOnEmptyAirReportsNoContact) {
  Scene scene(MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8), Shift(0, 0.25, 0));
  const GraspOutcome out = scene.Run();
  EXPECT_EQ(out.status, GraspStatus::kNoContact);
  EXPECT_TRUE(out.contact_links_at_reading.empty());
  EXPECT_EQ(out.phases.size(), 4u);  // stops at the reading point
}

}  // namespace
}  // namespace grasp::sim
