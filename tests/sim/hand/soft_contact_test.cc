// The soft-finger contact of the project hand (docs/hand.md): torsional friction sized from the
// contact patch keeps a pinched ball from spinning about the contact line, and the two Bullet
// pitfalls that would switch it off silently.
#include <cmath>
#include <cstdio>

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "grasp_sim/hand/hand.h"
#include "grasp_sim/scene/grasp_executor.h"
#include "grasp_sim/scene/sim_config.h"
#include "test_utilities/hand_scene.h"

namespace grasp::sim {
namespace {

using grasp::testing::HandYaml;
using grasp::testing::SimYaml;
using grasp::testing::TopDownPose;

// A 65 mm ball (a true sphere: it touches a pad in one point, see World's contact generation) of
// 0.15 kg (a baseball's size and mass) whose centre of mass sits kComOffsetM
// below its centre, as in fruit: pinched at its equator, the weight hangs below the contact line,
// and the shake swings it about that line unless the contacts resist spin.
constexpr double kRadiusM = 0.0325, kMassKg = 0.15, kComOffsetM = 0.008;

ObjectModel OffsetBall() {
  ObjectModel model;
  model.id = "offset_ball";
  model.mass_kg = kMassKg;
  ConvexPart part;
  part.kind = ConvexPart::Kind::kSphere;
  part.radius_m = kRadiusM;
  part.X_OP.translation() = Eigen::Vector3d(0, 0, kComOffsetM);  // O is the centre of mass
  model.parts.push_back(part);
  const double i_centre = 0.4 * kMassKg * kRadiusM * kRadiusM;
  const double i_tilt = i_centre + kMassKg * kComOffsetM * kComOffsetM;
  model.I_O = Eigen::Vector3d(i_tilt, i_tilt, i_centre).asDiagonal();
  model.friction = 0.9;  // rubber (materials.yaml: balls)
  return model;
}

// Rotation of the ball in the hand about the closing axis x_H, from the reading to the decision.
// 0 when the grasp did not touch the ball (nothing lifted).
double TurnAboutClosingAxis(const GraspTrialResult& trial) {
  if (!trial.lift) return 0.0;
  const LiftResult& out = *trial.lift;
  const Eigen::AngleAxisd turn(out.X_HO_reading.linear().transpose() * out.X_HO_final.linear());
  const Eigen::Vector3d w_H = out.X_HO_reading.linear() * (turn.angle() * turn.axis());
  return std::abs(w_H.x());
}

// A top-down pinch of the ball at its equator with the project hand; `patch_scale` scales the
// skin's contact patch (0: no torsional friction), `two_friction_directions` keeps or drops
// SOLVER_USE_2_FRICTION_DIRECTIONS from the solver mode.
GraspTrialResult PinchAndShake(double patch_scale, bool two_friction_directions = true) {
  const SimConfig config = LoadSimConfig(SimYaml());
  World world(config.physics);
  if (!two_friction_directions) {
    world.bullet_world()->getSolverInfo().m_solverMode &= ~SOLVER_USE_2_FRICTION_DIRECTIONS;
  }
  const ObjectModel ball = OffsetBall();
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = Eigen::Vector3d(0, 0, kRadiusM - kComOffsetM);  // resting on the table
  const ObjectHandle object = world.AddObject(ball, X_WO);
  world.StepN(120);
  HandDescription hand_description = LoadHandDescription(HandYaml());
  hand_description.skin.patch_semi_axis_a_m *= patch_scale;
  hand_description.skin.patch_semi_axis_b_m *= patch_scale;
  // Pads level with the ball's centre: the palm is the pads' depth (36.2 + 80 + 25 mm at the
  // 65 mm opening, from the kinematics) above it.
  const Eigen::VectorXd q = hand_description.JointPositionsForActuator(0.0);
  const double pad_depth = hand_description.PadPosesInHand(q)[0].translation().z();
  const double centre_z = world.object_pose(object).translation().z() + kComOffsetM;
  const Eigen::Isometry3d X_WH = TopDownPose({0, 0, centre_z + pad_depth});
  Hand hand(world, hand_description,
            X_WH * Eigen::Translation3d(0, 0, -config.executor.pregrasp_distance_m), 0.0);
  GraspExecutor executor(world, hand, object, config.executor);
  const double travel = 0.05;  // the wrist follows the pads' rise so they stay at the equator
  return executor.Run(X_WH, 0.0, {}, travel);
}

// The bar: less than 0.05 rad about the closing axis through the shake.
constexpr double kMaxTurnRad = 0.05;

TEST(Soft, SpherePinchedBetweenDistalPadsDoesNotSpinThroughTheShake) {
  const GraspTrialResult out = PinchAndShake(1.0);
  std::printf("with torsional friction: %s, turned %.4f rad about x_H\n",
              ToString(out.status()).c_str(), TurnAboutClosingAxis(out));
  EXPECT_EQ(ToString(out.status()), "stable");
  EXPECT_LT(TurnAboutClosingAxis(out), kMaxTurnRad);
}

TEST(Soft, SpherePinchedWithoutSpinningFrictionSwingsThroughTheShake) {
  const GraspTrialResult out = PinchAndShake(0.0);
  std::printf("without torsional friction: %s, turned %.4f rad about x_H\n",
              ToString(out.status()).c_str(), TurnAboutClosingAxis(out));
  EXPECT_GT(TurnAboutClosingAxis(out), kMaxTurnRad);
}

// Bullet pitfall 1: the multibody solver solves spinning friction only while the solver mode
// keeps SOLVER_USE_2_FRICTION_DIRECTIONS (btMultiBodyDynamicsWorld sets it; assigning
// m_solverMode instead of OR-ing into it drops it).
TEST(Soft, WorldKeepsTheTwoFrictionDirectionsThatSpinningFrictionNeeds) {
  World world;
  EXPECT_TRUE(world.bullet_world()->getSolverInfo().m_solverMode &
              SOLVER_USE_2_FRICTION_DIRECTIONS);
  const GraspTrialResult out = PinchAndShake(1.0, /*two_friction_directions=*/false);
  std::printf("without SOLVER_USE_2_FRICTION_DIRECTIONS: %s, turned %.4f rad about x_H\n",
              ToString(out.status()).c_str(), TurnAboutClosingAxis(out));
  // Without the flag the test of the sphere fails: measured, the ball drops.
  EXPECT_TRUE(out.status() != GraspStatus::kStable || TurnAboutClosingAxis(out) > kMaxTurnRad);
}

// Bullet pitfall 2: on a rigid-rigid contact (a ball on the table) the spinning friction row is
// solved only when the contact's rolling friction is > 0, so every object gets a small rolling
// resistance (PhysicsConfig::object_rolling_friction_m). A ball spun about z_W on the table stops
// within a second with it and keeps turning without it.
double SpinLeftAfterOneSecond(double rolling_friction_m) {
  PhysicsConfig physics = LoadSimConfig(SimYaml()).physics;
  physics.object_rolling_friction_m = rolling_friction_m;
  World world(physics);
  const ObjectModel ball = OffsetBall();
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = Eigen::Vector3d(0, 0, kRadiusM - kComOffsetM);
  const ObjectHandle object = world.AddObject(ball, X_WO);
  world.StepN(120);
  world.object_body(object)->setAngularVelocity(btVector3(0, 0, 10.0));  // 10 rad/s about z_W
  world.StepN(480);
  return std::abs(world.object_angular_velocity(object).z());
}

TEST(Soft, TableSpinningFrictionActsOnlyWithRollingFriction) {
  const double with =
      SpinLeftAfterOneSecond(LoadSimConfig(SimYaml()).physics.object_rolling_friction_m);
  const double without = SpinLeftAfterOneSecond(0.0);
  std::printf("spin after 1 s: %.3f rad/s with rolling friction, %.3f without\n", with, without);
  EXPECT_LT(with, 1.0);
  EXPECT_GT(without, 5.0);
}

}  // namespace
}  // namespace grasp::sim
