#include "grasp_sim/render/png_io.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

std::filesystem::path Temp(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

TEST(PngIo, RoundTripIsExact) {
  RgbImage image(7, 3);
  for (int v = 0; v < 3; ++v) {
    for (int u = 0; u < 7; ++u) image.Set(u, v, Eigen::Vector3d(u / 6.0, v / 2.0, 0.5));
  }
  WritePng(Temp("roundtrip.png"), image);
  EXPECT_TRUE(ReadPng(Temp("roundtrip.png")) == image);
}

TEST(PngIo, SameImageGivesSameBytes) {
  const RgbImage image(16, 9, {0.2, 0.4, 0.6});
  WritePng(Temp("a.png"), image);
  WritePng(Temp("b.png"), image);
  EXPECT_EQ(ReadWholeFile(Temp("a.png")), ReadWholeFile(Temp("b.png")));
}

TEST(PngIo, MissingOrCorruptFilesAreInputErrors) {
  GRASP_EXPECT_THROW_MESSAGE(ReadPng(Temp("missing.png")), InputError,
                             "missing.png: PNG file not found");
  std::ofstream(Temp("corrupt.png")) << "this is not a png";
  GRASP_EXPECT_THROW_MESSAGE(ReadPng(Temp("corrupt.png")), InputError,
                             "corrupt.png: not a readable PNG");
  GRASP_EXPECT_THROW_MESSAGE(WritePng(Temp("empty.png"), RgbImage()), InputError, "empty.png");
  GRASP_EXPECT_THROW_MESSAGE(WritePng(Temp("no_dir/x.png"), RgbImage(2, 2)), InputError,
                             "x.png: cannot write PNG");
}

}  // namespace
}  // namespace grasp::sim
