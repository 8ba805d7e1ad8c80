// The test lift (GraspExecutor::TestLift, GraspScene::TestLift) and the wrist sensor it reads
// (Hand::WristWrench), on a lying bar with a dense end held across at its centre of mass and
// off it.
#include <cmath>

#include <gtest/gtest.h>

#include "grasp_sim/scene/grasp_scene.h"
#include "sim/scene/scene_test_objects.h"

namespace grasp::sim {
namespace test_lift {

using scene_tests::Assets;

const ObjectModel& Bar() { return scene_tests::WeightedBar(); }

// A top-down pinch across the bar `offset_m` from its centre of mass along its axis (x_H across
// the bar, y_H along it), the fingertips 4 mm above the table, the wrist following their rise.
GraspAttempt GraspAcross(GraspScene& scene, double offset_m) {
  const Eigen::Isometry3d X_WO = scene.X_WO_true();
  Eigen::Isometry3d X_WH = TopDownGraspPose(Bar(), X_WO, Assets().hand, -1.0, 0.004);
  X_WH.linear() = X_WH.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  Eigen::Vector3d axis = X_WO.linear().col(0);
  axis.z() = 0.0;
  X_WH.translation() += offset_m * axis.normalized();
  return scene.Grasp(X_WH, 0.07, 0.05);
}

// The ideal sensor's load at the top of a test lift: the bar's weight in H, and its moment about
// H's origin (r x w, with r the centre of mass in H at the top).
Wrench ExpectedLoad(const GraspScene& scene, const TestLiftResult& lift) {
  const Eigen::Matrix3d R_HW = scene.X_WH().linear().transpose();
  const Eigen::Vector3d w_H = R_HW * Eigen::Vector3d(0.0, 0.0, -9.81 * Bar().mass_kg);
  Wrench expected;
  expected << w_H, lift.X_HO_top.translation().cross(w_H);
  return expected;
}

TEST(TestLift, TheWristReadsTheHangingBarsWeightAndItsMomentAboutTheClosingAxis) {
  // At the centre of mass and 4 cm off it, the bar hangs free of the table at the top.
  for (const double offset_m : {0.0, 0.04}) {
    GraspScene scene(Assets(), Bar(), 3);
    ASSERT_TRUE(GraspAcross(scene, offset_m).closing.touching());
    const TestLiftObservation seen = scene.TestLift({});
    ASSERT_EQ(seen.truth.sim_status, SimStatus::kOk);
    ASSERT_TRUE(seen.truth.held_at_top);
    const Wrench expected = ExpectedLoad(scene, seen.truth);
    // The force balances the weight to the solver's precision; the moment about the closing
    // axis x_H (the one the regrasp reads) within 0.04 N m: the solver's angular rows carry
    // some of the grip's internal torque (docs/test_lift.md, "The wrist sensor").
    EXPECT_LT((seen.truth.wrench_top.head<3>() - expected.head<3>()).norm(), 0.01)
        << offset_m << ": " << seen.truth.wrench_top.transpose();
    EXPECT_NEAR(seen.truth.wrench_top[3], expected[3], 0.04) << offset_m;
    // The reading the robot gets differs from the ideal one by the sensor's errors only.
    EXPECT_LT((seen.wrench_top - seen.truth.wrench_top).head<3>().norm(), 2.0);
  }
}

TEST(TestLift, SetsTheBarBackDownStillHeldAndKeepsTheReadingPoint) {
  GraspScene scene(Assets(), Bar(), 3);
  ASSERT_TRUE(GraspAcross(scene, 0.0).closing.touching());
  const double z_before = scene.X_WO_true().translation().z();
  const TestLiftObservation seen = scene.TestLift({});
  ASSERT_EQ(seen.truth.sim_status, SimStatus::kOk);
  EXPECT_NEAR(scene.X_WO_true().translation().z(), z_before, 0.003);
  EXPECT_FALSE(seen.top.pads.empty());
  // The lift test after it judges the motion since the grasp's reading: at the centre of mass
  // the bar holds.
  EXPECT_EQ(ToString(scene.Lift().status), "stable");
}

TEST(TestLift, TheSameSeedGivesTheSameSensorReadings) {
  GraspScene a(Assets(), Bar(), 5), b(Assets(), Bar(), 5);
  ASSERT_TRUE(GraspAcross(a, 0.04).closing.touching());
  ASSERT_TRUE(GraspAcross(b, 0.04).closing.touching());
  const TestLiftObservation sa = a.TestLift({}), sb = b.TestLift({});
  EXPECT_EQ(sa.wrench_top, sb.wrench_top);
  EXPECT_EQ(sa.top.ToFeatureVector(), sb.top.ToFeatureVector());
}

TEST(TestLift, IsRejectedBeforeAGrasp) {
  GraspScene scene(Assets(), Bar(), 3);
  EXPECT_THROW(scene.TestLift({}), std::invalid_argument);
}

}  // namespace test_lift
}  // namespace grasp::sim
