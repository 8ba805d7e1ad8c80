// JPEG textures (issue 31): read through libjpeg-turbo, told from PNG by their first bytes,
// damaged files refused. Every image here is written by the test.

#include "grasp_sim/render/texture_io.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp_sim/render/png_io.h"
#include "grasp_sim/render/primitive_meshes.h"
#include "grasp_sim/render/renderer.h"
#include "test_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace texture_io_test {

namespace fs = std::filesystem;

fs::path TempFile(const std::string& name) { return fs::path(::testing::TempDir()) / name; }

// A smooth gradient (JPEG keeps it within a few levels).
RgbImage Gradient(int width, int height) {
  RgbImage image(width, height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      image.Set(u, v, Eigen::Vector3d(0.2 + 0.6 * u / width, 0.3 + 0.4 * v / height, 0.5));
    }
  }
  return image;
}

// The largest difference of one channel between two images of the same size, in levels.
int MaxLevelDifference(const RgbImage& a, const RgbImage& b) {
  int worst = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) {
    worst = std::max(worst, std::abs(static_cast<int>(a.data[i]) - static_cast<int>(b.data[i])));
  }
  return worst;
}

TEST(TextureIo, JpegRoundTripKeepsSizeAndColour) {
  const RgbImage image = Gradient(24, 16);
  WriteJpeg(TempFile("gradient.jpg"), image, 95);
  const TextureInfo info = CheckTexture(TempFile("gradient.jpg"));
  EXPECT_EQ(info.format, TextureFormat::kJpeg);
  EXPECT_EQ(info.width, 24);
  EXPECT_EQ(info.height, 16);
  const RgbImage back = ReadTexture(TempFile("gradient.jpg"));
  ASSERT_EQ(back.width, 24);
  ASSERT_EQ(back.height, 16);
  EXPECT_LE(MaxLevelDifference(back, image), 8);  // lossy, but close on a smooth image
  EXPECT_TRUE(ReadJpeg(TempFile("gradient.jpg")) == back);
}

TEST(TextureIo, FormatComesFromTheBytesNotTheName) {
  const RgbImage image = Gradient(8, 8);
  WritePng(TempFile("really_png.jpg"), image);
  EXPECT_EQ(CheckTexture(TempFile("really_png.jpg")).format, TextureFormat::kPng);
  EXPECT_TRUE(ReadTexture(TempFile("really_png.jpg")) == image);
  WriteJpeg(TempFile("really_jpeg.png"), image);
  EXPECT_EQ(CheckTexture(TempFile("really_jpeg.png")).format, TextureFormat::kJpeg);
}

TEST(TextureIo, DamagedOrUnsupportedFilesAreInputErrorsNamingTheFile) {
  GRASP_EXPECT_THROW_MESSAGE(CheckTexture(TempFile("missing.jpg")), InputError,
                             "missing.jpg: texture file not found");
  GRASP_EXPECT_THROW_MESSAGE(ReadJpeg(TempFile("missing.jpg")), InputError,
                             "missing.jpg: JPEG file not found");
  // A JPEG signature followed by garbage: the header check already fails.
  std::ofstream(TempFile("garbage.jpg"), std::ios::binary) << "\xff\xd8\xff\xe0 not a jpeg at all";
  GRASP_EXPECT_THROW_MESSAGE(CheckTexture(TempFile("garbage.jpg")), InputError,
                             "garbage.jpg: not a readable JPEG");
  // A real JPEG cut short: the header reads, the pixels do not (never drawn half grey).
  RgbImage checker = Gradient(128, 128);
  for (int v = 0; v < 128; ++v) {
    for (int u = 0; u < 128; ++u) {
      if ((u / 4 + v / 4) % 2 == 0) checker.Set(u, v, Eigen::Vector3d(0.9, 0.1, 0.2));
    }
  }
  WriteJpeg(TempFile("whole.jpg"), checker);
  const std::string bytes = ReadWholeFile(TempFile("whole.jpg"));
  ASSERT_GT(bytes.size(), 4000u);  // the header is well under 1000 bytes
  std::ofstream(TempFile("truncated.jpg"), std::ios::binary)
      << bytes.substr(0, 3 * bytes.size() / 4);
  EXPECT_EQ(CheckTexture(TempFile("truncated.jpg")).width, 128);
  GRASP_EXPECT_THROW_MESSAGE(ReadTexture(TempFile("truncated.jpg")), InputError,
                             "truncated.jpg: corrupt JPEG: Premature end of JPEG file");
  // Neither PNG nor JPEG (a BMP's signature).
  std::ofstream(TempFile("image.bmp"), std::ios::binary) << "BM\x36\x00\x00\x00 bitmap";
  GRASP_EXPECT_THROW_MESSAGE(CheckTexture(TempFile("image.bmp")), InputError,
                             "image.bmp: texture format not supported");
  std::ofstream(TempFile("empty.jpg"), std::ios::binary) << "";
  GRASP_EXPECT_THROW_MESSAGE(CheckTexture(TempFile("empty.jpg")), InputError,
                             "empty.jpg: texture format not supported");
  GRASP_EXPECT_THROW_MESSAGE(WriteJpeg(TempFile("none.jpg"), RgbImage()), InputError, "none.jpg");
  GRASP_EXPECT_THROW_MESSAGE(WriteJpeg(TempFile("no_dir/x.jpg"), RgbImage(2, 2)), InputError,
                             "x.jpg: cannot open for writing");
}

// A box textured with a one-colour JPEG renders as the same box drawn in that colour: the
// texture modulates white, so both give shading x colour (to JPEG's rounding).
TEST(TextureIo, JpegTextureRendersItsColour) {
  const Eigen::Vector3d orange(0.9, 0.45, 0.1);
  WriteJpeg(TempFile("orange.jpg"), RgbImage(16, 16, orange));
  TriangleMesh coloured = MakeBoxMesh(testing::kBoxHalfExtents, orange);
  TriangleMesh textured = MakeBoxMesh(testing::kBoxHalfExtents, {0.7, 0.7, 0.7});
  textured.texture_file = TempFile("orange.jpg").string();
  ASSERT_GT(textured.uv.cols(), 0);
  RenderScene coloured_scene, textured_scene;
  coloured_scene.AddItem("box", coloured, testing::BoxPose());
  textured_scene.AddItem("box", textured, testing::BoxPose());
  const DepthCameraConfig depth = testing::NoiseFreeCamera();
  ColorCameraConfig camera;
  camera.intrinsics = depth.intrinsics;
  camera.X_WC = depth.X_WC;
  camera.background_rgb = {0.0, 0.0, 1.0};
  camera.supersampling = 1;  // no edge pixels blended with the background
  Renderer renderer;
  const RgbImage a = renderer.Render(coloured_scene, camera);
  const RgbImage b = renderer.Render(textured_scene, camera);
  EXPECT_EQ(renderer.num_cached_textures(), 1);
  int box_pixels = 0;
  double worst = 0.0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int v = 0; v < a.height; ++v) {
    for (int u = 0; u < a.width; ++u) {
      const Eigen::Vector3d p = a.Get(u, v);
      if (p.isApprox(Eigen::Vector3d(0.0, 0.0, 1.0))) continue;  // background
      ++box_pixels;
      worst = std::max(worst, (p - b.Get(u, v)).cwiseAbs().maxCoeff());
      sum += b.Get(u, v);
    }
  }
  ASSERT_GT(box_pixels, 5000);
  EXPECT_LT(worst, 4.0 / 255.0) << "the textured box differs from the orange one";
  const Eigen::Vector3d mean = sum / box_pixels;
  EXPECT_GT(mean.x(), 1.5 * mean.y());  // orange: red over green over blue
  EXPECT_GT(mean.y(), 2.0 * mean.z());
}

}  // namespace texture_io_test
}  // namespace grasp::sim
