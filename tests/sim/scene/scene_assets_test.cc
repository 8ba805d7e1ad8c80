#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/hand/hand.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;
using grasp::testing::SourceDir;

fs::path AssetsRoot() { return SourceDir() / "assets"; }

// Writes `text` as scene.yaml in `dir` (the test's scratch folder) and returns its path.
fs::path WriteSceneYaml(const grasp::testing::ScopedTempDir& dir, const std::string& text) {
  const fs::path file = dir.path() / "scene.yaml";
  grasp::testing::WriteTextFile(file, text);
  return file;
}

SceneAssets LoadWithScene(const fs::path& scene_yaml) {
  return SceneAssets::Load(AssetsRoot() / "hands/two_finger_adaptive.yaml",
                           AssetsRoot() / "configs/sim.yaml", AssetsRoot() / "configs/camera.yaml",
                           scene_yaml);
}

const std::string kCalibration =
    "calibration_error:\n  translation_stddev_m: 0.004\n  rotation_stddev_deg: 1.0\n";

TEST(SceneAssets, LoadsTheProjectDefaults) {
  const SceneAssets a = SceneAssets::LoadDefaults(AssetsRoot());
  EXPECT_EQ(a.pads.size(), a.hand.pads.size());
  EXPECT_GT(a.placement.yaw_range_rad, 0.0);
  EXPECT_GT(a.calibration.translation_stddev_m, 0.0);
  const TactileLayout layout = a.tactile_layout();
  EXPECT_EQ(layout.num_pads, 4);  // a pad on every phalanx
  EXPECT_EQ(layout.rows, 6);
  EXPECT_EQ(layout.cols, 14);
  EXPECT_EQ(layout.num_proprioception, static_cast<int>(HandProprioceptionNames(a.hand).size()));
}

TEST(SceneAssets, ActuatorForOpeningInvertsTheKinematics) {
  const SceneAssets a = SceneAssets::LoadDefaults(AssetsRoot());
  for (const double opening : {0.04, 0.07, 0.12}) {
    const double actuator = a.ActuatorForOpening(opening);
    const auto X_HP = a.hand.PadPosesInHand(a.hand.JointPositionsForActuator(actuator));
    // Bisection to 2^-60 of the actuator range: the opening matches to far below a micrometre.
    constexpr double kOpeningToleranceM = 1e-9;
    EXPECT_NEAR(X_HP[0].translation().x() - X_HP[1].translation().x(), opening, kOpeningToleranceM);
  }
  // Out of range: clamped to fully open / the closing limit.
  EXPECT_EQ(a.ActuatorForOpening(1.0), a.hand.actuator.open_position_rad);
  EXPECT_EQ(a.ActuatorForOpening(0.0), a.hand.actuator.closed_position_rad);
  EXPECT_THROW(a.ActuatorForOpening(std::nan("")), std::invalid_argument);
}

TEST(SceneAssets, RejectsAMissingField) {
  const grasp::testing::ScopedTempDir dir;
  const fs::path file =
      WriteSceneYaml(dir,
                     "placement:\n  x_range_m: 0.03\n  y_range_m: 0.03\n  yaw_range_deg: 180\n"
                     "  drop_height_m: 0.002\n" +
                         kCalibration);
  GRASP_EXPECT_THROW_MESSAGE(LoadWithScene(file), InputError, "placement.settle_time_s");
}

TEST(SceneAssets, RejectsANegativeValueNamingIt) {
  const grasp::testing::ScopedTempDir dir;
  const fs::path file =
      WriteSceneYaml(dir,
                     "placement:\n  x_range_m: -0.03\n  y_range_m: 0.03\n  yaw_range_deg: 180\n"
                     "  drop_height_m: 0.002\n  settle_time_s: 0.5\n" +
                         kCalibration);
  GRASP_EXPECT_THROW_MESSAGE(LoadWithScene(file), InputError, "placement.x_range_m");
}

TEST(SceneAssets, RejectsAMaximumSettleTimeBelowTheMinimum) {
  const grasp::testing::ScopedTempDir dir;
  const fs::path file =
      WriteSceneYaml(dir,
                     "placement:\n  x_range_m: 0.03\n  y_range_m: 0.03\n  yaw_range_deg: 180\n"
                     "  drop_height_m: 0.002\n  settle_time_s: 0.5\n  max_settle_time_s: 0.2\n"
                     "  rest_linear_speed_m_s: 0.005\n  rest_angular_speed_rad_s: 0.1\n"
                     "  rest_window_s: 0.1\n" +
                         kCalibration);
  GRASP_EXPECT_THROW_MESSAGE(
      LoadWithScene(file), InputError,
      "field 'placement.max_settle_time_s' = 0.200000 must be >= settle_time_s");
}

TEST(SceneAssets, RejectsAnUnknownField) {
  const grasp::testing::ScopedTempDir dir;
  const fs::path file =
      WriteSceneYaml(dir,
                     "placement:\n  x_range_m: 0.03\n  y_range_m: 0.03\n  yaw_range_deg: 180\n"
                     "  drop_height_m: 0.002\n  settle_time_s: 0.5\n  max_settle_time_s: 3\n"
                     "  rest_linear_speed_m_s: 0.005\n  rest_angular_speed_rad_s: 0.1\n"
                     "  rest_window_s: 0.1\n  z_range_m: 1\n" +
                         kCalibration);
  GRASP_EXPECT_THROW_MESSAGE(LoadWithScene(file), InputError,
                             "scene.yaml: unknown key 'placement.z_range_m'");
}

TEST(SceneAssets, RejectsAMissingFileNamingIt) {
  GRASP_EXPECT_THROW_MESSAGE(LoadWithScene(AssetsRoot() / "configs/no_such_scene.yaml"), InputError,
                             "no_such_scene.yaml");
}

}  // namespace
}  // namespace grasp::sim
