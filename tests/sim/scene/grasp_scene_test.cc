#include "grasp_sim/scene/grasp_scene.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include <gtest/gtest.h>

#include "grasp/perception/point_cloud.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "grasp_sim/objects/object_library.h"
#include "sim/scene/scene_test_objects.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

using grasp::testing::SourceDir;

using scene_tests::Assets;
using scene_tests::Box;  // no visual mesh: the views draw its collision box

// True if both distal pads (0 and 1: the fingertips, which pinch) read a taxel above `threshold`.
bool DistalPadsInContact(const TactileReading& r, double threshold) {
  return r.pads.size() >= 2 && r.pads[0].maxCoeff() > threshold && r.pads[1].maxCoeff() > threshold;
}

// Pad opening for the box: its 5 cm width plus 1 cm on each side [m].
constexpr double kBoxOpeningM = 0.07;

GraspAttempt TopDownGrasp(GraspScene& scene, const ObjectModel& model, double opening_m) {
  return scene.Grasp(TopDownGraspPose(model, scene.X_WO_true(), Assets().hand), opening_m);
}

TEST(GraspScene, ObjectStandsOnTheTableInsideThePlacementBox) {
  GraspScene scene(Assets(), Box(), 3);
  const Eigen::Isometry3d& X_WO = scene.X_WO_initial();
  // Settled: resting on its 5 x 5 cm face, centre 5 cm up. 1 mm covers Bullet's contact
  // penetration and the collision margin.
  constexpr double kRestToleranceM = 0.001;
  EXPECT_NEAR(X_WO.translation().z(), 0.05, kRestToleranceM);
  EXPECT_GT(X_WO.linear()(2, 2), std::cos(0.02));  // upright within 0.02 rad
  const PlacementConfig& p = Assets().placement;
  EXPECT_LE(std::abs(X_WO.translation().x()), p.x_range_m + kRestToleranceM);
  EXPECT_LE(std::abs(X_WO.translation().y()), p.y_range_m + kRestToleranceM);
}

TEST(GraspScene, ObserveSeesTheObjectAndTheTable) {
  GraspScene scene(Assets(), Box(), 3);
  const DepthImage image = scene.Observe();
  const PointCloud cloud = PointCloudFromDepthImage(image);
  const Eigen::Isometry3d X_OW = scene.X_WO_true().inverse();
  // A point is on the object when it lies within the box grown by kSurfaceBandM, on the table
  // when |z_W| < kSurfaceBandM: 5 mm is over 3 sigma of the depth noise at 0.7 m (1.4 mm).
  constexpr double kSurfaceBandM = 0.005;
  int on_object = 0, on_table = 0, elsewhere = 0;
  for (const Eigen::Vector3d& p_W : cloud.points_W) {
    const Eigen::Vector3d p_O = X_OW * p_W;
    if ((p_O.cwiseAbs() - Eigen::Vector3d(0.025, 0.025, 0.05)).maxCoeff() < kSurfaceBandM) {
      ++on_object;
    } else if (std::abs(p_W.z()) < kSurfaceBandM) {
      ++on_table;
    } else {
      ++elsewhere;
    }
  }
  // The box covers thousands of pixels at 0.7 m; the table fills most of the image.
  EXPECT_GT(on_object, 1000);
  EXPECT_GT(on_table, 50000);
  // Outliers: grazing and silhouette pixels, well under 1% of the cloud.
  EXPECT_LT(elsewhere, static_cast<int>(cloud.size() / 100));
}

TEST(GraspScene, TopDownGraspReadsBothPadsFacingEachOther) {
  GraspScene scene(Assets(), Box(), 5);
  const GraspAttempt attempt = TopDownGrasp(scene, Box(), kBoxOpeningM);
  ASSERT_EQ(attempt.closing.status, ClosingStatus::kTouching) << ToString(attempt.closing.status);
  const TactileReading& r = attempt.reading;
  const TactileLayout layout = Assets().tactile_layout();
  ASSERT_EQ(r.pads.size(), 4u);  // distal pads 0, 1 and proximal pads 2, 3
  EXPECT_EQ(r.layout(layout.pitch_m), layout);
  EXPECT_EQ(r.proprioception.size(), layout.num_proprioception);
  // Contact on both distal pads: a flat face presses a patch of many taxels. The proximal pads
  // stand 3 mm behind the distal ones and do not touch a box in a pinch.
  constexpr double kContactTaxel = 0.01;  // above the noise floor (deadband 10 of 4095 counts)
  EXPECT_TRUE(DistalPadsInContact(r, kContactTaxel));
  EXPECT_GT(r.PadSum(0), 1.0);
  EXPECT_GT(r.PadSum(1), 1.0);
  EXPECT_EQ(r.PadSum(2) + r.PadSum(3), 0.0);
  // Pad poses from forward kinematics: the normals face each other (closed on a box the distal
  // phalanges stay within a few degrees of parallel) and the opening is the box's width.
  ASSERT_EQ(r.X_HP.size(), 4u);
  const Eigen::Vector3d n0 = r.X_HP[0].linear().col(2), n1 = r.X_HP[1].linear().col(2);
  EXPECT_LT(n0.dot(n1), -std::cos(0.1));
  EXPECT_GT((r.X_HP[1].translation() - r.X_HP[0].translation()).dot(n0), 0.0);
  constexpr double kOpeningToleranceM = 0.004;  // layer compression + margins of the colliders
  EXPECT_NEAR(r.proprioception[r.proprioception.size() - 1], 0.05, kOpeningToleranceM);
}

TEST(GraspScene, LiftOfACentredTopDownGraspIsStable) {
  GraspScene scene(Assets(), Box(), 5);
  ASSERT_EQ(TopDownGrasp(scene, Box(), kBoxOpeningM).closing.status, ClosingStatus::kTouching);
  const LiftResult lift = scene.Lift();
  EXPECT_EQ(ToString(lift.status), "stable");
  // The object went up with the hand: 15 cm, less the 2 cm slip the success rule allows.
  EXPECT_GT(scene.X_WO_true().translation().z() - scene.X_WO_initial().translation().z(),
            Assets().sim.executor.lift_height_m - Assets().sim.executor.success_max_displacement_m);
}

TEST(GraspScene, ExecuteActionMovesTheHandByTheOffset) {
  GraspScene scene(Assets(), Box(), 5);
  ASSERT_EQ(TopDownGrasp(scene, Box(), kBoxOpeningM).closing.status, ClosingStatus::kTouching);
  const Eigen::Isometry3d X_WH_before = scene.X_WH();
  const Eigen::Vector3d p_H(0.0, 0.008, -0.011);  // 8 mm along y_H, 11 mm back along z_H
  const GraspAttempt action = scene.ExecuteAction(p_H);
  EXPECT_EQ(action.closing.status, ClosingStatus::kTouching);
  const Eigen::Vector3d moved_H = X_WH_before.inverse() * scene.X_WH().translation();
  // The palm follows its force-limited motion constraint; contact forces on the closed fingers
  // leave it within about a millimetre of the target.
  constexpr double kHandTrackingM = 0.0015;
  EXPECT_LT((moved_H - p_H).norm(), kHandTrackingM) << moved_H.transpose();
  EXPECT_TRUE(DistalPadsInContact(action.reading, 0.01));
}

TEST(GraspScene, SameSeedGivesIdenticalReadingsAndOutcomes) {
  GraspScene a(Assets(), Box(), 11), b(Assets(), Box(), 11);
  EXPECT_TRUE(a.X_WO_initial().matrix() == b.X_WO_initial().matrix());
  EXPECT_TRUE(a.Observe().depth_m == b.Observe().depth_m);
  const GraspAttempt ga = TopDownGrasp(a, Box(), kBoxOpeningM);
  const GraspAttempt gb = TopDownGrasp(b, Box(), kBoxOpeningM);
  EXPECT_TRUE(ga.X_WH_commanded.matrix() == gb.X_WH_commanded.matrix());
  ASSERT_EQ(ga.reading.pads.size(), gb.reading.pads.size());
  for (std::size_t k = 0; k < ga.reading.pads.size(); ++k) {
    EXPECT_TRUE(ga.reading.pads[k] == gb.reading.pads[k]);
    EXPECT_TRUE(ga.reading.X_HP[k].matrix() == gb.reading.X_HP[k].matrix());
  }
  EXPECT_TRUE(ga.reading.proprioception == gb.reading.proprioception);
  const LiftResult la = a.Lift(), lb = b.Lift();
  EXPECT_EQ(la.status, lb.status);
  EXPECT_EQ(la.displacement_m, lb.displacement_m);
  EXPECT_TRUE(la.X_HO_final.matrix() == lb.X_HO_final.matrix());
}

TEST(GraspScene, DifferentSeedsGiveDifferentPlacementsAndCalibrationErrors) {
  GraspScene a(Assets(), Box(), 11), b(Assets(), Box(), 12);
  EXPECT_FALSE(a.X_WO_initial().matrix() == b.X_WO_initial().matrix());
  const Eigen::Isometry3d X_WH = TopDownGraspPose(Box(), a.X_WO_true(), Assets().hand);
  const Eigen::Isometry3d commanded = a.Grasp(X_WH, kBoxOpeningM).X_WH_commanded;
  // The calibration error is there and of the configured size (4 mm per axis: under 5 sigma).
  const double error_m = (commanded.translation() - X_WH.translation()).norm();
  EXPECT_GT(error_m, 0.0);
  EXPECT_LT(error_m, 5.0 * std::sqrt(3.0) * Assets().calibration.translation_stddev_m);
}

TEST(GraspScene, ColourRenderShowsTheObject) {
  GraspScene scene(Assets(), Box(), 3);
  const RgbImage image = scene.RenderColour();
  const ColorCameraConfig& camera = Assets().camera.colour;
  ASSERT_EQ(image.width, camera.intrinsics.width);
  ASSERT_EQ(image.height, camera.intrinsics.height);
  auto pixel_at = [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector3d p_C = camera.X_WC.inverse() * p_W;
    const int u = static_cast<int>(
        std::lround(camera.intrinsics.fx * p_C.x() / p_C.z() + camera.intrinsics.cx));
    const int v = static_cast<int>(
        std::lround(camera.intrinsics.fy * p_C.y() / p_C.z() + camera.intrinsics.cy));
    return image.Get(u, v);
  };
  // The box is untextured grey (r = g = b), the table brown (r well above b).
  constexpr double kGreyTolerance = 0.03;  // 8-bit rounding and supersampling
  const Eigen::Vector3d object = pixel_at(scene.X_WO_true().translation());
  EXPECT_NEAR(object.x(), object.z(), kGreyTolerance) << object.transpose();
  EXPECT_LT(object.x(), 0.9) << "background colour where the object should be";
  const Eigen::Vector3d table =
      pixel_at(scene.X_WO_true().translation() + Eigen::Vector3d(0, 0.12, -0.05));
  EXPECT_GT(table.x() - table.z(), 0.1) << table.transpose();
}

TEST(GraspScene, ActionBeforeGraspIsRejected) {
  GraspScene scene(Assets(), Box(), 3);
  EXPECT_THROW(scene.ExecuteAction(Eigen::Vector3d(0, 0.008, 0)), std::invalid_argument);
  EXPECT_THROW(scene.Lift(), std::invalid_argument);
  // A reading of the parked hand touches nothing.
  const TactileReading r = scene.Read();
  EXPECT_EQ(r.PadSum(0) + r.PadSum(1), 0.0);
}

// The assets with a noise-free depth camera: two views of the same scene are then equal.
const SceneAssets& NoiselessAssets() {
  static const SceneAssets assets = [] {
    SceneAssets a = Assets();
    a.camera.depth.noise.enabled = false;
    return a;
  }();
  return assets;
}

// The largest difference between two depth images of the same size [m] (a pixel measured in one,
// 0 in the other, is an infinite difference).
double MaxDepthDifferenceM(const DepthImage& a, const DepthImage& b) {
  EXPECT_EQ(a.depth_m.rows(), b.depth_m.rows());
  EXPECT_EQ(a.depth_m.cols(), b.depth_m.cols());
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.depth_m.size(); ++i) {
    const double da = a.depth_m.data()[i], db = b.depth_m.data()[i];
    const bool valid_a = da > 0.0, valid_b = db > 0.0;
    if (valid_a != valid_b) return std::numeric_limits<double>::infinity();
    if (valid_a) worst = std::max(worst, std::abs(da - db));
  }
  return worst;
}

TEST(GraspScene, RetractParksTheHandAndTheViewShowsTheObjectAlone) {
  // A grasp 15 cm beside the box closes on air: the box does not move. After the retract the
  // view is the view of a scene that was never grasped in (noise-free camera), so no pixel of
  // the hand, nor of anything it did, is in it.
  GraspScene grasped(NoiselessAssets(), Box(), 5), untouched(NoiselessAssets(), Box(), 5);
  Eigen::Isometry3d X_WH = TopDownGraspPose(Box(), grasped.X_WO_true(), Assets().hand);
  X_WH.translation().x() += 0.15;
  ASSERT_EQ(grasped.Grasp(X_WH, kBoxOpeningM).closing.status, ClosingStatus::kNoContact);
  ASSERT_EQ(grasped.Retract(), SimStatus::kOk);
  // Parked as at construction: 1.2 m above the table, out of both cameras' views.
  EXPECT_GT(grasped.X_WH().translation().z(), 1.0);
  // Settling again moves a box at rest by less than Bullet's contact jitter.
  constexpr double kRestJitterM = 1e-4;
  EXPECT_LT((grasped.X_WO_true().translation() - untouched.X_WO_true().translation()).norm(),
            kRestJitterM);
  EXPECT_LT(MaxDepthDifferenceM(grasped.Observe(), untouched.Observe()), kRestJitterM);
  // The hand is gone: nothing to lift or move until the next grasp.
  EXPECT_THROW(grasped.Lift(), std::invalid_argument);
  EXPECT_THROW(grasped.ExecuteAction(Eigen::Vector3d(0, 0.008, 0)), std::invalid_argument);
  EXPECT_THROW((void)grasped.Retract(), std::invalid_argument);
}

TEST(GraspScene, AGraspAfterRetractDrawsANewCalibrationErrorAndHolds) {
  GraspScene scene(Assets(), Box(), 5);
  const Eigen::Isometry3d X_WH = TopDownGraspPose(Box(), scene.X_WO_true(), Assets().hand);
  const GraspAttempt first = scene.Grasp(X_WH, kBoxOpeningM);
  ASSERT_EQ(first.closing.status, ClosingStatus::kTouching);
  ASSERT_EQ(scene.Retract(), SimStatus::kOk);
  // The box was let go and settled: it stands on the table again (see
  // ObjectStandsOnTheTableInsideThePlacementBox for the tolerance), and the view sees it there.
  constexpr double kRestToleranceM = 0.001;
  EXPECT_NEAR(scene.X_WO_true().translation().z(), 0.05, kRestToleranceM);
  const PointCloud cloud = PointCloudFromDepthImage(scene.Observe());
  const Eigen::Isometry3d X_OW = scene.X_WO_true().inverse();
  constexpr double kSurfaceBandM = 0.005;  // as in ObserveSeesTheObjectAndTheTable
  int on_object = 0;
  for (const Eigen::Vector3d& p_W : cloud.points_W) {
    const Eigen::Vector3d p_O = X_OW * p_W;
    on_object += (p_O.cwiseAbs() - Eigen::Vector3d(0.025, 0.025, 0.05)).maxCoeff() < kSurfaceBandM;
  }
  EXPECT_GT(on_object, 1000);
  // The same planned pose again: a new placement of the hand, a new draw of its error.
  const GraspAttempt second = scene.Grasp(X_WH, kBoxOpeningM);
  EXPECT_FALSE(second.X_WH_commanded.matrix() == first.X_WH_commanded.matrix());
  ASSERT_EQ(second.closing.status, ClosingStatus::kTouching);
  EXPECT_TRUE(DistalPadsInContact(second.reading, 0.01));
  EXPECT_EQ(ToString(scene.Lift().status), "stable");
}

TEST(GraspScene, YcbObjectsStandUprightAndACrackerBoxIsGraspedOnBothPads) {
  const auto ycb = grasp::testing::YcbDir();
  if (!ycb) GTEST_SKIP() << "GRASP_YCB_DIR is not set";
  const ObjectLibrary library(*ycb, SourceDir() / "assets/objects");
  // Loaded in the scan frame (z up) and only yawed: upright after settling, within 3 degrees.
  const double kUprightCos = std::cos(0.05);
  const ObjectModel can = library.Load("005_tomato_soup_can");
  EXPECT_GT(GraspScene(Assets(), can, 2).X_WO_initial().linear()(2, 2), kUprightCos);
  const ObjectModel box = library.Load("003_cracker_box");
  GraspScene scene(Assets(), box, 2);
  EXPECT_GT(scene.X_WO_initial().linear()(2, 2), kUprightCos);
  // The scripted top-down grasp closes across the box's 6 cm depth, opened to 10 cm.
  const GraspAttempt attempt = TopDownGrasp(scene, box, 0.1);
  ASSERT_EQ(attempt.closing.status, ClosingStatus::kTouching);
  EXPECT_TRUE(DistalPadsInContact(attempt.reading, 0.01));
}

// 022_windex_bottle's scan frame does not stand: it topples after the drop. The scene waits until
// it is at rest, so the camera sees it where it stays: where it is after a long fixed wait. The
// old fixed 0.5 s wait imaged it while it was still falling.
TEST(GraspScene, ATopplingObjectIsObservedAfterItCameToRest) {
  const auto ycb = grasp::testing::YcbDir();
  if (!ycb) GTEST_SKIP() << "GRASP_YCB_DIR is not set";
  const ObjectModel bottle =
      ObjectLibrary(*ycb, SourceDir() / "assets/objects").Load("022_windex_bottle");
  auto settled_pose = [&](double min_s, double max_s) {
    SceneAssets assets = Assets();
    assets.placement.settle_time_s = min_s;
    assets.placement.max_settle_time_s = max_s;
    return GraspScene(assets, bottle, 0).X_WO_initial();
  };
  const PlacementConfig& p = Assets().placement;
  const Eigen::Isometry3d X_WO = GraspScene(Assets(), bottle, 0).X_WO_initial();
  const Eigen::Isometry3d X_WO_fixed_wait = settled_pose(p.settle_time_s, p.settle_time_s);
  const Eigen::Isometry3d X_WO_later = settled_pose(4.0, 4.0);
  auto distance_m = [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return (a.translation() - b.translation()).norm();
  };
  auto angle_rad = [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  };
  std::cout << "022_windex_bottle, seed 0: from where it lies after 4 s, the pose after a fixed "
            << p.settle_time_s << " s wait is " << 1000.0 * distance_m(X_WO_fixed_wait, X_WO_later)
            << " mm and " << angle_rad(X_WO_fixed_wait, X_WO_later)
            << " rad away, the settled pose " << 1000.0 * distance_m(X_WO, X_WO_later) << " mm and "
            << angle_rad(X_WO, X_WO_later) << " rad\n";
  EXPECT_LT(X_WO_later.linear()(2, 2), std::cos(1.0));       // it did topple: lying, not standing
  EXPECT_GT(distance_m(X_WO_fixed_wait, X_WO_later), 0.02);  // and was still falling at 0.5 s
  // At rest means at rest: measured 4e-10 mm and 9e-12 rad; 0.1 mm and 1 mrad leave room only
  // for a last creep after the window.
  EXPECT_LT(distance_m(X_WO, X_WO_later), 1e-4);
  EXPECT_LT(angle_rad(X_WO, X_WO_later), 1e-3);
}

}  // namespace
}  // namespace grasp::sim
