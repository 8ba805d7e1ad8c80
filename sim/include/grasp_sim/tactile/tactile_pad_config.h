#pragma once
/// @file
/// Configuration of one simulated tactile pad, read from the `pads:` list of a hand's asset file.
///
/// YAML format (every key but `link` and the origin has a default; unknown keys are errors):
/// ```
/// pads:
///   - name: pad_0                    # default "pad_<index>"; unique
///     link: finger0_distal           # URDF link the pad is on (required)
///     origin_xyz: [x, y, z]          # pad frame P in the link frame L [m] (required)
///     origin_rpy: [r, p, y]          # URDF convention R = Rz(y) Ry(p) Rx(r) [rad] (required)
///     rows: 6                        # taxel rows along y_P
///     cols: 14                       # taxel columns along x_P
///     pitch_m: 0.0034                # centre-to-centre taxel distance [m]
///     layer_thickness_m: 0.002       # compliant layer modelled outside the collider [m]
///     skin_depth_m: 0.002            # how far into the collider the object may sink (default:
///                                    # layer_thickness_m) [m]
///     pressure_exponent: 1.0         # pressure ~ compression^exponent (1: Winkler foundation)
///     noise_stddev_counts: 2.0       # additive Gaussian noise before quantisation [counts]
///     deadband_counts: 10            # readings at or below this are reported as 0 [counts]
///     bits: 12                       # ADC resolution: counts in [0, 2^bits - 1]
///     saturation_pressure_pa: 250000 # pressure that reads full scale [Pa]
/// ```
/// Frames: P has its origin at the centre of the sensing surface, z_P is the outward normal (into
/// the grasp), x_P runs along the finger toward its tip, y_P = z_P x x_P (see
/// grasp/tactile/tactile_reading.h). Taxel (r, c) sits at
/// p_P = ((c - (cols-1)/2) pitch, (r - (rows-1)/2) pitch, 0).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp::sim {

/// One pad: where it is and how it senses. Plain data; Validate() checks the ranges.
struct TactilePadConfig {
  std::string name = "pad_0";                              ///< unique pad name
  std::string link;                                        ///< URDF link carrying the pad
  Eigen::Isometry3d X_LP = Eigen::Isometry3d::Identity();  ///< pad frame P in link frame L
  int rows = 6;                                            ///< taxel rows (along y_P)
  int cols = 14;                                           ///< taxel columns (along x_P)
  double pitch_m = 0.0034;                                 ///< taxel pitch [m]
  double layer_thickness_m = 0.002;  ///< compliant layer outside the collider, t_out [m]
  /// Depth into the collider the object may sink, t_in [m]: a rigid collider under a layer has
  /// t_in = t_out; a soft collider (the hand's skin: Bullet lets the object penetrate it) has
  /// t_out = 0 and t_in the deepest penetration expected.
  double skin_depth_m = 0.002;
  double pressure_exponent = 1.0;         ///< p ~ compression^exponent, >= 0.5
  double noise_stddev_counts = 2.0;       ///< Gaussian noise [counts], >= 0
  double deadband_counts = 10.0;          ///< counts <= this read 0, >= 0
  int bits = 12;                          ///< ADC bits, 1..16
  double saturation_pressure_pa = 250e3;  ///< full-scale pressure [Pa]

  /// Largest count, 2^bits - 1 (4095 for 12 bits).
  int max_count() const { return (1 << bits) - 1; }
  /// Area one taxel stands for, pitch^2 [m^2].
  double taxel_area_m2() const { return pitch_m * pitch_m; }
  /// Centre of taxel (r, c) in the pad frame [m].
  Eigen::Vector3d p_PT(int r, int c) const;
  /// Throws InputError "<context>: pad '<name>': <key> = <value>: <why>" for the first bad key.
  void Validate(const std::string& context) const;
};

/// Parses the top-level `pads:` list of a YAML document. `source` names the document in errors
/// (usually the file). Throws InputError naming source, pad and key for malformed YAML, a missing
/// `pads` list, a missing required key, an unknown key, a wrong type, an out-of-range value or a
/// duplicate pad name.
std::vector<TactilePadConfig> ParseTactilePadConfigs(std::string_view yaml_text,
                                                     const std::string& source);

/// Reads `file` and parses its `pads:` list. Throws InputError if it cannot be read, or as
/// ParseTactilePadConfigs.
std::vector<TactilePadConfig> LoadTactilePadConfigs(const std::filesystem::path& file);

}  // namespace grasp::sim
