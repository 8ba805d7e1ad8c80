#include "grasp_sim/hand/palm_face_frame.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "grasp_sim/hand/urdf_hand_loader.h"
#include "test_utilities/hand_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

const HandDescription& ProjectHand() {
  static const HandDescription hand = LoadHandDescription(grasp::testing::HandYaml());
  return hand;
}

TEST(PalmFaceFrame, MeasuresThePalmFaceAndTheOpenFingersFromTheHandFiles) {
  const PalmFaceFrame frame(ProjectHand());
  // two_finger_adaptive.urdf: a 50 mm deep palm box centred on H; fingers reaching 165 mm.
  EXPECT_DOUBLE_EQ(frame.palm_face_m(), 0.025);
  EXPECT_DOUBLE_EQ(frame.fingertip_z_m(), 0.165);
  const HandGeometry& g = frame.planner_geometry();
  EXPECT_DOUBLE_EQ(g.finger_reach_m, frame.fingertip_z_m() - frame.palm_face_m());
  EXPECT_GT(g.max_opening_m, 0.14);  // BRIEF.md: at least 140 mm open
}

TEST(PalmFaceFrame, TheDefaultPlannerModelIsTheProjectsHand) {
  // HandGeometry's defaults are this hand as measured; a new hand changes both (hand_geometry.h).
  // The defaults are written in millimetres: the measured values differ in the last bits.
  constexpr double kDecimalRoundOff_m = 1e-12;
  const nlohmann::json measured = PalmFaceFrame(ProjectHand()).planner_geometry();
  const nlohmann::json defaults = HandGeometry{};
  ASSERT_EQ(measured.size(), defaults.size());
  for (const auto& [field, value] : defaults.items()) {
    EXPECT_NEAR(measured.at(field).get<double>(), value.get<double>(), kDecimalRoundOff_m) << field;
  }
}

TEST(PalmFaceFrame, ConvertsThePlannersPoseToTheHandsOnce) {
  const PalmFaceFrame frame(ProjectHand());
  Eigen::Isometry3d X_WA = Eigen::Isometry3d::Identity();
  X_WA.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X_WA.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  const Eigen::Isometry3d X_WH = frame.HandPose(X_WA);
  constexpr double kRoundOff = 1e-15;  // one product of a rotation and a translation
  EXPECT_TRUE(X_WH.linear().isApprox(X_WA.linear(), kRoundOff));  // the same axes
  EXPECT_TRUE((X_WH * frame.X_HA()).matrix().isApprox(X_WA.matrix(), kRoundOff));
  // H lies palm_face_m behind A along the approach axis.
  EXPECT_NEAR((X_WA.translation() - X_WH.translation()).dot(X_WA.linear().col(2)),
              frame.palm_face_m(), kRoundOff);
}

TEST(PalmFaceFrame, RejectsAHandWithoutTwoPads) {
  HandDescription one_pad = ProjectHand();
  one_pad.pads.resize(1);
  GRASP_EXPECT_THROW_MESSAGE(PalmFaceFrame{one_pad}, std::invalid_argument,
                             "needs two fingertip pads");
}

}  // namespace
}  // namespace grasp::sim
