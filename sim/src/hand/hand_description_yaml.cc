// LoadHandDescription: the hand YAML (actuator, pads) on top of its URDF.
#include <cmath>
#include <sstream>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp_sim/common/yaml_map.h"
#include "grasp_sim/hand/urdf_hand_loader.h"

namespace grasp::sim {
namespace {

ActuatorSpec ReadActuator(YamlMap node, const HandDescription& hand,
                          const std::filesystem::path& file) {
  ActuatorSpec a;
  const auto joint = node.Get<std::string>("joint");
  a.joint = hand.FindJoint(joint);
  if (a.joint < 0)
    throw InputError(file.string() + ": actuator.joint '" + joint + "' is not a joint of the URDF");
  if (hand.joints[static_cast<size_t>(a.joint)].mimic_leader >= 0) {
    throw InputError(file.string() + ": actuator.joint '" + joint + "' is a <mimic> follower");
  }
  a.closing_speed_rad_s = node.GetPositive("closing_speed_rad_s");
  a.opening_speed_rad_s = node.GetPositive("opening_speed_rad_s");
  a.force_limit_n = node.GetPositive("force_limit_n");
  a.lever_arm_m = node.GetPositive("lever_arm_m");
  a.stall_speed_rad_s = node.GetPositive("stall_speed_rad_s");
  a.stall_time_s = node.GetPositive("stall_time_s");
  a.position_gain = node.GetPositive("position_gain");
  a.open_position_rad = node.Get<double>("open_position_rad");
  a.closed_position_rad = node.Get<double>("closed_position_rad");
  node.RejectUnknownKeys();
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

// The pad's mount; its other keys (the taxel layout, ...) are the tactile pad config's
// (LoadTactilePadConfigs), which also rejects unknown ones.
PadMount ReadPad(YamlMap node, const HandDescription& hand) {
  PadMount pad;
  pad.name = node.Get<std::string>("name");
  const auto link = node.Get<std::string>("link");
  pad.link = hand.FindLink(link);
  if (pad.link < 0) node.Fail("link", "'" + link + "' is not a link of the URDF");
  const Eigen::Vector3d rpy = node.GetVector3("origin_rpy");
  pad.X_LP.translation() = node.GetVector3("origin_xyz");
  pad.X_LP.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  return pad;
}

}  // namespace

HandDescription LoadHandDescription(const std::filesystem::path& yaml_file) {
  YamlMap root = YamlMap::LoadFile(yaml_file);
  const std::filesystem::path urdf = yaml_file.parent_path() / root.Get<std::string>("urdf");
  HandDescription hand = ParseHandUrdf(ReadWholeFile(urdf), urdf.string());
  hand.urdf_file = urdf;
  hand.actuator = ReadActuator(root.Map("actuator"), hand, yaml_file);
  for (YamlMap pad : root.MapList("pads")) hand.pads.push_back(ReadPad(pad, hand));
  hand.link_friction = root.GetOr<double>("link_friction", 1.0);
  if (!(hand.link_friction >= 0))
    throw InputError(yaml_file.string() + ": link_friction must be >= 0");
  root.RejectUnknownKeys();
  return hand;
}

}  // namespace grasp::sim
