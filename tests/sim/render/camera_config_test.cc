#include "grasp_sim/render/camera_config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>

#include <gtest/gtest.h>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

const std::filesystem::path kConfig = "assets/configs/camera.yaml";

std::filesystem::path WriteVariant(const std::string& name, const std::string& from,
                                   const std::string& to) {
  const std::string text = ReadWholeFile(grasp::testing::SourceDir() / kConfig);
  const std::string modified =
      std::regex_replace(text, std::regex(from), to, std::regex_constants::format_first_only);
  EXPECT_NE(modified, text) << "pattern " << from << " not found";
  const auto file = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(file) << modified;
  return file;
}

TEST(CameraConfig, DefaultViewpointLooksAtTheTableFromAbout70cmAt45Degrees) {
  const CameraConfig config = LoadCameraConfig(grasp::testing::SourceDir() / kConfig);
  const Eigen::Vector3d eye = config.depth.X_WC.translation();
  const Eigen::Vector3d axis = config.depth.X_WC.linear().col(2);
  const Eigen::Vector3d target(0, 0, 0.05);
  const double kConfigValueTolerance = 1e-9;  // the file states these values exactly
  EXPECT_NEAR((eye - target).norm(), 0.7, kConfigValueTolerance);
  EXPECT_NEAR(std::asin((eye - target).z() / 0.7), std::numbers::pi / 4, kConfigValueTolerance);
  EXPECT_NEAR((target - eye).normalized().dot(axis), 1.0, kConfigValueTolerance);
  EXPECT_LT(config.depth.X_WC.linear().col(1).z(), 0.0) << "image down must point down in W";
  EXPECT_EQ(config.depth.intrinsics.width, 640);
  EXPECT_TRUE(config.depth.noise.enabled);
  EXPECT_EQ(config.colour.supersampling, 3);
  EXPECT_EQ(config.colour.lights.size(), 2u);
}

TEST(CameraConfig, BadValuesNameTheFileAndField) {
  GRASP_EXPECT_THROW_MESSAGE(LoadCameraConfig("no/such/camera.yaml"), InputError,
                             "no/such/camera.yaml: file not found");
  GRASP_EXPECT_THROW_MESSAGE(LoadCameraConfig(WriteVariant("c1.yaml", "fx: 525.0", "fx: abc")),
                             InputError,
                             "c1.yaml: field 'depth_camera.intrinsics.fx' has a bad value 'abc' "
                             "(expected a number)");
  // A misspelt required key is missing; a key this version does not know is unknown.
  GRASP_EXPECT_THROW_MESSAGE(LoadCameraConfig(WriteVariant("c2.yaml", "fy: 525.0", "fyy: 525.0")),
                             InputError, "c2.yaml: missing field 'depth_camera.intrinsics.fy'");
  GRASP_EXPECT_THROW_MESSAGE(
      LoadCameraConfig(WriteVariant("c6.yaml", "fy: 525.0", "fy: 525.0\n    skew: 0.0")),
      InputError, "c6.yaml: unknown key 'depth_camera.intrinsics.skew'");
  GRASP_EXPECT_THROW_MESSAGE(
      LoadCameraConfig(WriteVariant("c7.yaml", "depth_camera:", "stereo: true\ndepth_camera:")),
      InputError, "c7.yaml: unknown key 'stereo'");
  GRASP_EXPECT_THROW_MESSAGE(
      LoadCameraConfig(WriteVariant("c3.yaml", "random_dropout_probability: 0.005",
                                    "random_dropout_probability: 2")),
      InputError, "c3.yaml: depth_camera: noise: random_dropout_probability = 2");
  GRASP_EXPECT_THROW_MESSAGE(
      LoadCameraConfig(WriteVariant("c4.yaml", "supersampling: 3", "supersampling: 12")),
      InputError, "colour_camera: supersampling = 12");
  // Each value valid alone, together no pose (a libFuzzer finding): looking along the up vector,
  // and an eye that rounds onto its target.
  GRASP_EXPECT_THROW_MESSAGE(
      LoadCameraConfig(
          WriteVariant("c8.yaml", "elevation_deg: 45.0", "elevation_deg: 89.99999999999999")),
      InputError,
      "c8.yaml: 'depth_camera.pose' gives no camera pose (LookAt: viewing direction is parallel");
  GRASP_EXPECT_THROW_MESSAGE(
      LoadCameraConfig(WriteVariant("c9.yaml", "distance_m: 0.7", "distance_m: 1e-300")),
      InputError, "c9.yaml: 'depth_camera.pose' gives no camera pose (LookAt: eye and target");
  GRASP_EXPECT_THROW_MESSAGE(LoadCameraConfig(WriteVariant("c5.yaml", "depth_camera:", "[")),
                             InputError, "c5.yaml: malformed YAML");
}

}  // namespace
}  // namespace grasp::sim
