#include "grasp_sim/tactile/tactile_pad_config.h"

#include <cmath>
#include <set>
#include <sstream>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp_sim/common/rpy.h"
#include "grasp_sim/common/yaml_map.h"

namespace grasp::sim {
namespace {

TactilePadConfig ParsePad(YamlMap node, int index) {
  TactilePadConfig pad;
  pad.name = node.GetOr<std::string>("name", "pad_" + std::to_string(index));
  pad.link = node.Get<std::string>("link");
  pad.X_LP.setIdentity();
  pad.X_LP.translation() = node.GetVector3("origin_xyz");
  pad.X_LP.linear() = RotationFromRpy(node.GetVector3("origin_rpy"));
  node.Read("rows", pad.rows);
  node.Read("cols", pad.cols);
  node.Read("pitch_m", pad.pitch_m);
  node.Read("layer_thickness_m", pad.layer_thickness_m);
  pad.skin_depth_m = pad.layer_thickness_m;  // a rigid collider under the layer by default
  node.Read("skin_depth_m", pad.skin_depth_m);
  node.Read("pressure_exponent", pad.pressure_exponent);
  node.Read("noise_stddev_counts", pad.noise_stddev_counts);
  node.Read("deadband_counts", pad.deadband_counts);
  node.Read("bits", pad.bits);
  node.Read("saturation_pressure_pa", pad.saturation_pressure_pa);
  node.RejectUnknownKeys();
  pad.Validate(node.source());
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
  // The hand YAML's other keys (urdf, actuator, ...) are LoadHandDescription's to check; the
  // keys of every pad entry are checked here.
  YamlMap root = YamlMap::Parse(yaml_text, source);
  std::vector<TactilePadConfig> out;
  std::set<std::string> names;
  std::vector<YamlMap> pads = root.MapList("pads");
  for (std::size_t i = 0; i < pads.size(); ++i) {
    out.push_back(ParsePad(pads[i], static_cast<int>(i)));
    if (!names.insert(out.back().name).second) {
      throw InputError(source + ": pad '" + out.back().name + "': name: duplicate pad name");
    }
  }
  return out;
}

std::vector<TactilePadConfig> LoadTactilePadConfigs(const std::filesystem::path& file) {
  return ParseTactilePadConfigs(ReadWholeFile(file), file.string());
}

}  // namespace grasp::sim
