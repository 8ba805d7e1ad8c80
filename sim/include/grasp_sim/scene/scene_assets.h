#pragma once
/// @file
/// What every trial shares: the hand, its pads, the physics and executor settings, the camera,
/// where objects are placed and the hand's calibration error. Loaded once from the asset files,
/// immutable, shared across threads.

#include <filesystem>
#include <vector>

#include "grasp/tactile/tactile_reading.h"
#include "grasp_sim/hand/hand_description.h"
#include "grasp_sim/render/camera_config.h"
#include "grasp_sim/scene/sim_config.h"
#include "grasp_sim/tactile/tactile_pad_config.h"

namespace grasp::sim {

/// Where an object is put on the table (assets/configs/scene.yaml documents every value).
struct PlacementConfig {
  double x_range_m = 0.03;  ///< object centre uniform in [-x, x] around the table centre [m]
  double y_range_m = 0.03;  ///< ... and in [-y, y] [m]
  double yaw_range_rad = 3.14159265358979;  ///< yaw uniform in [-yaw, yaw] [rad]
  double drop_height_m = 0.002;  ///< gap between the object's lowest point and the table [m]
  double settle_time_s = 0.5;    ///< simulated time it is left to settle, at least [s]
  /// It is then left longer, up to this much in all, until it has been at rest (both speeds
  /// below the two thresholds) for rest_window_s: a bottle that tips over lies down before the
  /// camera looks [s].
  double max_settle_time_s = 3.0;
  double rest_linear_speed_m_s = 0.005;   ///< at rest: centre-of-mass speed below this [m/s]
  double rest_angular_speed_rad_s = 0.1;  ///< ... and angular speed below this [rad/s]
  double rest_window_s = 0.1;             ///< ... for this long without a break [s]
};

/// The hand's placement error: the robot's hand-eye calibration is imperfect.
struct CalibrationErrorConfig {
  double translation_stddev_m = 0.004;  ///< per-axis std of the position error [m]
  double rotation_stddev_rad = 0.02;    ///< per-axis std of the orientation error [rad]
};

/// Everything that is the same for every trial: loaded once, immutable, shared across threads.
struct SceneAssets {
  HandDescription hand;
  std::vector<TactilePadConfig> pads;  ///< in the order of hand.pads
  SimConfig sim;
  CameraConfig camera;
  PlacementConfig placement;
  CalibrationErrorConfig calibration;
  /// Every file Load read: the hand YAML and its URDF, the sim, camera and scene configs (the
  /// hand's meshes aside). A run's config hash covers them.
  std::vector<std::filesystem::path> source_files;

  /// Loads the hand (YAML + URDF; package:// meshes on `package_path`, else GRASP_PACKAGE_PATH:
  /// LoadHandDescription), sim, camera and scene configs. Throws InputError naming the file and
  /// field on any problem.
  static SceneAssets Load(const std::filesystem::path& hand_yaml,
                          const std::filesystem::path& sim_yaml,
                          const std::filesystem::path& camera_yaml,
                          const std::filesystem::path& scene_yaml,
                          const std::vector<std::filesystem::path>& package_path = {});
  /// The project's defaults from an assets directory (assets/hands/two_finger_adaptive.yaml,
  /// assets/configs/{sim,camera,scene}.yaml).
  static SceneAssets LoadDefaults(const std::filesystem::path& assets_dir);

  /// The layout of the readings the hand produces (pads, taxels, proprioception size).
  TactileLayout tactile_layout() const;
  /// Actuator position [rad] for a desired opening between the pads [m] (clamped to the hand's
  /// range), from the hand's kinematics.
  double ActuatorForOpening(double opening_m) const;
};

}  // namespace grasp::sim
