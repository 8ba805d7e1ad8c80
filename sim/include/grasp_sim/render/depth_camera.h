#pragma once
/// @file
/// A simulated single-view depth camera: OSMesa renders the scene's depth buffer from one pose,
/// which is linearised into a grasp::DepthImage and degraded by a seeded noise model.
///
/// Noise model (per pixel with a surface at depth z [m] and incidence angle theta between the
/// viewing ray and the surface normal), applied in this order:
/// 1. random dropout with probability `random_dropout_probability`;
/// 2. grazing dropout with probability 0 for theta <= grazing_start_deg, rising linearly to 1 at
///    grazing_full_deg (surfaces seen edge-on return nothing, as with structured light / ToF);
/// 3. depth noise z' = z + N(0, sigma(z)^2), sigma(z) = sigma_constant_m + sigma_quadratic_per_m
/// z^2
///    (axial noise grows with the square of distance, cf. Nguyen, Izadi, Lovell 2012 for Kinect);
///    z' outside [near_m, far_m] is dropped.
/// Dropped pixels read 0. The far side of every object is missing because only the first surface
/// along each ray reaches the depth buffer. The table is not segmented here.

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/common/random.h"
#include "grasp/perception/depth_image.h"
#include "grasp_sim/render/render_scene.h"

namespace grasp::sim {

class GlContext;

/// Parameters of the depth noise model (see the file comment). Units in the names.
struct DepthNoiseConfig {
  bool enabled = true;                    ///< false: the noise-free depth image
  double sigma_constant_m = 0.0008;       ///< a in sigma(z) = a + b z^2 [m]
  double sigma_quadratic_per_m = 0.0012;  ///< b in sigma(z) = a + b z^2 [1/m]
  double grazing_start_deg = 70.0;        ///< incidence angle where grazing dropout starts [deg]
  double grazing_full_deg = 85.0;         ///< incidence angle beyond which nothing returns [deg]
  double random_dropout_probability = 0.005;  ///< chance of losing any valid pixel, in [0, 1]

  /// Throws std::invalid_argument naming `where` + the field if a value is out of range.
  void Validate(const std::string& where = "DepthNoiseConfig") const;
};

/// Everything that defines a depth camera.
struct DepthCameraConfig {
  CameraIntrinsics intrinsics;                             ///< image size, focal lengths, range
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< camera pose, OpenCV frame C
  DepthNoiseConfig noise;

  /// Throws std::invalid_argument naming `where` + the field if a value is out of range.
  void Validate(const std::string& where = "DepthCameraConfig") const;
};

/// A noise-free rendering plus what the simulator knows per pixel (for noise, tests, debugging).
struct DepthTruth {
  DepthImage depth;               ///< exact depth z_C [m], 0 where no surface is in range
  Eigen::MatrixXf cos_incidence;  ///< |cos theta| of ray vs face normal, 0 where no surface
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> labels;  ///< item index + 1, 0 none
};

/// Standard deviation sigma(z) [m] of the depth noise at depth `z_m`.
double DepthNoiseSigma(const DepthNoiseConfig& noise, double z_m);
/// Probability that a surface seen at |cos theta| = `cos_incidence` is dropped as grazing.
double GrazingDropoutProbability(const DepthNoiseConfig& noise, double cos_incidence);
/// Applies the noise model to a noise-free rendering. Pixels are visited row by row and every
/// valid pixel draws exactly three numbers from `rng`, so the same seed gives the same image.
DepthImage ApplyDepthNoise(const DepthTruth& truth, const DepthNoiseConfig& noise, Rng& rng);

/// The camera. Owns an OSMesa context (created on the first render): use one DepthCamera per
/// thread. Not copyable.
class DepthCamera {
 public:
  /// Throws std::invalid_argument if the config is invalid.
  explicit DepthCamera(const DepthCameraConfig& config);
  ~DepthCamera();
  DepthCamera(const DepthCamera&) = delete;
  DepthCamera& operator=(const DepthCamera&) = delete;

  const DepthCameraConfig& config() const { return config_; }
  /// Moves the camera (e.g. to follow a config sweep).
  void set_pose(const Eigen::Isometry3d& X_WC) { config_.X_WC = X_WC; }

  /// Renders the noise-free depth, incidence and labels of the depth-visible items.
  DepthTruth RenderTruth(const RenderScene& scene);
  /// Renders and applies the configured noise (if enabled) with draws from `rng`.
  DepthImage Render(const RenderScene& scene, Rng& rng);

 private:
  DepthCameraConfig config_;
  std::unique_ptr<GlContext> context_;
};

}  // namespace grasp::sim
