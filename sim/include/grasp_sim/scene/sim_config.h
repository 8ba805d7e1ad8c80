#pragma once
/// @file
/// The simulation config file (assets/configs/sim.yaml): physics and grasp-executor parameters.

#include <cstdint>
#include <filesystem>
#include <string>

#include "grasp_sim/world/world.h"

namespace grasp::sim {

/// Parameters of the grasp protocol (section `executor`; meanings and units in the YAML file and
/// docs/protocol.md).
struct ExecutorConfig {
  double pregrasp_distance_m = 0.08;
  double approach_speed_m_s = 0.10;
  double hand_max_force_n = 2000.0;
  double preshape_time_s = 0.6;
  double close_timeout_s = 3.0;
  double settle_time_s = 0.3;
  double lift_height_m = 0.15;
  double lift_speed_m_s = 0.10;
  double hold_time_s = 2.0;
  /// The lift test's hold ends early once the object has been at rest for this long (0: never;
  /// docs/protocol.md, "Ending the hold early") [s].
  double hold_rest_window_s = 0.0;
  double hold_rest_speed_m_s = 0.001;           ///< at rest: the object slower than this [m/s]
  double hold_rest_angular_speed_rad_s = 0.01;  ///< ... and turning slower than this [rad/s]
  double shake_amplitude_m = 0.02;
  double shake_frequency_hz = 2.0;
  int shake_cycles = 1;
  double post_shake_time_s = 0.3;
  double success_max_displacement_m = 0.02;
  double contact_distance_m = 0.002;
  double adapt_speed_m_s = 0.05;
};

/// The whole file.
struct SimConfig {
  PhysicsConfig physics;
  ExecutorConfig executor;
  std::string hash;  ///< FNV-1a 64 of the file's bytes, 16 hex digits ("" for defaults)
};

/// Reads and validates a sim config. Every field is required; throws InputError naming the file
/// and the field when one is missing, malformed or out of range.
SimConfig LoadSimConfig(const std::filesystem::path& file);

}  // namespace grasp::sim
