#include "grasp_sim/tactile/tactile_pad_config.h"

#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

constexpr char kTwoPads[] = R"(
pads:
  - name: pad_0
    link: finger0_distal
    origin_xyz: [0.01, 0.0, 0.02]
    origin_rpy: [0.0, 1.5707963267948966, 0.0]
  - name: pad_1
    link: finger1_distal
    origin_xyz: [0, 0, 0]
    origin_rpy: [0, 0, 0]
    rows: 4
    cols: 8
    pitch_m: 0.005
    layer_thickness_m: 0.003
    pressure_exponent: 1.5
    noise_stddev_counts: 4
    deadband_counts: 0
    bits: 10
    saturation_pressure_pa: 1.0e5
)";

// A pad entry with `extra` appended (one more key line, indented like the others).
std::string OnePad(const std::string& extra) {
  return "pads:\n  - link: l\n    origin_xyz: [0, 0, 0]\n    origin_rpy: [0, 0, 0]\n" + extra;
}

TEST(TactilePadConfig, ParsesDefaultsAndOverrides) {
  const auto pads = ParseTactilePadConfigs(kTwoPads, "hand.yaml");
  ASSERT_EQ(pads.size(), 2u);
  const TactilePadConfig& a = pads[0];
  EXPECT_EQ(a.name, "pad_0");
  EXPECT_EQ(a.link, "finger0_distal");
  EXPECT_EQ(a.rows, 6);
  EXPECT_EQ(a.cols, 14);
  EXPECT_EQ(a.pitch_m, 0.0034);
  EXPECT_EQ(a.bits, 12);
  EXPECT_EQ(a.max_count(), 4095);
  // rpy (0, pi/2, 0): z_P = x_L, x_P = -z_L.
  constexpr double kRotationTol = 1e-12;  // a few ulps of the trigonometry
  GRASP_EXPECT_MATRIX_NEAR(a.X_LP.linear().col(2), Eigen::Vector3d::UnitX(), kRotationTol);
  GRASP_EXPECT_MATRIX_NEAR(a.X_LP.linear().col(0), -Eigen::Vector3d::UnitZ(), kRotationTol);
  EXPECT_EQ(a.X_LP.translation(), Eigen::Vector3d(0.01, 0.0, 0.02));
  const TactilePadConfig& b = pads[1];
  EXPECT_EQ(b.rows, 4);
  EXPECT_EQ(b.cols, 8);
  EXPECT_EQ(b.pitch_m, 0.005);
  EXPECT_EQ(b.layer_thickness_m, 0.003);
  EXPECT_EQ(b.pressure_exponent, 1.5);
  EXPECT_EQ(b.noise_stddev_counts, 4.0);
  EXPECT_EQ(b.deadband_counts, 0.0);
  EXPECT_EQ(b.max_count(), 1023);
  EXPECT_EQ(b.saturation_pressure_pa, 1.0e5);
}

TEST(TactilePadConfig, TaxelCentresFollowTheReadingConvention) {
  const TactilePadConfig pad;
  EXPECT_EQ(pad.p_PT(0, 0), Eigen::Vector3d(-6.5 * 0.0034, -2.5 * 0.0034, 0));
  EXPECT_EQ(pad.p_PT(5, 13), Eigen::Vector3d(6.5 * 0.0034, 2.5 * 0.0034, 0));
}

TEST(TactilePadConfig, DefaultNamesArePadIndex) {
  const auto pads = ParseTactilePadConfigs(OnePad(""), "h.yaml");
  EXPECT_EQ(pads.at(0).name, "pad_0");
}

TEST(TactilePadConfig, ErrorsNameFilePadAndKey) {
  using grasp::InputError;
  GRASP_EXPECT_THROW_MESSAGE(ParseTactilePadConfigs(OnePad("    rows: 0\n"), "h.yaml"), InputError,
                             "h.yaml: pad 'pad_0': rows = 0");
  GRASP_EXPECT_THROW_MESSAGE(ParseTactilePadConfigs(OnePad("    rows: six\n"), "h.yaml"),
                             InputError, "h.yaml: field 'pads[0].rows' has a bad value 'six'");
  GRASP_EXPECT_THROW_MESSAGE(ParseTactilePadConfigs(OnePad("    pitch_m: -1\n"), "h.yaml"),
                             InputError, "pitch_m = -1");
  GRASP_EXPECT_THROW_MESSAGE(ParseTactilePadConfigs(OnePad("    bits: 24\n"), "h.yaml"), InputError,
                             "bits = 24");
  GRASP_EXPECT_THROW_MESSAGE(ParseTactilePadConfigs(OnePad("    colums: 3\n"), "h.yaml"),
                             InputError, "h.yaml: unknown key 'pads[0].colums'");
  GRASP_EXPECT_THROW_MESSAGE(
      ParseTactilePadConfigs("pads:\n  - name: p\n    origin_xyz: [0, 0, 0]\n", "h.yaml"),
      InputError, "h.yaml: missing field 'pads[0].link'");
  GRASP_EXPECT_THROW_MESSAGE(
      ParseTactilePadConfigs("pads:\n  - link: l\n    origin_xyz: [0, 0]\n", "h.yaml"), InputError,
      "h.yaml: field 'pads[0].origin_xyz' needs a list of 3 numbers");
  GRASP_EXPECT_THROW_MESSAGE(
      ParseTactilePadConfigs("pads:\n  - link: l\n    origin_xyz: [0, 0, 0]\n", "h.yaml"),
      InputError, "h.yaml: missing field 'pads[0].origin_rpy'");
  GRASP_EXPECT_THROW_MESSAGE(ParseTactilePadConfigs("links: []\n", "h.yaml"), InputError,
                             "h.yaml: missing field 'pads'");
  GRASP_EXPECT_THROW_MESSAGE(ParseTactilePadConfigs("pads: [\n", "h.yaml"), InputError,
                             "h.yaml: malformed YAML");
  const std::string twice = OnePad("    name: a\n") +
                            "  - name: a\n    link: l\n"
                            "    origin_xyz: [0, 0, 0]\n    origin_rpy: [0, 0, 0]\n";
  GRASP_EXPECT_THROW_MESSAGE(ParseTactilePadConfigs(twice, "h.yaml"), InputError,
                             "pad 'a': name: duplicate pad name");
}

TEST(TactilePadConfig, LoadsFromFileAndNamesAMissingFile) {
  const std::filesystem::path dir = ::testing::TempDir();
  const std::filesystem::path file = dir / "tactile_pad_config_test_hand.yaml";
  std::ofstream(file) << kTwoPads;
  EXPECT_EQ(LoadTactilePadConfigs(file).size(), 2u);
  std::filesystem::remove(file);
  GRASP_EXPECT_THROW_MESSAGE(LoadTactilePadConfigs(dir / "no_such_hand.yaml"), grasp::InputError,
                             "no_such_hand.yaml: cannot open");
}

}  // namespace
}  // namespace grasp::sim
