// LoadHandDescription: the hand YAML (actuator, pads) on top of its URDF.
#include <cmath>
#include <sstream>

#include "common/yaml_fields.h"
#include "grasp/common/atomic_file.h"
#include "grasp_sim/hand/urdf_hand_loader.h"

namespace grasp::sim {
namespace {

using internal::Field;
using internal::FieldOr;
using internal::PositiveField;

ActuatorSpec ReadActuator(const YAML::Node& node, const HandDescription& hand,
                          const std::filesystem::path& file) {
  ActuatorSpec a;
  const auto joint = Field<std::string>(node, "joint", file, "actuator");
  a.joint = hand.FindJoint(joint);
  if (a.joint < 0)
    throw InputError(file.string() + ": actuator.joint '" + joint + "' is not a joint of the URDF");
  if (hand.joints[static_cast<size_t>(a.joint)].mimic_leader >= 0) {
    throw InputError(file.string() + ": actuator.joint '" + joint + "' is a <mimic> follower");
  }
  a.closing_speed_rad_s = PositiveField(node, "closing_speed_rad_s", file, "actuator");
  a.opening_speed_rad_s = PositiveField(node, "opening_speed_rad_s", file, "actuator");
  a.force_limit_n = PositiveField(node, "force_limit_n", file, "actuator");
  a.lever_arm_m = PositiveField(node, "lever_arm_m", file, "actuator");
  a.stall_speed_rad_s = PositiveField(node, "stall_speed_rad_s", file, "actuator");
  a.stall_time_s = PositiveField(node, "stall_time_s", file, "actuator");
  a.position_gain = PositiveField(node, "position_gain", file, "actuator");
  a.open_position_rad = Field<double>(node, "open_position_rad", file, "actuator");
  a.closed_position_rad = Field<double>(node, "closed_position_rad", file, "actuator");
  const HandJoint& j = hand.joints[static_cast<size_t>(a.joint)];
  if (!(j.lower_rad <= a.open_position_rad && a.open_position_rad < a.closed_position_rad &&
        a.closed_position_rad <= j.upper_rad)) {
    throw InputError(
        file.string() +
        ": actuator open/closed positions must satisfy lower <= open < closed <= upper");
  }
  if (a.max_torque_n_m() > j.effort_n_m) {
    std::ostringstream os;
    os << file.string()
       << ": actuator torque 2 * force_limit_n * lever_arm_m = " << a.max_torque_n_m()
       << " N m exceeds the URDF effort limit " << j.effort_n_m << " of '" << j.name << "'";
    throw InputError(os.str());
  }
  return a;
}

Eigen::Vector3d Vec3(const YAML::Node& node, const std::string& key,
                     const std::filesystem::path& file, const std::string& path) {
  const auto v = Field<std::vector<double>>(node, key, file, path);
  if (v.size() != 3)
    throw InputError(file.string() + ": field '" + path + "." + key + "' needs 3 numbers");
  return {v[0], v[1], v[2]};
}

PadMount ReadPad(const YAML::Node& node, const HandDescription& hand,
                 const std::filesystem::path& file, int k) {
  const std::string path = "pads[" + std::to_string(k) + "]";
  PadMount pad;
  pad.name = Field<std::string>(node, "name", file, path);
  const auto link = Field<std::string>(node, "link", file, path);
  pad.link = hand.FindLink(link);
  if (pad.link < 0)
    throw InputError(file.string() + ": " + path + ".link '" + link +
                     "' is not a link of the URDF");
  const Eigen::Vector3d rpy = Vec3(node, "origin_rpy", file, path);
  pad.X_LP.translation() = Vec3(node, "origin_xyz", file, path);
  pad.X_LP.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  return pad;
}

}  // namespace

HandDescription LoadHandDescription(const std::filesystem::path& yaml_file) {
  const YAML::Node root = internal::LoadYamlFile(yaml_file);
  const std::filesystem::path urdf =
      yaml_file.parent_path() / Field<std::string>(root, "urdf", yaml_file, "");
  HandDescription hand = ParseHandUrdf(ReadWholeFile(urdf), urdf.string());
  hand.urdf_file = urdf;
  hand.actuator = ReadActuator(root["actuator"], hand, yaml_file);
  const YAML::Node pads = root["pads"];
  if (!pads || !pads.IsSequence() || pads.size() == 0)
    throw InputError(yaml_file.string() + ": missing list 'pads'");
  for (size_t k = 0; k < pads.size(); ++k)
    hand.pads.push_back(ReadPad(pads[k], hand, yaml_file, static_cast<int>(k)));
  hand.link_friction = FieldOr<double>(root, "link_friction", yaml_file, "", 1.0);
  if (!(hand.link_friction >= 0))
    throw InputError(yaml_file.string() + ": link_friction must be >= 0");
  return hand;
}

}  // namespace grasp::sim
