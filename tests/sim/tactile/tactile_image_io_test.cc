#include "grasp_sim/tactile/tactile_image_io.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>
#include <png.h>

#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

grasp::TactileReading TwoPads() {
  grasp::TactileReading reading = grasp::TactileReading::Zero(grasp::TactileLayout{});
  reading.pads[0](0, 0) = 1.0;   // bottom-left of pad 0 (row 0 is drawn at the bottom)
  reading.pads[1](5, 13) = 0.5;  // top-right of pad 1
  reading.proprioception = Eigen::Vector3d(0.1, 0.2, 0.08);
  return reading;
}

struct Png {
  png_uint_32 width = 0, height = 0;
  std::vector<png_byte> rgb;
  std::array<int, 3> At(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

Png ReadPng(const std::filesystem::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_NE(png_image_begin_read_from_file(&image, path.c_str()), 0) << image.message;
  image.format = PNG_FORMAT_RGB;
  Png out;
  out.width = image.width;
  out.height = image.height;
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  EXPECT_NE(png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr), 0);
  return out;
}

TEST(TactileImageIo, PngShowsPadsSideBySide) {
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / "tactile_image_io_test.png";
  WriteTactilePng(TwoPads(), path, {.taxel_px = 10, .gap_px = 4});
  const Png png = ReadPng(path);
  std::filesystem::remove(path);
  EXPECT_EQ(png.width, 2u * 14 * 10 + 3 * 4);
  EXPECT_EQ(png.height, 6u * 10 + 2 * 4);
  // Pad 0 taxel (0, 0): saturated -> white, drawn bottom-left. Sample the taxel's middle.
  EXPECT_EQ(png.At(4 + 5, 4 + 55), (std::array<int, 3>{255, 255, 255}));
  // Pad 1 taxel (5, 13): 0.5 -> red 255, green round(255 * 0.5) = 128, blue 0; top-right.
  EXPECT_EQ(png.At(4 + 140 + 4 + 135, 4 + 5), (std::array<int, 3>{255, 128, 0}));
  // An untouched taxel is black; the background is dark grey.
  EXPECT_EQ(png.At(4 + 25, 4 + 25), (std::array<int, 3>{0, 0, 0}));
  EXPECT_EQ(png.At(1, 1), (std::array<int, 3>{64, 64, 64}));
}

TEST(TactileImageIo, PngRejectsBadInput) {
  const std::filesystem::path dir = ::testing::TempDir();
  grasp::TactileReading bad = TwoPads();
  bad.pads[1](2, 2) = 1.5;
  GRASP_EXPECT_THROW_MESSAGE(WriteTactilePng(bad, dir / "x.png"), std::invalid_argument,
                             "pad 1 has values outside [0, 1]");
  GRASP_EXPECT_THROW_MESSAGE(WriteTactilePng(grasp::TactileReading{}, dir / "x.png"),
                             std::invalid_argument, "no pads");
  GRASP_EXPECT_THROW_MESSAGE(WriteTactilePng(TwoPads(), dir / "no_such_dir" / "x.png"),
                             grasp::InputError, "cannot open for writing");
}

TEST(TactileImageIo, TextGridListsCountsTopRowFirst) {
  const std::string text = FormatTactileText(TwoPads());
  EXPECT_NE(text.find("pad 0: 6 x 14, sum = 1.0000"), std::string::npos) << text;
  // Pad 0's last line is row 0 with 4095 in column 0; pad 1's first line is row 5.
  EXPECT_NE(text.find("  r0  | 4095    .    ."), std::string::npos) << text;
  EXPECT_NE(text.find("  r5  |    .    .    .    .    .    .    .    .    .    .    .    .    ."
                      " 2048\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("proprioception: 0.1 0.2 0.08"), std::string::npos) << text;
}

}  // namespace
}  // namespace grasp::sim
