#pragma once
/// @file
/// Reads the camera config file (assets/configs/camera.yaml documents every field): the depth
/// camera the planner sees the scene with and the colour camera snapshots are rendered with.

#include <filesystem>

#include "grasp_sim/render/depth_camera.h"
#include "grasp_sim/render/renderer.h"

namespace grasp::sim {

/// Both cameras of a config file.
struct CameraConfig {
  DepthCameraConfig depth;
  ColorCameraConfig colour;
};

/// Loads and validates `file`. Throws InputError naming the file and the field (e.g.
/// "camera.yaml: depth_camera.intrinsics.fx: expected a number, got 'abc'") for a missing file,
/// bad YAML, a missing or unknown field, or a value out of range.
CameraConfig LoadCameraConfig(const std::filesystem::path& file);

}  // namespace grasp::sim
