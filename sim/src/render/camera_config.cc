#include "grasp_sim/render/camera_config.h"

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <type_traits>

#include <yaml-cpp/yaml.h>

#include "grasp/common/error.h"
#include "grasp_sim/render/camera_pose.h"

namespace grasp::sim {
namespace {

// A YAML node with its dotted path and the file, for messages.
struct Field {
  YAML::Node node;
  std::string path;
  const std::string& file;

  [[noreturn]] void Fail(const std::string& problem) const {
    throw InputError(file + ": " + path + ": " + problem);
  }
  Field Child(const std::string& key, const std::set<std::string>& allowed = {}) const {
    if (!node.IsMap()) Fail("expected a mapping");
    const YAML::Node child = node[key];
    if (!child) Fail("missing field '" + key + "'");
    Field f{child, path.empty() ? key : path + "." + key, file};
    if (!allowed.empty()) f.OnlyKeys(allowed);
    return f;
  }
  void OnlyKeys(const std::set<std::string>& allowed) const {
    if (!node.IsMap()) Fail("expected a mapping");
    for (const auto& entry : node) {
      // A complex key ("? [a, b]: 1") would make as<std::string>() throw a YAML exception.
      if (!entry.first.IsScalar()) Fail("a key is not a plain name");
      const auto key = entry.first.Scalar();
      if (!allowed.contains(key)) Fail("unknown field '" + key + "'");
    }
  }
  template <typename T>
  T As() const {
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      const char* kind = std::is_same_v<T, bool> ? "boolean"
                         : std::is_integral_v<T> ? "integer"
                                                 : "number";
      Fail(std::string("expected a ") + kind + ", got '" +
           (node.IsScalar() ? node.Scalar() : std::string("non-scalar")) + "'");
    }
  }
  Eigen::Vector3d Vector3() const {
    if (!node.IsSequence() || node.size() != 3) Fail("expected a list of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      v[i] = Field{node[static_cast<std::size_t>(i)], path + "[" + std::to_string(i) + "]", file}
                 .As<double>();
    }
    return v;
  }
};

CameraIntrinsics ReadIntrinsics(const Field& f) {
  f.OnlyKeys({"width", "height", "fx", "fy", "cx", "cy", "near_m", "far_m"});
  CameraIntrinsics k;
  k.width = f.Child("width").As<int>();
  k.height = f.Child("height").As<int>();
  k.fx = f.Child("fx").As<double>();
  k.fy = f.Child("fy").As<double>();
  k.cx = f.Child("cx").As<double>();
  k.cy = f.Child("cy").As<double>();
  k.near_m = f.Child("near_m").As<double>();
  k.far_m = f.Child("far_m").As<double>();
  return k;
}

Eigen::Isometry3d ReadPose(const Field& f) {
  f.OnlyKeys({"target_m", "distance_m", "azimuth_deg", "elevation_deg"});
  const Eigen::Vector3d target = f.Child("target_m").Vector3();
  const double distance = f.Child("distance_m").As<double>();
  if (!(distance > 0.0) || !std::isfinite(distance)) f.Fail("distance_m must be > 0");
  const double deg = std::numbers::pi / 180.0;
  const double elevation = f.Child("elevation_deg").As<double>();
  if (!(std::abs(elevation) < 90.0)) f.Fail("elevation_deg must be in (-90, 90)");
  return LookAt(
      OrbitEye(target, distance, f.Child("azimuth_deg").As<double>() * deg, elevation * deg),
      target);
}

DepthCameraConfig ReadDepth(const Field& f) {
  f.OnlyKeys({"intrinsics", "pose", "noise"});
  DepthCameraConfig c;
  c.intrinsics = ReadIntrinsics(f.Child("intrinsics"));
  c.X_WC = ReadPose(f.Child("pose"));
  const Field n =
      f.Child("noise", {"enabled", "sigma_constant_m", "sigma_quadratic_per_m", "grazing_start_deg",
                        "grazing_full_deg", "random_dropout_probability"});
  c.noise.enabled = n.Child("enabled").As<bool>();
  c.noise.sigma_constant_m = n.Child("sigma_constant_m").As<double>();
  c.noise.sigma_quadratic_per_m = n.Child("sigma_quadratic_per_m").As<double>();
  c.noise.grazing_start_deg = n.Child("grazing_start_deg").As<double>();
  c.noise.grazing_full_deg = n.Child("grazing_full_deg").As<double>();
  c.noise.random_dropout_probability = n.Child("random_dropout_probability").As<double>();
  return c;
}

ColorCameraConfig ReadColour(const Field& f) {
  f.OnlyKeys({"intrinsics", "pose", "supersampling", "background_rgb", "ambient_rgb", "lights"});
  ColorCameraConfig c;
  c.intrinsics = ReadIntrinsics(f.Child("intrinsics"));
  c.X_WC = ReadPose(f.Child("pose"));
  c.supersampling = f.Child("supersampling").As<int>();
  c.background_rgb = f.Child("background_rgb").Vector3();
  c.ambient_rgb = f.Child("ambient_rgb").Vector3();
  const Field lights = f.Child("lights");
  if (!lights.node.IsSequence()) lights.Fail("expected a list of lights");
  c.lights.clear();
  for (std::size_t i = 0; i < lights.node.size(); ++i) {
    const Field light{lights.node[i], lights.path + "[" + std::to_string(i) + "]", f.file};
    light.OnlyKeys({"direction", "rgb"});
    c.lights.push_back({light.Child("direction").Vector3(), light.Child("rgb").Vector3()});
  }
  return c;
}

}  // namespace

CameraConfig LoadCameraConfig(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(name + ": camera config not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(name);
  } catch (const YAML::Exception& e) {
    throw InputError(name + ": invalid YAML: " + e.what());
  }
  const Field top{root, "", name};
  top.OnlyKeys({"depth_camera", "colour_camera"});
  CameraConfig config;
  try {
    config.depth = ReadDepth(top.Child("depth_camera"));
    config.colour = ReadColour(top.Child("colour_camera"));
    config.depth.Validate(name + ": depth_camera");
    config.colour.Validate(name + ": colour_camera");
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  return config;
}

}  // namespace grasp::sim
