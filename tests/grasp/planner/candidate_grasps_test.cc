#include "grasp/planner/candidate_grasps.h"

#include <cmath>

#include "grasp/common/error.h"

#include "test_utilities/planner_training.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using testing::PerceiveSynthetic;
using testing::SceneBox;
using testing::SceneCylinder;
using testing::StandardCamera;
using testing::SyntheticScene;

SyntheticScene TestCylinder() {
  SyntheticScene s;
  s.cylinders.push_back(SceneCylinder{{0.03, -0.02}, 0.032, 0.14});
  return s;
}

TEST(CandidateGraspGenerator, CandidatesAreFeasibleAndDeterministic) {
  const PerceivedScene scene = PerceiveSynthetic(TestCylinder(), StandardCamera(0.8), 21);
  const CandidateGraspGenerator generator{testing::CompactTestHand()};
  Rng rng1(4);
  Rng rng2(4);
  const auto a = generator.Generate(scene.objects_W, scene.camera_position_W(), scene.table, rng1);
  const auto b = generator.Generate(scene.objects_W, scene.camera_position_W(), scene.table, rng2);
  ASSERT_GT(a.size(), 20u);
  ASSERT_EQ(a.size(), b.size());
  constexpr double kRotationTolerance = 1e-9;  // HandRotation builds an orthonormal frame
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].X_WA.matrix(), b[i].X_WA.matrix());
    const Eigen::Matrix3d R = a[i].X_WA.linear();
    GRASP_EXPECT_MATRIX_NEAR(R.transpose() * R, Eigen::Matrix3d::Identity(), kRotationTolerance);
    EXPECT_NEAR(R.determinant(), 1.0, kRotationTolerance);
    EXPECT_LE(a[i].opening_m, generator.hand().max_opening_m);
    EXPECT_EQ(generator.CountCollisions(scene.objects_W, a[i].X_WA, a[i].opening_m), 0);
    EXPECT_GE(generator.MinHeightAboveTable(a[i].X_WA, a[i].opening_m, *scene.table),
              generator.settings().table_clearance_m - 1e-9);
    EXPECT_GE(a[i].num_points_between, generator.settings().min_points_between);
  }
}

TEST(CandidateGraspGenerator, PartWiderThanTheHandIsRejected) {
  // A 20 x 20 cm box top: no closing axis spans it within the 14 cm opening.
  SyntheticScene s;
  s.boxes.push_back(SceneBox{{0.0, 0.0}, 0.0, {0.2, 0.2, 0.08}});
  const PerceivedScene scene = PerceiveSynthetic(s, StandardCamera(0.0), 22);
  const CandidateGraspGenerator generator{testing::CompactTestHand()};
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0)}) {
    EXPECT_FALSE(generator
                     .Place(scene.objects_W, {0, 0, 0.08},
                            HandRotation(-Eigen::Vector3d::UnitZ(), x), scene.table)
                     .has_value());
  }
}

TEST(CandidateGraspGenerator, TopGraspOnACylinderFitsItsDiameter) {
  const PerceivedScene scene = PerceiveSynthetic(TestCylinder(), StandardCamera(0.8), 23);
  const CandidateGraspGenerator generator{testing::CompactTestHand()};
  const auto grasp = generator.Place(
      scene.objects_W, {0.03, -0.02, 0.14},
      HandRotation(-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()), scene.table);
  ASSERT_TRUE(grasp.has_value());
  // Opening = seen width + 2 x 10 mm margin; the seen width of the 64 mm top is within a voxel
  // (4 mm) plus noise of the diameter, and the palm stops 10 mm above the 14 cm top.
  constexpr double kVoxelAndNoise = 0.006;
  EXPECT_NEAR(grasp->opening_m, 0.064 + 0.02, kVoxelAndNoise);
  EXPECT_NEAR(grasp->X_WA.translation().z(), 0.14 + 0.01, kVoxelAndNoise);
  EXPECT_LT((grasp->X_WA.translation().head<2>() - Eigen::Vector2d(0.03, -0.02)).norm(),
            kVoxelAndNoise);
}

TEST(CandidateGraspGenerator, TopGraspSeededOnTheRimIsCentredOnTheAxis) {
  // Seeded 28 mm off the axis along y_A (4 mm inside the rim): the closing line still passes
  // the axis, so the pads meet the cylinder square rather than on a chord near its edge.
  const PerceivedScene scene = PerceiveSynthetic(TestCylinder(), StandardCamera(0.8), 24);
  const CandidateGraspGenerator generator{testing::CompactTestHand()};
  const auto grasp = generator.Place(
      scene.objects_W, {0.03, -0.02 + 0.028, 0.14},
      HandRotation(-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()), scene.table);
  ASSERT_TRUE(grasp.has_value());
  constexpr double kVoxelAndNoise = 0.006;
  EXPECT_LT(testing::ClosingLineToAxis(grasp->X_WA, generator.hand(), {0.03, -0.02}),
            kVoxelAndNoise);
}

TEST(CandidateGraspGenerator, SideGraspAimsThePadsAtThePartsMiddle) {
  // The project's hand (HandGeometry's defaults), whose pads sit 110 mm from the palm face: from
  // the camera's side the pads' centre reaches the cylinder's axis (half its width behind the
  // seen surface) while the palm stays clear of the part.
  const HandGeometry hand;
  const PerceivedScene scene = PerceiveSynthetic(TestCylinder(), StandardCamera(0.0), 25);
  const CandidateGraspGenerator generator{hand};
  const auto grasp = generator.Place(
      scene.objects_W, {0.03 + 0.032, -0.02, 0.07},
      HandRotation(-Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()), scene.table);
  ASSERT_TRUE(grasp.has_value());
  const Eigen::Vector3d pads_W = grasp->X_WA * Eigen::Vector3d(0, 0, hand.pad_center_z_m);
  constexpr double kVoxelAndNoise = 0.008;
  EXPECT_NEAR(pads_W.x(), 0.03, kVoxelAndNoise);
  EXPECT_NEAR(pads_W.y(), -0.02, kVoxelAndNoise);
  EXPECT_GE(grasp->X_WA.translation().x(), 0.03 + 0.032 + hand.palm_clearance_m - kVoxelAndNoise);
}

TEST(CandidateGraspGenerator, PinchOfALowPartGoesDownToTheTableWithTheWristFreeToFollow) {
  // A 20 mm high bar, 40 mm across, under the project's hand (HandGeometry's defaults: pads
  // 116 mm below the palm face): the pads cannot reach its middle without the fingertips going
  // below the table, so the hand backs off until they clear it by table_clearance_m, and the
  // wrist may follow the fingertips' rise by the room above the bar less the palm clearance.
  SyntheticScene s;
  s.boxes.push_back(SceneBox{{0.0, 0.0}, 0.0, {0.04, 0.15, 0.02}});
  const PerceivedScene scene = PerceiveSynthetic(s, StandardCamera(0.8), 26);
  const CandidateGraspGenerator generator{HandGeometry{}};
  const Eigen::Matrix3d R = HandRotation(-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  const auto pinch = generator.Place(scene.objects_W, {0, 0, 0.02}, R, scene.table);
  ASSERT_TRUE(pinch.has_value());
  EXPECT_EQ(pinch->type, GraspType::kPinch);
  constexpr double kCorners = 1e-5;  // the back-off lands on the clearance (plus 1 um)
  EXPECT_NEAR(generator.MinHeightAboveTable(pinch->X_WA, pinch->opening_m, *scene.table),
              generator.settings().table_clearance_m, kCorners + 2e-3);  // table plane fit
  constexpr double kVoxelAndNoise = 0.006;
  const double room = pinch->X_WA.translation().z() - 0.02;  // palm face to the bar's top
  EXPECT_NEAR(pinch->max_wrist_travel_m, room - generator.hand().palm_clearance_m, kVoxelAndNoise);
  EXPECT_GT(pinch->max_wrist_travel_m, 0.08);
  // No encompassing grasp: the palm at the bar would put the fingers through the table.
  EXPECT_FALSE(
      generator.Place(scene.objects_W, {0, 0, 0.02}, R, scene.table, GraspType::kEncompass));
}

TEST(CandidateGraspGenerator, EncompassingGraspKeepsThePalmAtThePart) {
  // The 140 mm cylinder from above: the pinch aims the pads at the part's middle (half its seen
  // depth below the top), far from the palm; the encompassing grasp puts the palm 10 mm
  // above the top, leaving the wrist no room to follow.
  const PerceivedScene scene = PerceiveSynthetic(TestCylinder(), StandardCamera(0.8), 27);
  const CandidateGraspGenerator generator{HandGeometry{}};
  const Eigen::Matrix3d R = HandRotation(-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  const Eigen::Vector3d seed(0.03, -0.02, 0.14);
  const auto pinch = generator.Place(scene.objects_W, seed, R, scene.table, GraspType::kPinch);
  const auto wrap = generator.Place(scene.objects_W, seed, R, scene.table, GraspType::kEncompass);
  ASSERT_TRUE(pinch.has_value());
  ASSERT_TRUE(wrap.has_value());
  EXPECT_EQ(wrap->type, GraspType::kEncompass);
  constexpr double kVoxelAndNoise = 0.006;
  const HandGeometry& hand = generator.hand();
  EXPECT_NEAR(wrap->X_WA.translation().z(), 0.14 + hand.palm_clearance_m, kVoxelAndNoise);
  EXPECT_NEAR(wrap->max_wrist_travel_m, 0.0, kVoxelAndNoise);
  // The pinch's palm is far above the top (how far depends on the seen depth of the side), and
  // its wrist may travel by that room less the clearance.
  EXPECT_GT(pinch->X_WA.translation().z(), wrap->X_WA.translation().z() + 0.03);
  EXPECT_NEAR(pinch->max_wrist_travel_m,
              pinch->X_WA.translation().z() - 0.14 - hand.palm_clearance_m, kVoxelAndNoise);
  // Generate offers both kinds.
  Rng rng(5);
  int pinches = 0, wraps = 0;
  for (const CandidateGrasp& c :
       generator.Generate(scene.objects_W, scene.camera_position_W(), scene.table, rng)) {
    (c.type == GraspType::kPinch ? pinches : wraps)++;
  }
  EXPECT_GT(pinches, 0);
  EXPECT_GT(wraps, 0);
}

TEST(GraspType, NamesRoundTripAndUnknownNamesAreErrors) {
  for (const GraspType t : {GraspType::kPinch, GraspType::kEncompass}) {
    EXPECT_EQ(GraspTypeFromString(ToString(t)), t);
  }
  GRASP_EXPECT_THROW_MESSAGE(GraspTypeFromString("power"), InputError, "'power'");
}

TEST(HandGeometry, FrameAndVolumes) {
  const HandGeometry hand = testing::CompactTestHand();
  const Eigen::Matrix3d R = HandRotation({0, 0, -1}, {1, 0, 0.3});
  constexpr double kExact = 1e-12;  // orthonormalisation of exact inputs
  GRASP_EXPECT_MATRIX_NEAR(R.col(1), R.col(2).cross(R.col(0)), kExact);  // y_A = z_A x x_A
  GRASP_EXPECT_MATRIX_NEAR(R.col(0), Eigen::Vector3d(1, 0, 0), kExact);
  EXPECT_THROW(HandRotation({0, 0, 1}, {0, 0, 2}), std::invalid_argument);
  EXPECT_TRUE(hand.InClosingRegion({0.03, 0.0, 0.02}, 0.08));
  EXPECT_FALSE(hand.InClosingRegion({0.05, 0.0, 0.02}, 0.08));
  EXPECT_TRUE(hand.InFingers({0.05, 0.0, 0.02}, 0.08));
  EXPECT_FALSE(hand.InFingers({0.05, 0.0, 0.06}, 0.08));  // beyond the fingertips
  EXPECT_TRUE(hand.InPalm({0.0, 0.0, -0.01}));
  HandGeometry bad = testing::CompactTestHand();
  bad.finger_reach_m = -0.01;
  GRASP_EXPECT_THROW_MESSAGE(bad.Validate(), std::invalid_argument, "finger_reach_m");
}

}  // namespace
}  // namespace grasp
