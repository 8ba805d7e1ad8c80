#include "grasp/perception/plane_segmentation.h"

#include <cmath>

#include "grasp/perception/depth_free_space.h"
#include "grasp/perception/scene_perception.h"
#include "test_utilities/synthetic_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using testing::RenderDepth;
using testing::SceneBox;
using testing::SceneCylinder;
using testing::StandardCamera;
using testing::SyntheticScene;

constexpr double kNoise = 0.001;  // depth noise std. dev. [m], a good structured-light sensor

SyntheticScene OneCylinder() {
  SyntheticScene scene;
  scene.cylinders.push_back(SceneCylinder{{0.02, -0.01}, 0.035, 0.15});
  return scene;
}

PerceivedScene Perceive(const SyntheticScene& scene, std::uint64_t seed) {
  Rng noise(seed);
  const DepthImage image =
      RenderDepth(scene, StandardCamera(0.3), testing::TestIntrinsics(), kNoise, &noise);
  Rng rng(seed + 1);
  return PerceiveScene(image, PerceptionSettings{}, rng);
}

TEST(SegmentSupportPlane, RemovesTheTableAndKeepsTheObject) {
  const PerceivedScene scene = Perceive(OneCylinder(), 11);
  ASSERT_TRUE(scene.table.has_value());
  // The refit on ~10^4 inliers with 1 mm noise pins the plane far better than 2 mm / 0.01 rad.
  EXPECT_GT(scene.table->normal_W.z(), std::cos(0.01));
  EXPECT_NEAR(scene.table->offset_m, 0.0, 0.002);
  ASSERT_GT(scene.objects_W.size(), 200u);
  for (const auto& p : scene.objects_W.points_W) {
    EXPECT_GT(p.z(), 0.005);  // nothing of the table left (min_height 8 mm, noise 1 mm)
    // Every kept point is on the cylinder: within radius + 3 noise sigmas + a voxel.
    EXPECT_LT((p.head<2>() - Eigen::Vector2d(0.02, -0.01)).norm(), 0.035 + 0.003 + 0.004);
  }
}

TEST(SegmentSupportPlane, EmptyTableLeavesNoObjectPoints) {
  const PerceivedScene scene = Perceive(SyntheticScene{}, 12);
  ASSERT_TRUE(scene.table.has_value());
  EXPECT_EQ(scene.objects_W.size(), 0u);
}

TEST(SegmentSupportPlane, BigBoxTopIsNotTakenForTheTable) {
  SyntheticScene s;
  s.boxes.push_back(SceneBox{{0.0, 0.0}, 0.3, {0.25, 0.25, 0.06}});
  const PerceivedScene scene = Perceive(s, 13);
  ASSERT_TRUE(scene.table.has_value());
  EXPECT_NEAR(scene.table->offset_m, 0.0, 0.002);
}

TEST(SegmentSupportPlane, SameSeedSameResult) {
  const PerceivedScene a = Perceive(OneCylinder(), 14);
  const PerceivedScene b = Perceive(OneCylinder(), 14);
  ASSERT_EQ(a.objects_W.size(), b.objects_W.size());
  EXPECT_EQ(a.table->offset_m, b.table->offset_m);
  for (std::size_t i = 0; i < a.objects_W.size(); ++i) {
    EXPECT_EQ(a.objects_W.points_W[i], b.objects_W.points_W[i]);
  }
}

TEST(DepthFreeSpace, SeesEmptySpaceOnlyInFrontOfMeasuredSurfaces) {
  const SyntheticScene s = OneCylinder();
  const DepthImage image = RenderDepth(s, StandardCamera(0.3), testing::TestIntrinsics());
  const DepthFreeSpace free_space(image);
  const Eigen::Vector3d eye = image.X_WC.translation();
  // Above the empty table, between camera and table: empty.
  EXPECT_TRUE(free_space.IsSeenEmpty({0.2, -0.2, 0.1}));
  // Below the table surface: not seen.
  EXPECT_FALSE(free_space.IsSeenEmpty({0.2, -0.2, -0.05}));
  // Inside the cylinder: occupied.
  EXPECT_FALSE(free_space.IsSeenEmpty({0.02, -0.01, 0.07}));
  // Behind the cylinder as seen from the camera: hidden, so unknown rather than empty.
  const Eigen::Vector3d axis(0.02, -0.01, 0.1);
  EXPECT_FALSE(free_space.IsSeenEmpty(axis + 0.06 * (axis - eye).normalized()));
  // Outside the field of view or behind the camera: unknown.
  EXPECT_FALSE(free_space.IsSeenEmpty(eye - (axis - eye)));
}

}  // namespace
}  // namespace grasp
