#include "grasp_sim/render/camera_config.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "grasp/common/error.h"
#include "grasp_sim/common/yaml_map.h"
#include "grasp_sim/render/camera_pose.h"

namespace grasp::sim {
namespace {

CameraIntrinsics ReadIntrinsics(YamlMap f) {
  CameraIntrinsics k;
  k.width = f.Get<int>("width");
  k.height = f.Get<int>("height");
  k.fx = f.Get<double>("fx");
  k.fy = f.Get<double>("fy");
  k.cx = f.Get<double>("cx");
  k.cy = f.Get<double>("cy");
  k.near_m = f.Get<double>("near_m");
  k.far_m = f.Get<double>("far_m");
  f.RejectUnknownKeys();
  return k;
}

Eigen::Isometry3d ReadPose(YamlMap f) {
  const Eigen::Vector3d target = f.GetVector3("target_m");
  const double distance = f.Get<double>("distance_m");
  if (!(distance > 0.0) || !std::isfinite(distance)) f.Fail("distance_m", "must be > 0");
  const double deg = std::numbers::pi / 180.0;
  const double elevation = f.Get<double>("elevation_deg");
  if (!(std::abs(elevation) < 90.0)) f.Fail("elevation_deg", "must be in (-90, 90)");
  const double azimuth = f.Get<double>("azimuth_deg");
  f.RejectUnknownKeys();
  // Values each valid alone can still give no pose: an elevation within rounding of 90 degrees
  // looks along the up vector, a distance below the target's rounding puts the eye on it.
  try {
    return LookAt(OrbitEye(target, distance, azimuth * deg, elevation * deg), target);
  } catch (const std::invalid_argument& e) {
    throw InputError(f.source() + ": '" + f.path() + "' gives no camera pose (" + e.what() + ")");
  }
}

DepthCameraConfig ReadDepth(YamlMap f) {
  DepthCameraConfig c;
  c.intrinsics = ReadIntrinsics(f.Map("intrinsics"));
  c.X_WC = ReadPose(f.Map("pose"));
  YamlMap n = f.Map("noise");
  c.noise.enabled = n.Get<bool>("enabled");
  c.noise.sigma_constant_m = n.Get<double>("sigma_constant_m");
  c.noise.sigma_quadratic_per_m = n.Get<double>("sigma_quadratic_per_m");
  c.noise.grazing_start_deg = n.Get<double>("grazing_start_deg");
  c.noise.grazing_full_deg = n.Get<double>("grazing_full_deg");
  c.noise.random_dropout_probability = n.Get<double>("random_dropout_probability");
  n.RejectUnknownKeys();
  f.RejectUnknownKeys();
  return c;
}

ColorCameraConfig ReadColour(YamlMap f) {
  ColorCameraConfig c;
  c.intrinsics = ReadIntrinsics(f.Map("intrinsics"));
  c.X_WC = ReadPose(f.Map("pose"));
  c.supersampling = f.Get<int>("supersampling");
  c.background_rgb = f.GetVector3("background_rgb");
  c.ambient_rgb = f.GetVector3("ambient_rgb");
  c.lights.clear();
  for (YamlMap light : f.MapList("lights", /*non_empty=*/false)) {
    c.lights.push_back({light.GetVector3("direction"), light.GetVector3("rgb")});
    light.RejectUnknownKeys();
  }
  f.RejectUnknownKeys();
  return c;
}

}  // namespace

CameraConfig LoadCameraConfig(const std::filesystem::path& file) {
  YamlMap root = YamlMap::LoadFile(file);
  CameraConfig config;
  try {
    config.depth = ReadDepth(root.Map("depth_camera"));
    config.colour = ReadColour(root.Map("colour_camera"));
    root.RejectUnknownKeys();
    config.depth.Validate(file.string() + ": depth_camera");
    config.colour.Validate(file.string() + ": colour_camera");
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  return config;
}

}  // namespace grasp::sim
