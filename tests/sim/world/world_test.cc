#include "grasp_sim/world/world.h"

#include <cmath>
#include <limits>

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

TEST(World, BoxComesToRestOnTheTable) {
  World world;
  const ObjectModel box = MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8);
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = Eigen::Vector3d(0.1, 0.0, 0.08);  // 3 cm above resting height
  const ObjectHandle h = world.AddObject(box, X_WO);
  ASSERT_EQ(world.StepN(480), SimStatus::kOk);
  constexpr double kRestTolerance = 2e-3;  // contact margin and residual penetration
  EXPECT_NEAR(world.object_pose(h).translation().z(), 0.05, kRestTolerance);
  EXPECT_LT(world.object_linear_velocity(h).norm(), 1e-2);
}

TEST(World, NonDiagonalInertiaKeepsTheObjectFrame) {
  World world;
  ObjectModel box = MakeBoxModel("rotated", {0.02, 0.04, 0.08}, 0.2, 0.8);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  box.parts[0].X_OP.linear() = R;
  box.I_O = R * box.I_O * R.transpose();  // no longer diagonal in O
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = Eigen::Vector3d(0, 0, 0.5);
  const ObjectHandle h = world.AddObject(box, X_WO);
  constexpr double kExact = 1e-12;  // round trip through the principal-axis frame
  EXPECT_TRUE(grasp::testing::PosesNear(world.object_pose(h), X_WO, kExact, kExact));
}

TEST(World, DetectsFaultsInsteadOfCrashing) {
  World world;
  const ObjectHandle h = world.AddObject(MakeBoxModel("box", {0.05, 0.05, 0.05}, 0.1, 0.8),
                                         Eigen::Isometry3d::Identity());
  Eigen::Isometry3d below = Eigen::Isometry3d::Identity();
  below.translation().z() = -0.5;
  world.SetObjectPose(h, below);
  EXPECT_EQ(world.CheckHealth(), SimStatus::kBelowTable);
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::numeric_limits<double>::quiet_NaN();
  world.SetObjectPose(h, nan);
  EXPECT_EQ(world.CheckHealth(), SimStatus::kNonFinite);
}

TEST(World, RejectsBadObjects) {
  World world;
  ObjectModel no_parts = MakeBoxModel("empty", {0.05, 0.05, 0.05}, 0.1, 0.8);
  no_parts.parts.clear();
  GRASP_EXPECT_THROW_MESSAGE(world.AddObject(no_parts, Eigen::Isometry3d::Identity()), InputError,
                             "'empty': has no collision parts");
  ObjectModel bad_inertia = MakeBoxModel("flat", {0.05, 0.05, 0.05}, 0.1, 0.8);
  bad_inertia.I_O(2, 2) = -1.0;
  GRASP_EXPECT_THROW_MESSAGE(world.AddObject(bad_inertia, Eigen::Isometry3d::Identity()),
                             InputError, "not positive definite");
  PhysicsConfig slow;
  slow.time_step_s = 0.01;
  GRASP_EXPECT_THROW_MESSAGE(World{slow}, InputError, "time_step_s");
}

// The fingers' contact rows start from the last step's impulse (docs/performance.md): the solver
// mode gains the flag (or-ed in: the friction flags stay), and 0 leaves it off.
TEST(World, ArticulatedWarmStartingIsOrEdIntoTheSolverMode) {
  const World warm;
  const btContactSolverInfo& info = warm.bullet_world()->getSolverInfo();
  EXPECT_TRUE(info.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING);
  EXPECT_TRUE(info.m_solverMode & SOLVER_USE_WARMSTARTING);
  EXPECT_DOUBLE_EQ(info.m_articulatedWarmstartingFactor, 1.0);
  PhysicsConfig cold;
  cold.articulated_warmstarting = 0.0;
  EXPECT_FALSE(World{cold}.bullet_world()->getSolverInfo().m_solverMode &
               SOLVER_USE_ARTICULATED_WARMSTARTING);
  cold.articulated_warmstarting = 1.5;
  GRASP_EXPECT_THROW_MESSAGE(World{cold}, InputError, "articulated_warmstarting");
}

}  // namespace
}  // namespace grasp::sim
