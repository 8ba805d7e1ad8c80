#pragma once
/// @file
/// The colour renderer: the scene's meshes with their colours and textures, lit by an ambient
/// term and directional lights (fixed-function Gouraud shading), anti-aliased by supersampling,
/// off-screen on OSMesa.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/perception/depth_image.h"
#include "grasp_sim/render/render_scene.h"
#include "grasp_sim/render/rgb_image.h"

namespace grasp::sim {

/// A light at infinity.
struct DirectionalLight {
  Eigen::Vector3d direction_W{0, 0, 1};  ///< from the scene toward the light (need not be unit)
  Eigen::Vector3d rgb{0.6, 0.6, 0.6};    ///< diffuse intensity per channel, in [0, 1]
};

/// Everything that defines a colour view. The image pixel (u, v) follows the same pinhole model
/// (OpenCV frame C) as the depth camera, so equal configs give pixel-aligned images.
struct ColorCameraConfig {
  CameraIntrinsics intrinsics;                             ///< output size and pinhole model
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< camera pose
  int supersampling = 3;  ///< render at s x the size and box-filter down (1 = no anti-aliasing)
  Eigen::Vector3d background_rgb{0.93, 0.94, 0.96};  ///< where no item is seen
  Eigen::Vector3d ambient_rgb{0.35, 0.35, 0.35};     ///< light reaching every surface
  std::vector<DirectionalLight> lights{
      {Eigen::Vector3d(-0.4, -0.3, 1.0), Eigen::Vector3d(0.55, 0.55, 0.55)},  // key, above
      {Eigen::Vector3d(-1.0, 0.6, 0.3), Eigen::Vector3d(0.25, 0.25, 0.28)}};  // fill, side

  /// Throws std::invalid_argument naming `where` + the field if a value is out of range
  /// (sizes, focal lengths, range, supersampling in [1, 8], colours in [0, 1], at most 8 lights).
  void Validate(const std::string& where = "ColorCameraConfig") const;
};

/// Renders colour images. Owns an OSMesa context and a texture cache keyed by file path (a
/// texture is read once per Renderer); use one Renderer per thread.
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders `scene` (every item). Items hidden from the depth camera are annotations: they are
  /// drawn last, on top of the others.
  /// Throws std::invalid_argument for a bad config, InputError naming the item and file if a
  /// texture cannot be read.
  RgbImage Render(const RenderScene& scene, const ColorCameraConfig& camera);

  /// Number of textures loaded so far.
  int num_cached_textures() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grasp::sim
