#include "grasp_sim/render/renderer.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/render/png_io.h"
#include "test_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

using testing::BoxPose;
using testing::kBoxHalfExtents;

const Eigen::Vector3d kGreenScreen{0.0, 1.0, 0.0};  // no lit grey/blue surface renders pure green

ColorCameraConfig AlignedColourCamera(int supersampling) {
  const DepthCameraConfig depth = testing::NoiseFreeCamera();
  ColorCameraConfig colour;
  colour.intrinsics = depth.intrinsics;
  colour.X_WC = depth.X_WC;
  colour.supersampling = supersampling;
  colour.background_rgb = kGreenScreen;
  return colour;
}

bool IsBackground(const RgbImage& image, int u, int v) {
  const std::uint8_t* p = image.at(u, v);
  return p[0] == 0 && p[1] == 255 && p[2] == 0;
}

std::filesystem::path MakeCheckerPng(const std::string& name) {
  RgbImage checker(64, 64);
  for (int v = 0; v < 64; ++v) {
    for (int u = 0; u < 64; ++u) {
      checker.Set(u, v,
                  ((u / 8 + v / 8) % 2 == 0) ? Eigen::Vector3d(1.0, 0.9, 0.1)
                                             : Eigen::Vector3d(0.1, 0.1, 0.6));
    }
  }
  const auto file = std::filesystem::path(::testing::TempDir()) / name;
  WritePng(file, checker);
  return file;
}

TEST(Renderer, SilhouetteAgreesWithTheDepthCamera) {
  RenderScene scene;
  const int box = scene.AddItem("box", MakeBoxMesh(kBoxHalfExtents, {0.5, 0.5, 0.5}), BoxPose());
  DepthCamera depth_camera(testing::NoiseFreeCamera());
  const DepthTruth truth = depth_camera.RenderTruth(scene);
  Renderer renderer;
  const RgbImage image = renderer.Render(scene, AlignedColourCamera(1));
  int silhouette = 0;
  int mismatches = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const bool seen_by_depth = truth.labels(v, u) == box + 1;
      silhouette += seen_by_depth ? 1 : 0;
      mismatches += (seen_by_depth == IsBackground(image, u, v)) ? 1 : 0;
    }
  }
  EXPECT_GT(silhouette, 5000);
  // Both passes rasterise the same triangles with the same projection; only pixel centres that
  // fall exactly on an edge may be decided differently (float vs double vertex paths).
  const double kEdgeTieFraction = 0.005;
  EXPECT_LE(mismatches, kEdgeTieFraction * silhouette) << mismatches << " of " << silhouette;
}

TEST(Renderer, TexturedMeshShowsItsTexture) {
  std::filesystem::path texture = MakeCheckerPng("render_checker.png");
  if (const auto ycb = grasp::testing::YcbDir()) {
    const auto file = *ycb / "003_cracker_box" / "texture_map.png";
    if (std::filesystem::exists(file)) texture = file;
  }
  TriangleMesh plain = MakeBoxMesh(kBoxHalfExtents, {0.7, 0.7, 0.7});
  TriangleMesh textured = plain;
  textured.texture_file = texture.string();
  RenderScene plain_scene;
  plain_scene.AddItem("box", plain, BoxPose());
  RenderScene textured_scene;
  textured_scene.AddItem("box", textured, BoxPose());
  Renderer renderer;
  const ColorCameraConfig camera = AlignedColourCamera(2);
  const RgbImage a = renderer.Render(plain_scene, camera);
  const RgbImage b = renderer.Render(textured_scene, camera);
  EXPECT_EQ(renderer.num_cached_textures(), 1);
  renderer.Render(textured_scene, camera);
  EXPECT_EQ(renderer.num_cached_textures(), 1) << "the texture must be cached by path";
  double total_difference = 0.0;
  int pixels = 0;
  for (int v = 0; v < a.height; ++v) {
    for (int u = 0; u < a.width; ++u) {
      if (IsBackground(a, u, v)) continue;
      total_difference += (a.Get(u, v) - b.Get(u, v)).cwiseAbs().sum();
      ++pixels;
    }
  }
  ASSERT_GT(pixels, 5000);
  // A grey box and a texture differ by tenths per channel; shading alone is identical in both.
  const double kMinMeanDifference = 0.1;
  EXPECT_GT(total_difference / pixels, kMinMeanDifference) << "texture " << texture;
}

TEST(Renderer, MissingTextureIsAnInputErrorNamingItemAndFile) {
  TriangleMesh mesh = MakeBoxMesh(kBoxHalfExtents);
  mesh.texture_file = "no/such/texture.png";
  RenderScene scene;
  scene.AddItem("cracker", mesh, BoxPose());
  Renderer renderer;
  GRASP_EXPECT_THROW_MESSAGE(renderer.Render(scene, AlignedColourCamera(1)), InputError,
                             "'cracker': texture: no/such/texture.png");
}

TEST(Renderer, PngReadsBackAtTheRequestedSize) {
  auto s = testing::MakeBoxScene();
  ColorCameraConfig camera = AlignedColourCamera(2);
  camera.intrinsics.width = 320;
  camera.intrinsics.height = 200;
  camera.intrinsics.cx = 159.5;
  camera.intrinsics.cy = 99.5;
  Renderer renderer;
  const RgbImage image = renderer.Render(s.scene, camera);
  const auto file = std::filesystem::path(::testing::TempDir()) / "render_size.png";
  WritePng(file, image);
  const RgbImage back = ReadPng(file);
  EXPECT_EQ(back.width, 320);
  EXPECT_EQ(back.height, 200);
  EXPECT_TRUE(back == image) << "PNG is lossless";
}

TEST(Renderer, SameSceneGivesTheSameBytes) {
  auto s = testing::MakeBoxScene();
  Renderer first;
  Renderer second;
  const ColorCameraConfig camera = AlignedColourCamera(2);
  EXPECT_TRUE(first.Render(s.scene, camera) == second.Render(s.scene, camera));
}

TEST(Renderer, RejectsBadConfig) {
  RenderScene scene;
  Renderer renderer;
  ColorCameraConfig camera = AlignedColourCamera(0);
  GRASP_EXPECT_THROW_MESSAGE(renderer.Render(scene, camera), std::invalid_argument,
                             "supersampling = 0");
  camera.supersampling = 1;
  camera.intrinsics.fx = -1.0;
  GRASP_EXPECT_THROW_MESSAGE(renderer.Render(scene, camera), std::invalid_argument,
                             "intrinsics.fx");
}

}  // namespace
}  // namespace grasp::sim
