// The underactuated fingers of the project hand (docs/hand.md): a parallel pinch in free air, a
// curl around an object that blocks the proximal phalanx.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "grasp_sim/hand/hand.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "test_utilities/hand_scene.h"
#include "world/bullet_conversions.h"

namespace grasp::sim {
namespace {

using grasp::testing::HandYaml;
using grasp::testing::TopDownPose;

constexpr double kOneDegree = M_PI / 180.0;

// The curl theta = q_proximal + q_distal of finger f.
double Curl(const Hand& hand, int f) {
  return hand.description().FingerCurl(f, hand.joint_positions());
}

// A cylinder fixed in the world (mass 0), its axis along y_W, for a finger to close on.
class FixedCylinder {
 public:
  FixedCylinder(World& world, double radius_m, const Eigen::Vector3d& p_W) : world_(world) {
    shape_ = std::make_unique<btCylinderShape>(btVector3(radius_m, 0.05, radius_m));  // along y
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape_.get());
    body_ = std::make_unique<btRigidBody>(info);
    btTransform X = btTransform::getIdentity();
    X.setOrigin(ToBullet(p_W));
    body_->setWorldTransform(X);
    body_->setFriction(0.5);
    world.bullet_world()->addRigidBody(body_.get(), collision_group::kObject,
                                       collision_group::kHand);
  }
  ~FixedCylinder() { world_.bullet_world()->removeRigidBody(body_.get()); }

 private:
  World& world_;
  std::unique_ptr<btCollisionShape> shape_;
  std::unique_ptr<btRigidBody> body_;
};

TEST(Adaptive, DistalPhalanxStaysParallelClosingInFreeAir) {
  World world;
  Hand hand(world, LoadHandDescription(HandYaml()), TopDownPose({0, 0, 0.5}), 0.0);
  ASSERT_TRUE(hand.description().adaptive());
  hand.CommandClose(hand.description().actuator.closing_speed_rad_s);
  double worst = 0.0, proximal_end = 0.0;
  for (int i = 0; i < 960; ++i) {  // 2 s: the fingers reach the closing limit (1 rad at 0.6 rad/s)
    ASSERT_EQ(world.Step(), SimStatus::kOk);
    for (int f = 0; f < 2; ++f) worst = std::max(worst, std::abs(Curl(hand, f)));
    proximal_end = hand.joint_positions()[hand.description().fingers[0].proximal_joint];
  }
  std::printf("free air: worst |theta| %.3f deg, proximal at %.3f rad\n", worst / kOneDegree,
              proximal_end);
  EXPECT_LT(worst, 1.0 * kOneDegree);  // the bar
  EXPECT_GT(proximal_end, 0.9);        // the fingers did close
}

TEST(Adaptive, DistalPhalanxCurlsAroundACylinderAgainstTheProximalPhalanx) {
  World world;
  const HandDescription description = LoadHandDescription(HandYaml());
  const Eigen::Isometry3d X_WH = TopDownPose({0, 0, 0.5});
  // A 40 mm cylinder touching finger 0's open proximal phalanx (inner face at x_H = 76 mm, from
  // z_H = 25 to 105 mm) 60 mm from the palm, with 1 mm to spare.
  const double radius = 0.020;
  const Eigen::Vector3d p_HC(0.076 - radius - 0.001, 0.0, 0.025 + 0.060);
  FixedCylinder cylinder(world, radius, X_WH * p_HC);
  Hand hand(world, description, X_WH, 0.0);
  hand.CommandClose(description.actuator.closing_speed_rad_s);
  const int p0 = description.fingers[0].proximal_joint;
  double proximal_at_contact = -1.0;
  for (int i = 0; i < 1440; ++i) {  // 3 s
    ASSERT_EQ(world.Step(), SimStatus::kOk);
    if (proximal_at_contact < 0 && Curl(hand, 0) > 0.05) {
      proximal_at_contact = hand.joint_positions()[p0];
    }
  }
  const double proximal_end = hand.joint_positions()[p0];
  std::printf("cylinder: theta_0 %.3f rad, q_p0 %.3f rad (at curl onset %.3f), theta_1 %.3f\n",
              Curl(hand, 0), proximal_end, proximal_at_contact, Curl(hand, 1));
  EXPECT_GE(Curl(hand, 0), 0.3);  // the bar: at least 0.3 rad past parallel
  // The proximal phalanx stopped at the cylinder: it moved little after the curl began.
  constexpr double kStoppedRad = 0.05;
  EXPECT_LT(proximal_end - proximal_at_contact, kStoppedRad);
}

// A pinch on a box face at the distal pads: the contact sits above the equilibrium line (c L_p =
// 10 mm above the distal joint), so the stop holds the distal phalanges parallel under the grip.
TEST(Adaptive, PinchOnABoxFaceStaysParallel) {
  World world;
  const ObjectModel box = BuiltInObject("box");  // 50 x 50 x 100 mm, 0.3 kg
  const ObjectHandle handle = world.AddObject(box, grasp::testing::RestingPose(box, 0, 0));
  Hand hand(world, LoadHandDescription(HandYaml()), TopDownPose({0, 0, 0.175}), 0.0);
  hand.CommandClose(hand.description().actuator.closing_speed_rad_s);
  double worst = 0.0;
  for (int i = 0; i < 720; ++i) {
    ASSERT_EQ(world.Step(), SimStatus::kOk);
    for (int f = 0; f < 2; ++f) worst = std::max(worst, std::abs(Curl(hand, f)));
  }
  std::printf("pinch: worst |theta| %.3f deg, opening %.4f m\n", worst / kOneDegree,
              hand.opening_m());
  EXPECT_LT(worst, 1.0 * kOneDegree);
  // The skin lets the pads sink into the faces by about a millimetre each at the 40 N grip.
  constexpr double kPadGapTolerance = 0.004;
  EXPECT_NEAR(hand.opening_m(), 0.05, kPadGapTolerance);
  EXPECT_EQ(hand.LinksTouching(world.object_body(handle), 0.002).size(), 2u);
}

}  // namespace
}  // namespace grasp::sim
