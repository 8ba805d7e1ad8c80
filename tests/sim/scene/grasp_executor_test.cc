#include "grasp_sim/scene/grasp_executor.h"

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
  explicit Scene(const ObjectModel& model,
                 const Eigen::Isometry3d& X_WH_grasp_offset = Eigen::Isometry3d::Identity())
      : config(LoadSimConfig(SimYaml())), world(config.physics) {
    const HandDescription description = LoadHandDescription(HandYaml());
    object = world.AddObject(model, RestingPose(model, 0, 0));
    X_WH_grasp =
        TopDownGraspPose(model, world.object_pose(object), description) * X_WH_grasp_offset;
    const Eigen::Isometry3d X_WH_pre =
        X_WH_grasp * Eigen::Translation3d(0, 0, -config.executor.pregrasp_distance_m);
    hand = std::make_unique<Hand>(world, description, X_WH_pre,
                                  description.actuator.open_position_rad);
    executor = std::make_unique<GraspExecutor>(world, *hand, object, config.executor);
  }
  GraspTrialResult Run() {
    return executor->Run(X_WH_grasp, hand->description().actuator.open_position_rad);
  }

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
  const GraspTrialResult out = scene.Run();
  EXPECT_EQ(ToString(out.status()), "stable");
  EXPECT_TRUE(out.closing.stalled);
  EXPECT_EQ(out.closing.contact_links_at_reading.size(), 2u);
  ASSERT_TRUE(out.lift.has_value());
  EXPECT_LT(out.lift->displacement_m, scene.config.executor.success_max_displacement_m);
  // The object really went up with the hand: 15 cm lift, less the slip allowed.
  const double lifted = scene.world.object_pose(scene.object).translation().z() - 0.05;
  EXPECT_GT(lifted,
            scene.config.executor.lift_height_m - scene.config.executor.success_max_displacement_m);
  ASSERT_EQ(out.closing.phases.size(), 4u);
  EXPECT_EQ(out.closing.phases[0].name, "place");
  ASSERT_EQ(out.lift->phases.size(), 3u);
  EXPECT_EQ(out.lift->phases[2].name, "shake");
}

// The hold ends once the box and the hand have been at rest for hold_rest_window_s
// (docs/protocol.md, "Ending the hold early"), and lasts hold_time_s with the window at 0; the
// box is held either way.
TEST(GraspExecutor, TheHoldEndsOnceEverythingIsAtRest) {
  const ObjectModel box = MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8);
  Scene early(box);
  const ExecutorConfig& e = early.config.executor;
  ASSERT_GT(e.hold_rest_window_s, 0.0);  // the shipped config ends the hold early
  const GraspTrialResult a = early.Run();
  ASSERT_TRUE(a.lift.has_value());
  EXPECT_EQ(a.status(), GraspStatus::kStable);
  const PhaseTiming& hold = a.lift->phases.at(1);
  EXPECT_EQ(hold.name, "hold");
  EXPECT_GE(hold.sim_time_s, e.hold_rest_window_s - 1e-9);
  EXPECT_LT(hold.sim_time_s, e.hold_time_s / 2);
  EXPECT_TRUE(early.executor->AtRest());  // still at rest at the decision

  Scene whole(box);
  whole.config.executor.hold_rest_window_s = 0.0;
  whole.executor = std::make_unique<GraspExecutor>(whole.world, *whole.hand, whole.object,
                                                   whole.config.executor);
  const GraspTrialResult b = whole.Run();
  ASSERT_TRUE(b.lift.has_value());
  EXPECT_EQ(b.status(), GraspStatus::kStable);
  EXPECT_NEAR(b.lift->phases.at(1).sim_time_s, e.hold_time_s, 1e-9);
  EXPECT_NEAR(b.lift->displacement_m, a.lift->displacement_m, 1e-3);
}

TEST(GraspExecutor, GraspCatchingFiveMillimetresOfAnEdgeTurnsTheBox) {
  // The fingers are 20.4 mm wide along y_H (as wide as their pads); shifting the hand by
  // 25 + 10.2 - 5 mm along y_H leaves 5 mm of the 50 mm box face between the pads. Backing the
  // hand off along -z_H by kBackOffM leaves only the top 5 mm of the box between the fingertips:
  // the pads hold a 5 x 5 mm patch at the box's top edge. Its points span little of the
  // soft-finger patch, so spinning friction carries most of the torque of the box's weight about
  // the closing axis, and the box turns.
  constexpr double kBackOffM = 0.0636;  // tips at 148.6 mm below the palm when closed on 50 mm
  Scene scene(MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8), Shift(0, 0.0302, -kBackOffM));
  const GraspTrialResult out = scene.Run();
  EXPECT_FALSE(out.closing.contact_links_at_reading.empty());  // it did catch the edge
  ASSERT_TRUE(out.lift.has_value());
  // Measured 0.30 rad (a centred grasp: below 0.01 rad, CentredGraspLiftsABox).
  constexpr double kTurnedRad = 0.15;
  EXPECT_GT(out.lift->rotation_rad, kTurnedRad) << ToString(out.status());
}

TEST(GraspExecutor, GraspOnEmptyAirReportsNoContact) {
  Scene scene(MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8), Shift(0, 0.25, 0));
  const GraspTrialResult out = scene.Run();
  EXPECT_EQ(out.status(), GraspStatus::kNoContact);
  EXPECT_EQ(out.closing.status, ClosingStatus::kNoContact);
  EXPECT_FALSE(out.lift.has_value());  // nothing to lift
  EXPECT_TRUE(out.closing.contact_links_at_reading.empty());
  EXPECT_EQ(out.closing.phases.size(), 4u);  // stops at the reading point
}

TEST(GraspExecutor, ClosingAndLiftResultsKeepTheirOwnVocabularies) {
  EXPECT_EQ(ToString(ClosingStatus::kTouching), "touching");
  EXPECT_EQ(ToString(ClosingStatus::kNoContact), "no_contact");
  ClosingResult closing;
  closing.status = ClosingStatus::kNoContact;
  EXPECT_EQ(closing.UnliftedOutcome(), GraspStatus::kNoContact);
  closing.status = ClosingStatus::kSimFault;
  EXPECT_EQ(closing.UnliftedOutcome(), GraspStatus::kSimFault);
  closing.status = ClosingStatus::kTouching;  // only the lift test can tell this one's outcome
  EXPECT_THROW((void)closing.UnliftedOutcome(), std::logic_error);
  GraspTrialResult trial{closing, LiftResult{}};
  trial.lift->status = GraspStatus::kSlipped;
  EXPECT_EQ(trial.status(), GraspStatus::kSlipped);
}

// Object pose and hand joints every step of a whole trial plus an adaption action.
std::vector<double> Trajectory() {
  Scene scene(MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8));
  std::vector<double> samples;
  scene.world.AddPreStepCallback([&] {
    const Eigen::Isometry3d X = scene.world.object_pose(scene.object);
    samples.insert(samples.end(), X.data(), X.data() + 16);
    const Eigen::VectorXd q = scene.hand->joint_positions();
    samples.insert(samples.end(), q.data(), q.data() + q.size());
  });
  scene.executor->Grasp(scene.X_WH_grasp, 0.0);
  scene.executor->Adapt(Eigen::Vector3d(0, 0.008, 0), 0.0);
  scene.executor->LiftAndEvaluate();
  return samples;
}

TEST(GraspExecutor, SameCommandsGiveABitIdenticalTrajectory) {
  const std::vector<double> a = Trajectory();
  const std::vector<double> b = Trajectory();
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b);  // exact: determinism
}

TEST(GraspExecutor, AdaptionTranslatesTheHandInItsOwnFrame) {
  Scene scene(MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8));
  ASSERT_EQ(scene.executor->Grasp(scene.X_WH_grasp, 0.0).status, ClosingStatus::kTouching);
  const Eigen::Isometry3d X_HO_before = scene.executor->ObjectInHand();
  const ClosingResult out = scene.executor->Adapt(Eigen::Vector3d(0, 0.008, 0), 0.0);
  EXPECT_EQ(out.status, ClosingStatus::kTouching);
  EXPECT_TRUE(out.stalled);
  const Eigen::Vector3d moved = out.X_HO_reading.translation() - X_HO_before.translation();
  constexpr double kRegraspSlopM = 0.002;  // the object shifts a little when released and regrasped
  EXPECT_NEAR(moved.y(), -0.008, kRegraspSlopM);  // the hand moved +8 mm along y_H
  EXPECT_EQ(out.phases.front().name, "open");
}

}  // namespace
}  // namespace grasp::sim
