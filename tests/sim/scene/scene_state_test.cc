// One saved state for every branch of a trial (GraspScene::Save, the restoring constructor,
// World::SaveState / RestoreState): scenes restored from one state are bit-identical, and they
// continue the saved scene.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "grasp_sim/scene/grasp_scene.h"
#include "sim/scene/scene_test_objects.h"

namespace grasp::sim {
namespace scene_state {

using scene_tests::Assets;
using scene_tests::Box;

// Held 4 cm off its centre of mass the bar turns in the hand when lifted, so a restore that
// lost the grip's state would show.
const ObjectModel& Bar() { return scene_tests::WeightedBar(); }

GraspAttempt GraspTopDown(GraspScene& scene, const ObjectModel& model, double along_m = 0.0) {
  const Eigen::Isometry3d X_WO = scene.X_WO_true();
  Eigen::Isometry3d X_WH = TopDownGraspPose(model, X_WO, Assets().hand, -1.0, 0.004);
  if (along_m != 0.0) {  // across the bar, `along_m` along its axis
    X_WH.linear() = X_WH.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
    Eigen::Vector3d axis = X_WO.linear().col(0);
    axis.z() = 0.0;
    X_WH.translation() += along_m * axis.normalized();
  }
  return scene.Grasp(X_WH, 0.07, 0.05);
}

bool SameBits(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return a.matrix() == b.matrix();
}

TEST(SceneState, ScenesRestoredFromOneStateAreBitIdentical) {
  for (const ObjectModel* model : {&Box(), &Bar()}) {
    SCOPED_TRACE(model->id);
    GraspScene original(Assets(), *model, 5);
    ASSERT_TRUE(GraspTopDown(original, *model, model == &Bar() ? 0.04 : 0.0).closing.touching());
    const SceneState state = original.Save();
    GraspScene a(Assets(), *model, state), b(Assets(), *model, state);
    EXPECT_EQ(a.Save().Digest(), b.Save().Digest());
    const LiftResult lift_a = a.Lift(), lift_b = b.Lift();
    EXPECT_EQ(lift_a.status, lift_b.status);
    EXPECT_TRUE(SameBits(lift_a.X_HO_final, lift_b.X_HO_final));
    EXPECT_EQ(lift_a.displacement_m, lift_b.displacement_m);
    EXPECT_TRUE(SameBits(a.X_WO_true(), b.X_WO_true()));
  }
}

TEST(SceneState, ARestoredSceneHasTheSavedStateAndReadsAsTheSavedOne) {
  for (const ObjectModel* model : {&Box(), &Bar()}) {
    SCOPED_TRACE(model->id);
    GraspScene original(Assets(), *model, 7);
    ASSERT_TRUE(GraspTopDown(original, *model, model == &Bar() ? 0.04 : 0.0).closing.touching());
    const SceneState state = original.Save();
    GraspScene restored(Assets(), *model, state);
    // Every saved contact point found its manifold: the restored state is the saved one.
    EXPECT_EQ(restored.lost_contact_points(), 0);
    EXPECT_EQ(restored.Save().Digest(), state.Digest());
    EXPECT_TRUE(SameBits(restored.X_WO_true(), original.X_WO_true()));
    EXPECT_TRUE(SameBits(restored.X_WH(), original.X_WH()));
    // The pads' images come from the contact impulses and the geometry: the same reading, from
    // the same tactile stream.
    EXPECT_EQ(restored.Read().ToFeatureVector(), original.Read().ToFeatureVector());
  }
}

TEST(SceneState, ARestoredSceneContinuesTheSavedOne) {
  // The restored world visits its contacts in another order than the saved one (Bullet keeps
  // them in the order they were found), so the two differ by rounding, not in outcome.
  for (const ObjectModel* model : {&Box(), &Bar()}) {
    SCOPED_TRACE(model->id);
    GraspScene original(Assets(), *model, 11);
    ASSERT_TRUE(GraspTopDown(original, *model, model == &Bar() ? 0.04 : 0.0).closing.touching());
    GraspScene restored(Assets(), *model, original.Save());
    const LiftResult expected = original.Lift(), got = restored.Lift();
    EXPECT_EQ(got.status, expected.status);
    EXPECT_NEAR(got.displacement_m, expected.displacement_m, 1e-3);
    EXPECT_LT((got.X_HO_final.translation() - expected.X_HO_final.translation()).norm(), 1e-3);
  }
}

TEST(SceneState, AStateBeforeAnyGraspRestoresTheSettledPlacement) {
  GraspScene original(Assets(), Box(), 3);
  GraspScene restored(Assets(), Box(), original.Save());
  EXPECT_TRUE(SameBits(restored.X_WO_initial(), original.X_WO_initial()));
  EXPECT_TRUE(SameBits(restored.X_WO_true(), original.X_WO_true()));
  const GraspAttempt expected = GraspTopDown(original, Box()), got = GraspTopDown(restored, Box());
  EXPECT_EQ(got.closing.status, expected.closing.status);
  // The same calibration draw: the scene's counters came with the state.
  EXPECT_TRUE(SameBits(got.X_WH_commanded, expected.X_WH_commanded));
  EXPECT_LT(
      (got.closing.X_HO_reading.translation() - expected.closing.X_HO_reading.translation()).norm(),
      1e-3);
}

TEST(SceneState, AStateOfAnotherObjectIsRejected) {
  GraspScene box(Assets(), Box(), 3);
  EXPECT_THROW(GraspScene(Assets(), Bar(), box.Save()), std::invalid_argument);
}

TEST(WorldState, RestoringIntoAWorldThatHasSteppedIsRejected) {
  World saved;
  saved.AddObject(Box(), Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.06)));
  saved.StepN(10);
  World stepped;
  stepped.AddObject(Box(), Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.06)));
  stepped.Step();
  EXPECT_THROW(stepped.RestoreState(saved.SaveState()), std::invalid_argument);
  World other;  // no object
  EXPECT_THROW(other.RestoreState(saved.SaveState()), std::invalid_argument);
  World fresh;
  fresh.AddObject(Box(), Eigen::Isometry3d::Identity());
  fresh.RestoreState(saved.SaveState());
  EXPECT_EQ(fresh.num_steps(), 10);
  EXPECT_EQ(fresh.SaveState().Digest(), saved.SaveState().Digest());
}

TEST(WorldState, AFaultedWorldsStateIsPutBackWithoutACollisionPass) {
  World faulted;
  const ObjectHandle box = faulted.AddObject(Box(), Eigen::Isometry3d::Identity());
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::nan("");
  faulted.SetObjectPose(box, nan);
  World fresh;
  fresh.AddObject(Box(), Eigen::Isometry3d::Identity());
  fresh.RestoreState(faulted.SaveState());  // no broadphase update of a non-finite box
  EXPECT_EQ(fresh.CheckHealth(), SimStatus::kNonFinite);
}

}  // namespace scene_state
}  // namespace grasp::sim
