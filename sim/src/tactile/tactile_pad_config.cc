#include "grasp_sim/tactile/tactile_pad_config.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "grasp/common/error.h"

namespace grasp::sim {
namespace {

const std::set<std::string>& KnownKeys() {
  static const std::set<std::string> keys = {"name",
                                             "link",
                                             "origin_xyz",
                                             "origin_rpy",
                                             "rows",
                                             "cols",
                                             "pitch_m",
                                             "layer_thickness_m",
                                             "skin_depth_m",
                                             "pressure_exponent",
                                             "noise_stddev_counts",
                                             "deadband_counts",
                                             "bits",
                                             "saturation_pressure_pa"};
  return keys;
}

// Reads one pad entry; `where` is "<source>: pad '<name>'" for error messages.
class PadReader {
 public:
  PadReader(const YAML::Node& node, std::string where) : node_(node), where_(std::move(where)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& why) const {
    throw InputError(where_ + ": " + key + ": " + why);
  }

  template <typename T>
  void Read(const std::string& key, T* value) const {
    const YAML::Node v = node_[key];
    if (!v) return;
    try {
      *value = v.as<T>();
    } catch (const YAML::Exception&) {
      Fail(key, "cannot read '" + Dump(v) + "' as " + TypeName<T>());
    }
  }

  Eigen::Vector3d ReadVector3(const std::string& key) const {
    const YAML::Node v = node_[key];
    if (!v) Fail(key, "required key is missing");
    if (!v.IsSequence() || v.size() != 3) Fail(key, "expected a list of 3 numbers, got " + Dump(v));
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) {
      try {
        out[i] = v[i].as<double>();
      } catch (const YAML::Exception&) {
        Fail(key, "expected a list of 3 numbers, got " + Dump(v));
      }
      if (!std::isfinite(out[i])) Fail(key, "non-finite value in " + Dump(v));
    }
    return out;
  }

  void CheckKeys() const {
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (KnownKeys().count(key) == 0) Fail(key, "unknown key");
    }
  }

 private:
  static std::string Dump(const YAML::Node& v) {
    YAML::Emitter out;
    out << YAML::Flow << v;
    return out.c_str();
  }
  template <typename T>
  static std::string TypeName() {
    if constexpr (std::is_same_v<T, int>) return "an integer";
    if constexpr (std::is_same_v<T, double>) return "a number";
    return "a string";
  }

  YAML::Node node_;
  std::string where_;
};

// URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TactilePadConfig ParsePad(const YAML::Node& node, int index, const std::string& source) {
  if (!node.IsMap()) {
    throw InputError(source + ": pads[" + std::to_string(index) + "]: expected a map of keys");
  }
  TactilePadConfig pad;
  pad.name = "pad_" + std::to_string(index);
  PadReader(node, source + ": pads[" + std::to_string(index) + "]").Read("name", &pad.name);
  const PadReader reader(node, source + ": pad '" + pad.name + "'");
  reader.CheckKeys();
  if (!node["link"]) reader.Fail("link", "required key is missing");
  reader.Read("link", &pad.link);
  pad.X_LP.setIdentity();
  pad.X_LP.translation() = reader.ReadVector3("origin_xyz");
  pad.X_LP.linear() = RotationFromRpy(reader.ReadVector3("origin_rpy"));
  reader.Read("rows", &pad.rows);
  reader.Read("cols", &pad.cols);
  reader.Read("pitch_m", &pad.pitch_m);
  reader.Read("layer_thickness_m", &pad.layer_thickness_m);
  pad.skin_depth_m = pad.layer_thickness_m;  // a rigid collider under the layer by default
  reader.Read("skin_depth_m", &pad.skin_depth_m);
  reader.Read("pressure_exponent", &pad.pressure_exponent);
  reader.Read("noise_stddev_counts", &pad.noise_stddev_counts);
  reader.Read("deadband_counts", &pad.deadband_counts);
  reader.Read("bits", &pad.bits);
  reader.Read("saturation_pressure_pa", &pad.saturation_pressure_pa);
  pad.Validate(source);
  return pad;
}

}  // namespace

Eigen::Vector3d TactilePadConfig::p_PT(int r, int c) const {
  return {(c - 0.5 * (cols - 1)) * pitch_m, (r - 0.5 * (rows - 1)) * pitch_m, 0.0};
}

void TactilePadConfig::Validate(const std::string& context) const {
  const std::string where = context + ": pad '" + name + "': ";
  auto fail = [&](const std::string& key, double value, const std::string& why) {
    std::ostringstream msg;
    msg << where << key << " = " << value << ": " << why;
    throw InputError(msg.str());
  };
  auto positive = [&](const std::string& key, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) fail(key, value, "must be positive and finite");
  };
  if (name.empty()) throw InputError(context + ": pad with an empty name");
  if (link.empty()) throw InputError(where + "link: must name a URDF link");
  if (!X_LP.matrix().allFinite()) throw InputError(where + "origin: non-finite pose");
  if (rows < 1 || rows > 256) fail("rows", rows, "must be in [1, 256]");
  if (cols < 1 || cols > 256) fail("cols", cols, "must be in [1, 256]");
  positive("pitch_m", pitch_m);
  if (!(layer_thickness_m >= 0.0 && layer_thickness_m < 0.05)) {
    fail("layer_thickness_m", layer_thickness_m, "must be in [0, 0.05)");
  }
  if (!(skin_depth_m >= 0.0 && skin_depth_m < 0.05)) {
    fail("skin_depth_m", skin_depth_m, "must be in [0, 0.05)");
  }
  if (!(layer_thickness_m + skin_depth_m > 0.0)) {
    fail("layer_thickness_m", layer_thickness_m, "layer_thickness_m + skin_depth_m must be > 0");
  }
  positive("saturation_pressure_pa", saturation_pressure_pa);
  if (!(pressure_exponent >= 0.5 && pressure_exponent <= 4.0)) {
    fail("pressure_exponent", pressure_exponent, "must be in [0.5, 4]");
  }
  if (bits < 1 || bits > 16) fail("bits", bits, "must be in [1, 16]");
  if (!(noise_stddev_counts >= 0.0) || !std::isfinite(noise_stddev_counts)) {
    fail("noise_stddev_counts", noise_stddev_counts, "must be >= 0 and finite");
  }
  if (!(deadband_counts >= 0.0 && deadband_counts < max_count())) {
    fail("deadband_counts", deadband_counts, "must be in [0, 2^bits - 1)");
  }
}

std::vector<TactilePadConfig> ParseTactilePadConfigs(std::string_view yaml_text,
                                                     const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": malformed YAML: " + e.what());
  }
  const YAML::Node pads = root.IsMap() ? root["pads"] : YAML::Node();
  if (!pads) throw InputError(source + ": pads: required list is missing");
  if (!pads.IsSequence() || pads.size() == 0) {
    throw InputError(source + ": pads: expected a non-empty list of pads");
  }
  std::vector<TactilePadConfig> out;
  std::set<std::string> names;
  for (std::size_t i = 0; i < pads.size(); ++i) {
    out.push_back(ParsePad(pads[i], static_cast<int>(i), source));
    if (!names.insert(out.back().name).second) {
      throw InputError(source + ": pad '" + out.back().name + "': name: duplicate pad name");
    }
  }
  return out;
}

std::vector<TactilePadConfig> LoadTactilePadConfigs(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the hand asset file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseTactilePadConfigs(text.str(), file.string());
}

}  // namespace grasp::sim
