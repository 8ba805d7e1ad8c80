#include "grasp_sim/render/snapshot.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "grasp_sim/render/png_io.h"
#include "grasp_sim/render/renderer.h"
#include "render/bitmap_font.h"
#include "test_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

// Images store 8-bit channels: a colour matches when each channel is within half a step.
constexpr double kByteTolerance = 0.5 / 255.0;

int CountColour(const RgbImage& image, const Eigen::Vector3d& rgb, int u0, int v0, int u1, int v1) {
  int count = 0;
  for (int v = v0; v < v1; ++v) {
    for (int u = u0; u < u1; ++u)
      count += (image.Get(u, v) - rgb).cwiseAbs().maxCoeff() <= kByteTolerance;
  }
  return count;
}

TactileReading GradientReading() {
  TactileReading reading = TactileReading::Zero(TactileLayout{});
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 14; ++c) reading.pads[0](r, c) = c / 13.0;  // ramps along the finger
  }
  reading.pads[1].setConstant(1.0);
  return reading;
}

TEST(Snapshot, HeatmapMapsTaxelsToCells) {
  EXPECT_TRUE(HotColour(0.0).isZero());
  EXPECT_TRUE(HotColour(1.0).isOnes());
  EXPECT_TRUE(HotColour(2.0).isOnes()) << "values clamp to [0, 1]";
  const RgbImage map = TactileHeatmap(GradientReading().pads[0], 8);
  EXPECT_EQ(map.width, 14 * 8 + 1);
  EXPECT_EQ(map.height, 6 * 8 + 1);
  EXPECT_TRUE(map.Get(4, 4).isZero());                   // taxel (0, 0) = 0
  EXPECT_TRUE(map.Get(13 * 8 + 4, 5 * 8 + 4).isOnes());  // taxel (5, 13) = 1
  GRASP_EXPECT_THROW_MESSAGE(TactileHeatmap(Eigen::MatrixXd(0, 0)), std::invalid_argument, "empty");
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(2, 2);
  bad(1, 1) = std::nan("");
  GRASP_EXPECT_THROW_MESSAGE(TactileHeatmap(bad), std::invalid_argument, "non-finite");
}

TEST(Snapshot, LabelsAndInsetsLandInTheirCorners) {
  const RgbImage scene(640, 480, {0.5, 0.6, 0.7});
  const TactileReading reading = GradientReading();
  const RgbImage shot =
      ComposeSnapshot(scene, {"035_power_drill", "initial grasp", 0.42}, &reading);
  ASSERT_EQ(shot.width, 640);
  ASSERT_EQ(shot.height, 480);
  const Eigen::Vector3d ink(0.05, 0.05, 0.08);
  EXPECT_GT(CountColour(shot, ink, 0, 0, 320, 80), 200) << "label text at the top-left";
  EXPECT_EQ(CountColour(shot, ink, 320, 0, 640, 240), 0);
  // Pad 1 is saturated: 84 white cells of >= 2 x 2 px in the bottom-right quarter, none elsewhere.
  EXPECT_GE(CountColour(shot, Eigen::Vector3d::Ones(), 320, 240, 640, 480), 84 * 4);
  EXPECT_EQ(CountColour(shot, Eigen::Vector3d::Ones(), 0, 0, 320, 480), 0);
  EXPECT_TRUE(shot.Get(320, 240) == scene.Get(320, 240)) << "the scene shows in the middle";
}

TEST(Snapshot, ArrowShowsInColourButNotInDepth) {
  auto s = testing::MakeBoxScene();
  const Eigen::Vector3d p_WTail = testing::BoxPose().translation() + Eigen::Vector3d(0, 0, 0.12);
  const int arrow = AddActionArrow(&s.scene, p_WTail, p_WTail + Eigen::Vector3d(0.08, 0, 0));
  DepthCamera depth(testing::NoiseFreeCamera());
  const DepthTruth truth = depth.RenderTruth(s.scene);
  EXPECT_EQ((truth.labels.array() == arrow + 1).count(), 0);
  ColorCameraConfig camera;
  camera.X_WC = testing::NoiseFreeCamera().X_WC;
  camera.supersampling = 1;
  Renderer renderer;
  RenderScene without = testing::MakeBoxScene().scene;
  const RgbImage with_arrow = renderer.Render(s.scene, camera);
  const RgbImage no_arrow = renderer.Render(without, camera);
  int changed = 0;
  for (int v = 0; v < with_arrow.height; ++v) {
    for (int u = 0; u < with_arrow.width; ++u)
      changed += with_arrow.Get(u, v) != no_arrow.Get(u, v);
  }
  EXPECT_GT(changed, 300) << "an 8 cm arrow at 0.7 m covers hundreds of pixels";
}

TEST(Snapshot, ArrowInsideAnObjectIsDrawnOnTop) {
  // An action's arrow starts inside the palm: annotations are drawn over the scene.
  auto s = testing::MakeBoxScene();
  const Eigen::Vector3d p_WTail = testing::BoxPose().translation();  // the box's centre
  AddActionArrow(&s.scene, p_WTail,
                 p_WTail + Eigen::Vector3d(0, 0, 0.8 * testing::kBoxHalfExtents.z()));
  ColorCameraConfig camera;
  camera.X_WC = testing::NoiseFreeCamera().X_WC;
  camera.supersampling = 1;
  Renderer renderer;
  const RgbImage with_arrow = renderer.Render(s.scene, camera);
  const RgbImage no_arrow = renderer.Render(testing::MakeBoxScene().scene, camera);
  int changed = 0;
  for (int v = 0; v < with_arrow.height; ++v) {
    for (int u = 0; u < with_arrow.width; ++u)
      changed += with_arrow.Get(u, v) != no_arrow.Get(u, v);
  }
  // Inside the box the arrow would be hidden (0 pixels) without the on-top pass; a 6.4 cm arrow
  // at 0.7 m covers dozens of pixels.
  EXPECT_GT(changed, 30) << "the arrow inside the box does not show";
}

TEST(Snapshot, SheetTilesPanelsLikeFigureOne) {
  auto s = testing::MakeBoxScene();
  ColorCameraConfig camera;
  camera.intrinsics = {320, 240, 300.0, 300.0, 159.5, 119.5, 0.05, 5.0};
  camera.X_WC = LookAt(OrbitEye({0, 0, 0.08}, 0.6, 0.5, 0.6), {0, 0, 0.08});
  camera.supersampling = 2;
  Renderer renderer;
  std::vector<RgbImage> panels;
  const TactileReading reading = GradientReading();
  const Eigen::Vector3d p_WTail = testing::BoxPose().translation() + Eigen::Vector3d(0, 0, 0.12);
  panels.push_back(
      ComposeSnapshot(renderer.Render(s.scene, camera), {"box", "initial grasp", 0.31}, &reading));
  AddActionArrow(&s.scene, p_WTail, p_WTail + Eigen::Vector3d(0, 0.06, 0));
  panels.push_back(ComposeSnapshot(renderer.Render(s.scene, camera),
                                   {"box", "correction 1: +y 8 mm", 0.47}, &reading));
  panels.push_back(
      ComposeSnapshot(renderer.Render(s.scene, camera), {"box", "final: stable", 0.71}, &reading));
  const RgbImage sheet = ComposeSheet(panels, 2, 8);
  EXPECT_EQ(sheet.width, 2 * 320 + 3 * 8);
  EXPECT_EQ(sheet.height, 2 * 240 + 3 * 8);
  EXPECT_TRUE(sheet.Get(8 + 320 + 8 + 100, 8 + 240 + 8 + 100).isOnes()) << "the empty 4th slot";
  const auto file = std::filesystem::path(::testing::TempDir()) / "snapshot_sheet.png";
  WritePng(file, sheet);
  EXPECT_EQ(ReadPng(file).width, sheet.width);
  GRASP_EXPECT_THROW_MESSAGE(ComposeSheet({}, 2), std::invalid_argument, "no panels");
}

}  // namespace
}  // namespace grasp::sim
