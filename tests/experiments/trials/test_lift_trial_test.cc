// The turn detector and the regrasp on scripted bars (docs/test_lift.md): a detector trained on
// the test lifts of other bars detects a bar held near its light end as turning, and its
// regrasp moves toward the heavy end; a bar held at its centre of mass is not detected as
// turning.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "grasp/regrasp/test_lift.h"
#include "grasp_sim/objects/off_centre_shapes.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "test_utilities/test_utilities.h"
#include "trials/test_lift_steps.h"

namespace grasp::cli {
namespace test_lift_trial {

using grasp::testing::SourceDir;

const sim::SceneAssets& Assets() {
  static const sim::SceneAssets assets = sim::SceneAssets::LoadDefaults(SourceDir() / "assets");
  return assets;
}

// A lying 4 x 4 cm box bar of `length_m`, its +x `dense_fraction` dense (3000 kg/m^3, the rest
// 200 kg/m^3).
sim::ObjectModel Bar(double length_m, double dense_fraction) {
  return sim::MakeWeightedBarObject("bar",
                                    {.round = false,
                                     .length_m = length_m,
                                     .width_m = 0.04,
                                     .height_m = 0.04,
                                     .dense_fraction = dense_fraction,
                                     .light_density_kg_m3 = 200.0,
                                     .dense_density_kg_m3 = 3000.0},
                                    0.8);
}

// One test lift of a top-down pinch across `bar`, `offset_m` from its centre of mass along its
// axis (x_H across the bar, y_H along it).
TestLiftStep TestLiftAcross(const sim::ObjectModel& bar, double offset_m, std::uint64_t seed) {
  sim::GraspScene scene(Assets(), bar, seed);
  const Eigen::Isometry3d X_WO = scene.X_WO_true();
  Eigen::Isometry3d X_WH = sim::TopDownGraspPose(bar, X_WO, Assets().hand, -1.0, 0.004);
  X_WH.linear() = X_WH.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  Eigen::Vector3d axis = X_WO.linear().col(0);
  axis.z() = 0.0;
  X_WH.translation() += offset_m * axis.normalized();
  const sim::GraspAttempt grasp = scene.Grasp(X_WH, 0.07, 0.0);
  EXPECT_TRUE(grasp.closing.touching());
  return RunTestLift(scene, grasp.reading, TestLiftSettings{});
}

Eigen::VectorXd Features(const TestLiftStep& step) {
  const TestLiftSettings s;
  return TurnFeatures(step.reading, Assets().tactile_layout().pitch_m, s.contact_threshold,
                      s.min_force_n);
}

// Trained on bars of two other lengths and dense fractions, at offsets along the bar on both
// sides of the centre of mass.
const TurnDetector& Detector() {
  static const TurnDetector detector = [] {
    std::vector<TurnExample> examples;
    int group = 0;
    for (const auto& [length, dense] : std::vector<std::pair<double, double>>{
             {0.20, 0.5}, {0.28, 0.3}, {0.22, 0.35}, {0.26, 0.45}}) {
      const sim::ObjectModel bar = Bar(length, dense);
      for (const double offset : {-0.12, -0.10, -0.08, -0.06, -0.04, -0.02, 0.0, 0.02, 0.04}) {
        const TestLiftStep step =
            TestLiftAcross(bar, offset, 7 + static_cast<std::uint64_t>(group));
        examples.push_back({Features(step), step.truth.label, group, step.truth.com_side});
      }
      ++group;
    }
    TurnDetectorSettings settings;
    settings.klr.folds = 2;
    return TurnDetector::Train(examples, settings);
  }();
  return detector;
}

TEST(TestLiftTrial, ABarHeldNearItsLightEndTurnsIsDetectedAndTheRegraspGoesToTheHeavyEnd) {
  const TestLiftStep step = TestLiftAcross(Bar(0.24, 0.4), -0.09, 3);
  ASSERT_EQ(step.sim_status, sim::SimStatus::kOk);
  EXPECT_EQ(step.truth.label, TurnClass::kRotation) << step.truth.rotation_deg << " deg";
  const TurnEstimate estimate = Detector().Classify(Features(step));
  EXPECT_EQ(estimate.turn, TurnClass::kRotation) << estimate.p_rotation;
  EXPECT_EQ(estimate.sense, step.truth.com_side) << estimate.p_plus;
  // The regrasp's move along y_H, on an object reaching 15 cm to either side: toward the centre
  // of mass (its side of y_H), by each rule that reads the turn.
  const double move = RegraspMove(RegraspRule::kWrench, estimate, step.reading.load_top,
                                  TestLiftSettings{}.min_force_n, {-0.15, 0.15}, 0.0, 0.01, 0.5);
  EXPECT_GT(move * step.truth.com_side, 0.0) << move;
  const double halfway = RegraspMove(RegraspRule::kHalfway, estimate, step.reading.load_top,
                                     TestLiftSettings{}.min_force_n, {-0.15, 0.15}, 0.0, 0.01, 0.5);
  EXPECT_GT(halfway * step.truth.com_side, 0.0) << halfway;
}

TEST(TestLiftTrial, ABarHeldAtItsCentreOfMassIsNotDetectedAsTurning) {
  const TestLiftStep step = TestLiftAcross(Bar(0.24, 0.4), 0.0, 3);
  ASSERT_EQ(step.sim_status, sim::SimStatus::kOk);
  EXPECT_NE(step.truth.label, TurnClass::kRotation) << step.truth.rotation_deg << " deg";
  const TurnEstimate estimate = Detector().Classify(Features(step));
  EXPECT_NE(estimate.turn, TurnClass::kRotation) << estimate.p_rotation;
}

}  // namespace test_lift_trial
}  // namespace grasp::cli
