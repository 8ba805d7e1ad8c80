#include "grasp_sim/render/depth_camera.h"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "test_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

using testing::BoxPose;
using testing::kBoxHalfExtents;
using testing::MakeBoxScene;
using testing::NoiseFreeCamera;

// 24-bit depth at z = 0.7 m with near 0.1 / far 3 resolves ~3 um; geometry is stored as float
// (~1e-7 relative). 1 mm is the accuracy the planner needs, far above both.
constexpr double kGeometryTolerance_m = 1e-3;

// Distance of p_B outside (> 0) or inside (< 0) the box surface, per face axis.
Eigen::Vector3d FaceOffsets(const Eigen::Vector3d& p_B) { return p_B.cwiseAbs() - kBoxHalfExtents; }

TEST(DepthCamera, BoxDepthMatchesGeometry) {
  auto s = MakeBoxScene();
  DepthCamera camera(NoiseFreeCamera());
  const DepthTruth truth = camera.RenderTruth(s.scene);
  const DepthImage& image = truth.depth;
  const Eigen::Isometry3d X_BW = BoxPose().inverse();
  int box_pixels = 0;
  int table_pixels = 0;
  for (int v = 0; v < image.depth_m.rows(); ++v) {
    for (int u = 0; u < image.depth_m.cols(); ++u) {
      const double z = image.depth_m(v, u);
      if (z <= 0.0) continue;
      const Eigen::Vector3d p_W = image.X_WC * image.Unproject(u, v, z);
      if (truth.labels(v, u) == s.box + 1) {
        ++box_pixels;
        const double sdf = FaceOffsets(X_BW * p_W).maxCoeff();
        ASSERT_LE(std::abs(sdf), kGeometryTolerance_m) << "pixel " << u << ", " << v;
      } else if (truth.labels(v, u) == s.table + 1) {
        ++table_pixels;
        ASSERT_LE(std::abs(p_W.z()), kGeometryTolerance_m) << "pixel " << u << ", " << v;
      }
    }
  }
  // The box covers roughly 90 x 130 px at 0.7 m; the table fills much of the rest.
  EXPECT_GT(box_pixels, 5000);
  EXPECT_GT(table_pixels, 100000);
}

TEST(DepthCamera, FarSideOfTheBoxIsAbsent) {
  auto s = MakeBoxScene();
  const DepthCameraConfig config = NoiseFreeCamera();
  DepthCamera camera(config);
  const DepthTruth truth = camera.RenderTruth(s.scene);
  const Eigen::Isometry3d X_BW = BoxPose().inverse();
  const Eigen::Vector3d p_BEye = X_BW * config.X_WC.translation();
  for (int v = 0; v < truth.depth.depth_m.rows(); ++v) {
    for (int u = 0; u < truth.depth.depth_m.cols(); ++u) {
      if (truth.labels(v, u) != s.box + 1) continue;
      const double z = truth.depth.depth_m(v, u);
      const Eigen::Vector3d p_B = X_BW * (config.X_WC * truth.depth.Unproject(u, v, z));
      const Eigen::Vector3d offsets = FaceOffsets(p_B);
      // The point must lie on a face that faces the eye (s * eye_i > h_i for face s e_i).
      bool on_visible_face = false;
      for (int i = 0; i < 3; ++i) {
        const double sign = p_B[i] > 0 ? 1.0 : -1.0;
        if (std::abs(offsets[i]) <= kGeometryTolerance_m && sign * p_BEye[i] > kBoxHalfExtents[i]) {
          on_visible_face = true;
        }
      }
      ASSERT_TRUE(on_visible_face)
          << "pixel " << u << ", " << v << " sees p_B = " << p_B.transpose();
    }
  }
}

TEST(DepthCamera, BoxPixelsFallWhereItsProjectionFalls) {
  auto s = MakeBoxScene();
  const DepthCameraConfig config = NoiseFreeCamera();
  DepthCamera camera(config);
  const DepthTruth truth = camera.RenderTruth(s.scene);
  const Eigen::Isometry3d X_BC = BoxPose().inverse() * config.X_WC;
  const int w = config.intrinsics.width;
  const int h = config.intrinsics.height;
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> analytic(h, w);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d ray_C = truth.depth.Unproject(u, v, 1.0);
      const auto t = testing::RayBox(X_BC.translation(), X_BC.linear() * ray_C, kBoxHalfExtents);
      analytic(v, u) = t.has_value();
      if (t && truth.labels(v, u) == s.box + 1) {  // ray depth: t along a ray with z_C = 1
        ASSERT_NEAR(truth.depth.depth_m(v, u), *t, kGeometryTolerance_m);
      }
    }
  }
  int mismatches = 0;
  for (int v = 1; v + 1 < h; ++v) {
    for (int u = 1; u + 1 < w; ++u) {
      if (analytic(v, u) == (truth.labels(v, u) == s.box + 1)) continue;
      ++mismatches;
      // Only pixels whose centre ray grazes the silhouette may disagree (rasterisation ties).
      const bool on_boundary =
          analytic(v - 1, u) != analytic(v, u) || analytic(v + 1, u) != analytic(v, u) ||
          analytic(v, u - 1) != analytic(v, u) || analytic(v, u + 1) != analytic(v, u);
      EXPECT_TRUE(on_boundary) << "pixel " << u << ", " << v;
    }
  }
  EXPECT_LE(mismatches, 20);  // of a ~600 px long silhouette
}

}  // namespace
}  // namespace grasp::sim
