#include "grasp/perception/point_cloud.h"

#include <cmath>

#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp/perception/point_grid.h"
#include "test_utilities/synthetic_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp {
namespace {

using testing::RenderDepth;
using testing::SceneBox;
using testing::StandardCamera;
using testing::SyntheticScene;

// Depths are stored as float: relative error 6e-8 at <= 1.5 m, i.e. < 1e-7 m; 1e-5 m leaves
// room for the back-projection arithmetic and still checks geometry far below 1 mm.
constexpr double kFloatDepthTolerance = 1e-5;

SyntheticScene OneBox() {
  SyntheticScene scene;
  scene.boxes.push_back(SceneBox{{0.0, 0.0}, 0.0, {0.06, 0.08, 0.10}});
  return scene;
}

TEST(PointCloudFromDepthImage, BoxTopAndTableMatchTheirGeometry) {
  const DepthImage image = RenderDepth(OneBox(), StandardCamera());
  const PointCloud cloud = PointCloudFromDepthImage(image);
  ASSERT_GT(cloud.size(), 10000u);
  int top = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d& p = cloud.points_W[i];
    if (std::abs(p.x()) < 0.02 && std::abs(p.y()) < 0.03 && p.z() > 0.05) {
      // Interior of the top face: exact height, normal straight up (planar neighbours only).
      EXPECT_NEAR(p.z(), 0.10, kFloatDepthTolerance);
      EXPECT_GT(cloud.normals_W[i].z(), 1.0 - 1e-6);
      ++top;
    }
    if (std::abs(p.x()) > 0.1 && std::abs(p.y()) > 0.1) {
      EXPECT_NEAR(p.z(), 0.0, kFloatDepthTolerance);  // the table
    }
  }
  EXPECT_GT(top, 100);
}

TEST(PointCloudFromDepthImage, FarSideIsAbsentAndNormalsFaceTheCamera) {
  // The camera sits at +x: the box's -x face is hidden.
  const DepthImage image = RenderDepth(OneBox(), StandardCamera());
  const PointCloud cloud = PointCloudFromDepthImage(image);
  const Eigen::Vector3d eye = image.X_WC.translation();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d& p = cloud.points_W[i];
    EXPECT_GT(cloud.normals_W[i].dot(eye - p), 0.0);
    const bool on_far_face =
        std::abs(p.x() + 0.03) < 0.002 && p.z() > 0.005 && p.z() < 0.095 && std::abs(p.y()) < 0.04;
    EXPECT_FALSE(on_far_face) << "far-side point " << p.transpose();
  }
}

TEST(PointCloudFromDepthImage, MismatchedImageIsAnInputError) {
  DepthImage image;
  image.depth_m = Eigen::MatrixXf::Zero(10, 10);
  GRASP_EXPECT_THROW_MESSAGE(PointCloudFromDepthImage(image), InputError, "depth_m is 10 x 10");
}

TEST(VoxelDownsample, AveragesPerVoxelInFirstSeenOrder) {
  PointCloud cloud;
  cloud.Append({0.001, 0.001, 0.001}, Eigen::Vector3d::UnitZ());
  cloud.Append({0.5, 0.5, 0.5}, Eigen::Vector3d::UnitX());
  cloud.Append({0.003, 0.003, 0.003}, Eigen::Vector3d::UnitZ());
  const PointCloud out = VoxelDownsample(cloud, 0.01);
  ASSERT_EQ(out.size(), 2u);
  constexpr double kRounding = 1e-15;  // mean of two doubles
  GRASP_EXPECT_MATRIX_NEAR(out.points_W[0], Eigen::Vector3d(0.002, 0.002, 0.002), kRounding);
  GRASP_EXPECT_MATRIX_NEAR(out.points_W[1], Eigen::Vector3d(0.5, 0.5, 0.5), kRounding);
  EXPECT_THROW(VoxelDownsample(cloud, 0.0), std::invalid_argument);
}

TEST(PointGrid, NearestAgreesWithBruteForce) {
  Rng rng(7);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 500; ++i) points.emplace_back(rng.Uniform(), rng.Uniform(), rng.Uniform());
  const PointGrid grid(points, 0.05);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d p(rng.Uniform(), rng.Uniform(), rng.Uniform());
    const double radius = 0.12;
    int brute = -1;
    double best = radius;
    int count = 0;
    for (int i = 0; i < 500; ++i) {
      const double d = (points[i] - p).norm();
      count += d <= radius ? 1 : 0;
      if (d <= best) {
        if (d < best || brute < 0) brute = i;
        best = d;
      }
    }
    EXPECT_EQ(grid.Nearest(p, radius), brute);
    EXPECT_EQ(grid.CountWithin(p, radius), count);
    EXPECT_EQ(grid.AnyWithin(p, radius), count > 0);
  }
}

}  // namespace
}  // namespace grasp
