// SceneAssets (grasp_scene.h): loading the configs a GraspScene needs, the tactile layout and the
// opening -> actuator map.
#include <cmath>
#include <stdexcept>
#include <string>

#include "grasp/common/error.h"
#include "grasp_sim/common/yaml_map.h"
#include "grasp_sim/hand/hand.h"
#include "grasp_sim/scene/grasp_scene.h"

namespace grasp::sim {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;

// A finite number >= 0, else InputError naming file, field and value.
double NonNegative(YamlMap& n, const std::string& key) {
  const double value = n.Get<double>(key);
  if (!std::isfinite(value) || value < 0.0)
    n.Fail(key, "= " + std::to_string(value) + " must be >= 0");
  return value;
}

PlacementConfig ReadPlacement(YamlMap n) {
  PlacementConfig p;
  p.x_range_m = NonNegative(n, "x_range_m");
  p.y_range_m = NonNegative(n, "y_range_m");
  const double yaw_deg = NonNegative(n, "yaw_range_deg");
  if (yaw_deg > 180.0) n.Fail("yaw_range_deg", "= " + std::to_string(yaw_deg) + " must be <= 180");
  p.yaw_range_rad = yaw_deg * kRadPerDeg;
  p.drop_height_m = NonNegative(n, "drop_height_m");
  p.settle_time_s = NonNegative(n, "settle_time_s");
  p.max_settle_time_s = NonNegative(n, "max_settle_time_s");
  if (p.max_settle_time_s < p.settle_time_s) {
    n.Fail("max_settle_time_s",
           "= " + std::to_string(p.max_settle_time_s) + " must be >= settle_time_s");
  }
  p.rest_linear_speed_m_s = NonNegative(n, "rest_linear_speed_m_s");
  p.rest_angular_speed_rad_s = NonNegative(n, "rest_angular_speed_rad_s");
  p.rest_window_s = NonNegative(n, "rest_window_s");
  n.RejectUnknownKeys();
  return p;
}

CalibrationErrorConfig ReadCalibration(YamlMap n) {
  CalibrationErrorConfig c;
  c.translation_stddev_m = NonNegative(n, "translation_stddev_m");
  c.rotation_stddev_rad = NonNegative(n, "rotation_stddev_deg") * kRadPerDeg;
  n.RejectUnknownKeys();
  return c;
}

// Pad configs must describe the hand's pads, in the same order and on the same links. A pad on a
// link merged into another (a fixed joint) is posed in the hand link that carries it.
void CheckPadsMatchHand(SceneAssets& a, const std::filesystem::path& hand_yaml) {
  if (a.pads.size() != a.hand.pads.size() || a.pads.empty()) {
    throw InputError(hand_yaml.string() + ": " + std::to_string(a.pads.size()) +
                     " pad configs for a hand with " + std::to_string(a.hand.pads.size()) +
                     " pads (need at least one)");
  }
  for (std::size_t k = 0; k < a.pads.size(); ++k) {
    const PadMount& mount = a.hand.pads[k];
    if (a.pads[k].name != mount.name || a.hand.FindLinkFrame(a.pads[k].link).link != mount.link) {
      throw InputError(hand_yaml.string() + ": pad " + std::to_string(k) + " ('" + a.pads[k].name +
                       "') does not match the hand's pad '" + mount.name + "'");
    }
    a.pads[k].X_LP = mount.X_LP;
    if (a.pads[k].rows != a.pads[0].rows || a.pads[k].cols != a.pads[0].cols ||
        a.pads[k].pitch_m != a.pads[0].pitch_m) {
      throw InputError(hand_yaml.string() + ": pad '" + a.pads[k].name +
                       "': every pad needs the same rows, cols and pitch_m as pad 0");
    }
  }
}

// Distance between the pad centres along x_H when the actuator is at `actuator_rad` [m].
double OpeningAt(const HandDescription& hand, double actuator_rad) {
  const auto X_HP = hand.PadPosesInHand(hand.JointPositionsForActuator(actuator_rad));
  return X_HP[0].translation().x() - X_HP[1].translation().x();
}

}  // namespace

SceneAssets SceneAssets::Load(const std::filesystem::path& hand_yaml,
                              const std::filesystem::path& sim_yaml,
                              const std::filesystem::path& camera_yaml,
                              const std::filesystem::path& scene_yaml,
                              const std::vector<std::filesystem::path>& package_path) {
  SceneAssets a;
  a.hand = LoadHandDescription(hand_yaml, package_path);
  a.pads = LoadTactilePadConfigs(hand_yaml);
  CheckPadsMatchHand(a, hand_yaml);
  a.sim = LoadSimConfig(sim_yaml);
  a.camera = LoadCameraConfig(camera_yaml);
  YamlMap root = YamlMap::LoadFile(scene_yaml);
  a.placement = ReadPlacement(root.Map("placement"));
  a.calibration = ReadCalibration(root.Map("calibration_error"));
  root.RejectUnknownKeys();
  a.source_files = {hand_yaml, a.hand.urdf_file, sim_yaml, camera_yaml, scene_yaml};
  return a;
}

SceneAssets SceneAssets::LoadDefaults(const std::filesystem::path& assets_dir) {
  return Load(assets_dir / "hands/two_finger_adaptive.yaml", assets_dir / "configs/sim.yaml",
              assets_dir / "configs/camera.yaml", assets_dir / "configs/scene.yaml");
}

TactileLayout SceneAssets::tactile_layout() const {
  TactileLayout layout;
  layout.num_pads = static_cast<int>(pads.size());
  layout.rows = pads.empty() ? 0 : pads[0].rows;
  layout.cols = pads.empty() ? 0 : pads[0].cols;
  layout.pitch_m = pads.empty() ? 0.0 : pads[0].pitch_m;
  layout.num_proprioception = static_cast<int>(HandProprioceptionNames(hand).size());
  return layout;
}

double SceneAssets::ActuatorForOpening(double opening_m) const {
  if (!std::isfinite(opening_m)) {
    throw std::invalid_argument("SceneAssets::ActuatorForOpening: opening " +
                                std::to_string(opening_m) + " m is not finite");
  }
  if (hand.pads.size() < 2) {
    throw std::invalid_argument("SceneAssets::ActuatorForOpening: the hand has fewer than 2 pads");
  }
  // The opening shrinks monotonically as the actuator closes: bisect on [open, closed].
  double lo = hand.actuator.open_position_rad;    // widest opening
  double hi = hand.actuator.closed_position_rad;  // narrowest
  if (opening_m >= OpeningAt(hand, lo)) return lo;
  if (opening_m <= OpeningAt(hand, hi)) return hi;
  for (int i = 0; i < 60; ++i) {  // 2^-60 of the range: far below any joint's resolution
    const double mid = 0.5 * (lo + hi);
    (OpeningAt(hand, mid) > opening_m ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace grasp::sim
