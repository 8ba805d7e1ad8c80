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

// Brute force: the nearest point within the radius, ties to the lowest index, or -1.
int BruteNearest(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p,
                 double radius, double* distance) {
  int best = -1;
  double best_d2 = radius * radius;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const double d2 = (points[static_cast<std::size_t>(i)] - p).squaredNorm();
    if (d2 < best_d2 || (best < 0 && d2 == best_d2)) {
      best = i;
      best_d2 = d2;
    }
  }
  *distance = best >= 0 ? std::sqrt(best_d2) : radius;
  return best;
}

TEST(PointGrid, NearestAgreesWithBruteForce) {
  Rng rng(7);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 500; ++i) points.emplace_back(rng.Uniform(), rng.Uniform(), rng.Uniform());
  // Duplicates (exact ties) and points on cell planes.
  for (int i = 0; i < 20; ++i) points.push_back(points[static_cast<std::size_t>(3 * i)]);
  for (int i = 0; i < 20; ++i) points.emplace_back(0.25, 0.05 * i, 0.5);
  // Cells finer than, about, and coarser than the radius; queries inside and outside the box.
  for (const double cell : {0.01, 0.04, 0.12, 0.5}) {
    const PointGrid grid(points, cell);
    for (int q = 0; q < 300; ++q) {
      const Eigen::Vector3d p(rng.Uniform(-0.3, 1.3), rng.Uniform(-0.3, 1.3),
                              rng.Uniform(-0.3, 1.3));
      const Eigen::Vector3d on_a_point = points[static_cast<std::size_t>(q % 540)];
      for (const Eigen::Vector3d& query : {p, on_a_point}) {
        for (const double radius : {0.0, 0.03, 0.12, 2.0}) {
          double brute_distance = 0.0;
          const int brute = BruteNearest(points, query, radius, &brute_distance);
          double distance = -1.0;
          EXPECT_EQ(grid.Nearest(query, radius, &distance), brute)
              << "cell " << cell << " radius " << radius;
          EXPECT_EQ(distance, brute_distance);
          int count = 0;
          for (const auto& x : points) count += (x - query).squaredNorm() <= radius * radius;
          EXPECT_EQ(grid.CountWithin(query, radius), count);
          EXPECT_EQ(grid.AnyWithin(query, radius), count > 0);
        }
      }
    }
  }
}

}  // namespace
}  // namespace grasp
