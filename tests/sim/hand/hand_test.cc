#include "grasp_sim/hand/hand.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "test_utilities/hand_scene.h"
#include "world/bullet_conversions.h"

namespace grasp::sim {
namespace {

using grasp::testing::HandYaml;
using grasp::testing::TopDownPose;

constexpr double kOneDegreeRad = M_PI / 180.0;

// The project hand: two adaptive fingers, a pad on every phalanx, no <mimic>.
TEST(Hand, LoadsTheAdaptiveFingersAndTheirPads) {
  const HandDescription hand = LoadHandDescription(HandYaml());
  ASSERT_EQ(hand.links.size(), 5u);
  ASSERT_EQ(hand.joints.size(), 4u);
  EXPECT_EQ(hand.links[0].name, "palm");
  ASSERT_TRUE(hand.adaptive());
  ASSERT_EQ(hand.fingers.size(), 2u);
  EXPECT_EQ(hand.actuator.joint, -1);
  for (int f = 0; f < 2; ++f) {
    const std::string prefix = "finger_" + std::to_string(f);
    EXPECT_EQ(hand.joints[static_cast<size_t>(hand.fingers[f].proximal_joint)].name,
              prefix + "_proximal_joint");
    EXPECT_EQ(hand.joints[static_cast<size_t>(hand.fingers[f].distal_joint)].name,
              prefix + "_distal_joint");
  }
  for (const HandJoint& j : hand.joints) EXPECT_EQ(j.mimic_leader, -1) << j.name;
  // The 2F-140's spring: 0.00068 N m/deg pre-loaded 90 deg holds 0.0612 N m at parallel.
  constexpr double kParsed = 1e-12;  // decimal text to double and deg to rad
  EXPECT_NEAR(hand.mechanism.SpringTorque(0.0), 0.00068 * 90.0, kParsed);
  EXPECT_NEAR(hand.ProximalLength(0), 0.08, kParsed);
  EXPECT_NEAR(hand.actuator.lever_arm_m, 0.08, kParsed);
  EXPECT_TRUE(hand.skin.enabled);
  ASSERT_EQ(hand.pads.size(), 4u);
  const char* links[] = {"finger_0_distal", "finger_1_distal", "finger_0_proximal",
                         "finger_1_proximal"};
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(hand.links[static_cast<size_t>(hand.pads[k].link)].name, links[k]);
  }
}

// The earlier hand keeps rigid parallel fingers through <mimic> (the coupling other hands use).
TEST(Hand, LoadsMimicCouplingOfTheParallelHand) {
  const HandDescription hand = LoadHandDescription(grasp::testing::ParallelHandYaml());
  EXPECT_FALSE(hand.adaptive());
  const int p0 = hand.FindJoint("finger_0_proximal_joint");
  const int d0 = hand.FindJoint("finger_0_distal_joint");
  const int p1 = hand.FindJoint("finger_1_proximal_joint");
  const int d1 = hand.FindJoint("finger_1_distal_joint");
  ASSERT_GE(std::min({p0, d0, p1, d1}), 0);
  EXPECT_EQ(hand.actuator.joint, p0);
  EXPECT_EQ(hand.joints[static_cast<size_t>(p0)].mimic_leader, -1);
  EXPECT_EQ(hand.joints[static_cast<size_t>(p1)].mimic_leader, p0);
  EXPECT_EQ(hand.joints[static_cast<size_t>(d0)].mimic_leader, p0);
  EXPECT_EQ(hand.joints[static_cast<size_t>(d1)].mimic_leader, d0);
  EXPECT_DOUBLE_EQ(hand.joints[static_cast<size_t>(d0)].mimic_multiplier, -1.0);
  EXPECT_DOUBLE_EQ(hand.joints[static_cast<size_t>(p0)].upper_rad, 1.0);
  EXPECT_FALSE(hand.skin.enabled);
  ASSERT_EQ(hand.pads.size(), 2u);
}

TEST(Hand, OpensAtLeast140MmAndPadsFaceEachOther) {
  const HandDescription hand = LoadHandDescription(HandYaml());
  const auto X_HP =
      hand.PadPosesInHand(hand.JointPositionsForActuator(hand.actuator.open_position_rad));
  EXPECT_GE(X_HP[0].translation().x() - X_HP[1].translation().x(), 0.140);
  constexpr double kExact = 1e-12;                         // rotations built from exact pi/2 angles
  EXPECT_NEAR(X_HP[0].linear().col(2).x(), -1.0, kExact);  // pad 0 at +x looks toward -x
  EXPECT_NEAR(X_HP[1].linear().col(2).x(), 1.0, kExact);
  EXPECT_NEAR(X_HP[0].linear().col(0).z(), 1.0, kExact);  // x_P along the finger, away from palm
  // The distal phalanx carries the 47.6 x 20.4 mm sensing area.
  for (const PadMount& pad : hand.pads) {
    const Eigen::Vector3d size =
        2.0 * hand.links[static_cast<size_t>(pad.link)].boxes[0].half_extents_m;
    EXPECT_GE(size.z(), 0.0476);
    EXPECT_GE(size.y(), 0.0204);
  }
}

TEST(Hand, RejectsMalformedUrdf) {
  GRASP_EXPECT_THROW_MESSAGE(ParseHandUrdf("<robot name='x'><link", "bad.urdf"), InputError,
                             "bad.urdf: malformed URDF");
  const std::string no_limit =
      "<robot name='x'><link name='a'/><link name='b'/>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 1 "
      "0'/></joint></robot>";
  GRASP_EXPECT_THROW_MESSAGE(ParseHandUrdf(no_limit, "nolimit.urdf"), InputError, "limit");
  const std::string inertial =
      "<inertial><mass value='0.1'/><inertia ixx='1e-4' ixy='0' ixz='0' iyy='1e-4' iyz='0' "
      "izz='1e-4'/></inertial>"
      "<collision><geometry><box size='0.01 0.01 0.01'/></geometry></collision>";
  const std::string bad_mimic =
      "<robot name='x'><link name='a'>" + inertial + "</link><link name='b'>" + inertial +
      "</link>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 1 0'/>"
      "<limit lower='0' upper='1' effort='1' velocity='1'/><mimic joint='nope'/></joint></robot>";
  GRASP_EXPECT_THROW_MESSAGE(ParseHandUrdf(bad_mimic, "mimic.urdf"), InputError,
                             "mimic.urdf: joint 'j': <mimic> names unknown joint 'nope'");
}

// TinyXML steps over a multi-byte character by the length its lead byte claims, so a truncated
// sequence made it read past the buffer (fuzz_urdf's finding); such text is now refused first.
TEST(Hand, RejectsUrdfTextThatIsNotUtf8) {
  const std::string robot = "<robot name='x'><link name='a'/></robot>";
  GRASP_EXPECT_THROW_MESSAGE(ParseHandUrdf("<?xml version='1.0'?>\n<robot name='\xC2'/>", "u.urdf"),
                             InputError,
                             "u.urdf: line 2, column 14: the URDF text is not valid UTF-8");
  GRASP_EXPECT_THROW_MESSAGE(ParseHandUrdf(robot + "<!-- \xE2\x82", "cut.urdf"), InputError,
                             "cut.urdf: line 1, column 46: the URDF text is not valid UTF-8");
  GRASP_EXPECT_THROW_MESSAGE(ParseHandUrdf(robot + "\xC0\xAF", "overlong.urdf"), InputError,
                             "not valid UTF-8");
  GRASP_EXPECT_THROW_MESSAGE(ParseHandUrdf(robot + "\xED\xA0\x80", "surrogate.urdf"), InputError,
                             "not valid UTF-8");
  GRASP_EXPECT_THROW_MESSAGE(ParseHandUrdf(std::string("<robot\0name='x'/>", 18), "nul.urdf"),
                             InputError, "nul.urdf: line 1, column 7: NUL byte in the URDF text");
  // Well-formed multi-byte text (a comment with 2-, 3- and 4-byte characters) gets past the check
  // to urdfdom, which reads the robot and finds the next problem.
  GRASP_EXPECT_THROW_MESSAGE(
      ParseHandUrdf("<!-- \xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 -->" + robot, "ok.urdf"),
      InputError, "ok.urdf: link 'a': no <inertial>");
}

TEST(Hand, PadPosesFromKinematicsMatchBullet) {
  World world;
  Hand hand(world, LoadHandDescription(HandYaml()), TopDownPose({0, 0, 0.5}), 0.4);
  world.StepN(50);
  const auto X_HP = hand.PadPosesInHand();
  const Eigen::Isometry3d X_WH = hand.X_WH();
  for (size_t k = 0; k < X_HP.size(); ++k) {
    const PadMount& pad = hand.description().pads[k];
    const HandLink& link = hand.description().links[static_cast<size_t>(pad.link)];
    const Eigen::Isometry3d X_WLcm = ToEigen(hand.collider(pad.link)->getWorldTransform());
    const Eigen::Isometry3d X_WP_bullet = X_WLcm * Eigen::Translation3d(-link.p_LLcm) * pad.X_LP;
    constexpr double kFkTolerance = 1e-9;  // the same kinematics computed twice in double precision
    EXPECT_TRUE(grasp::testing::PosesNear(X_WH * X_HP[k], X_WP_bullet, kFkTolerance, kFkTolerance));
  }
}

TEST(Hand, FollowsItsPoseTargetInFreeSpace) {
  World world;
  const Eigen::Isometry3d start = TopDownPose({0, 0, 0.5});
  Hand hand(world, LoadHandDescription(HandYaml()), start, 0.0);
  Eigen::Isometry3d target = start;
  target.translation() += Eigen::Vector3d(0.05, -0.02, 0.03);
  target.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  hand.SetPoseTarget(target);
  ASSERT_EQ(world.StepN(480), SimStatus::kOk);
  constexpr double kTrackM = 1e-3, kTrackRad = 1e-3;  // the constraint's steady-state error
  EXPECT_TRUE(grasp::testing::PosesNear(hand.X_WH(), target, kTrackM, kTrackRad));
}

TEST(Hand, MimicJointsTrackWithinOneDegreeWhileClosingOnABox) {
  World world;
  const ObjectModel box = BuiltInObject("box");
  const ObjectHandle handle = world.AddObject(box, grasp::testing::RestingPose(box, 0, 0));
  Hand hand(world, LoadHandDescription(grasp::testing::ParallelHandYaml()),
            TopDownPose({0, 0, 0.175}), 0.0);
  hand.CommandClose(hand.description().actuator.closing_speed_rad_s);
  double worst = 0.0;
  for (int i = 0; i < 720; ++i) {
    ASSERT_EQ(world.Step(), SimStatus::kOk);
    worst = std::max(worst, hand.MaxMimicErrorRad());
  }
  EXPECT_LT(worst, kOneDegreeRad);
  constexpr double kPadGapTolerance = 0.006;  // pads tilt 0.2 q inward: their centres sit a few mm
                                              // outside the contact line at the tips
  EXPECT_NEAR(hand.opening_m(), 0.05, kPadGapTolerance);
  EXPECT_EQ(hand.LinksTouching(world.object_body(handle), 0.002).size(), 2u);
}

TEST(Hand, LinksPressingAreTheLinksInContactNotTheOnesNearby) {
  World world;
  const ObjectModel box = BuiltInObject("box");  // 50 x 50 x 100 mm, 0.3 kg
  const ObjectHandle handle = world.AddObject(box, grasp::testing::RestingPose(box, 0, 0));
  const btCollisionObject* body = world.object_body(handle);
  Hand hand(world, LoadHandDescription(HandYaml()), TopDownPose({0, 0, 0.175}), 0.0);
  hand.CommandClose(hand.description().actuator.closing_speed_rad_s);
  for (int i = 0; i < 720; ++i) ASSERT_EQ(world.Step(), SimStatus::kOk);
  // The pinch: both distal phalanges press on the box faces.
  const std::vector<int> distal = {hand.description().FindLink("finger_0_distal"),
                                   hand.description().FindLink("finger_1_distal")};
  std::vector<int> expected = distal;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(hand.LinksPressing(body), expected);
  // Opening: for some steps the pads are off the faces but still within 2 mm of them.
  constexpr double kNear_m = 0.002;  // the executor's contact_distance_m
  hand.CommandPosition(hand.description().actuator.open_position_rad);
  bool near_but_not_pressing = false;
  for (int i = 0; i < 120 && !near_but_not_pressing; ++i) {
    ASSERT_EQ(world.Step(), SimStatus::kOk);
    near_but_not_pressing =
        hand.LinksPressing(body).empty() && !hand.LinksTouching(body, kNear_m).empty();
  }
  EXPECT_TRUE(near_but_not_pressing);
}

}  // namespace
}  // namespace grasp::sim
