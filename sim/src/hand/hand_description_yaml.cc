// LoadHandDescription: the hand YAML (actuator, pads) on top of its URDF.
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/yaml_fields.h"
#include "grasp_sim/hand/urdf_hand_loader.h"

namespace grasp::sim {
namespace {

using internal::Field;
using internal::FieldOr;
using internal::PositiveField;

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the URDF file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

ActuatorSpec ReadActuator(const YAML::Node& node, const HandDescription& hand,
                          const std::filesystem::path& file) {
  ActuatorSpec a;
  if (node && node.IsMap() && node["joint"]) {
    const auto joint = Field<std::string>(node, "joint", file, "actuator");
    a.joint = hand.FindJoint(joint);
    if (a.joint < 0)
      throw InputError(file.string() + ": actuator.joint '" + joint +
                       "' is not a joint of the URDF");
    if (hand.joints[static_cast<size_t>(a.joint)].mimic_leader >= 0) {
      throw InputError(file.string() + ": actuator.joint '" + joint + "' is a <mimic> follower");
    }
  }
  a.closing_speed_rad_s = PositiveField(node, "closing_speed_rad_s", file, "actuator");
  a.opening_speed_rad_s = PositiveField(node, "opening_speed_rad_s", file, "actuator");
  a.force_limit_n = PositiveField(node, "force_limit_n", file, "actuator");
  if (a.joint >= 0) a.lever_arm_m = PositiveField(node, "lever_arm_m", file, "actuator");
  a.stall_speed_rad_s = PositiveField(node, "stall_speed_rad_s", file, "actuator");
  a.stall_time_s = PositiveField(node, "stall_time_s", file, "actuator");
  a.position_gain = PositiveField(node, "position_gain", file, "actuator");
  a.open_position_rad = Field<double>(node, "open_position_rad", file, "actuator");
  a.closed_position_rad = Field<double>(node, "closed_position_rad", file, "actuator");
  return a;
}

// The actuator's range must lie within the driven joint's (mimic) or every proximal joint's
// (adaptive) limits, and its torque within their effort.
void CheckActuatorRange(const HandDescription& hand, const std::filesystem::path& file) {
  const ActuatorSpec& a = hand.actuator;
  std::vector<int> driven;
  if (a.joint >= 0) driven.push_back(a.joint);
  for (const AdaptiveFinger& f : hand.fingers) driven.push_back(f.proximal_joint);
  for (int k : driven) {
    const HandJoint& j = hand.joints[static_cast<size_t>(k)];
    if (!(j.lower_rad <= a.open_position_rad && a.open_position_rad < a.closed_position_rad &&
          a.closed_position_rad <= j.upper_rad)) {
      throw InputError(file.string() +
                       ": actuator open/closed positions must satisfy lower <= "
                       "open < closed <= upper of joint '" +
                       j.name + "'");
    }
    const double torque = hand.adaptive() ? a.force_limit_n * a.lever_arm_m : a.max_torque_n_m();
    if (torque > j.effort_n_m) {
      std::ostringstream os;
      os << file.string() << ": actuator torque " << torque
         << " N m (from force_limit_n) exceeds the URDF effort limit " << j.effort_n_m << " of '"
         << j.name << "'";
      throw InputError(os.str());
    }
  }
}

int JointByName(const YAML::Node& node, const std::string& key, const HandDescription& hand,
                const std::filesystem::path& file, const std::string& path) {
  const auto name = Field<std::string>(node, key, file, path);
  const int k = hand.FindJoint(name);
  if (k < 0)
    throw InputError(file.string() + ": " + path + "." + key + " '" + name +
                     "' is not a joint of the URDF");
  if (hand.joints[static_cast<size_t>(k)].mimic_leader >= 0)
    throw InputError(file.string() + ": " + path + "." + key + " '" + name +
                     "' is a <mimic> follower");
  return k;
}

// `fingers:` (adaptive hands): each a proximal joint on the palm and a distal joint on it, about
// parallel axes.
std::vector<AdaptiveFinger> ReadFingers(const YAML::Node& node, const HandDescription& hand,
                                        const std::filesystem::path& file) {
  std::vector<AdaptiveFinger> fingers;
  if (!node) return fingers;
  if (!node.IsSequence() || node.size() == 0)
    throw InputError(file.string() + ": 'fingers' must be a non-empty list");
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string path = "fingers[" + std::to_string(i) + "]";
    AdaptiveFinger f;
    f.proximal_joint = JointByName(node[i], "proximal_joint", hand, file, path);
    f.distal_joint = JointByName(node[i], "distal_joint", hand, file, path);
    const HandJoint& p = hand.joints[static_cast<size_t>(f.proximal_joint)];
    const HandJoint& d = hand.joints[static_cast<size_t>(f.distal_joint)];
    if (p.parent_link != 0 || d.parent_link != p.child_link) {
      throw InputError(file.string() + ": " + path + ": '" + d.name +
                       "' must join the child link of '" + p.name + "', which joins the palm");
    }
    // theta = q_p + q_d is the distal tilt only when both axes are the same direction in the
    // proximal link frame (1e-9: axes are parsed from decimal text).
    const Eigen::Vector3d axis_d_in_p = d.X_PJ.linear() * d.axis_J;
    if ((axis_d_in_p - p.axis_J).norm() > 1e-9) {
      throw InputError(file.string() + ": " + path + ": the axes of '" + p.name + "' and '" +
                       d.name + "' must be parallel and of the same sense");
    }
    fingers.push_back(f);
  }
  return fingers;
}

FingerMechanism ReadMechanism(const YAML::Node& node, const std::filesystem::path& file) {
  const std::string s = "finger_mechanism";
  if (!node || !node.IsMap()) throw InputError(file.string() + ": missing section '" + s + "'");
  FingerMechanism m;
  m.transmission_ratio = PositiveField(node, "transmission_ratio", file, s);
  m.spring_rate_n_m_rad = PositiveField(node, "spring_rate_n_m_per_deg", file, s) * 180.0 / M_PI;
  m.spring_preload_rad = Field<double>(node, "spring_preload_deg", file, s) * M_PI / 180.0;
  if (!(m.spring_preload_rad >= 0.0) || !std::isfinite(m.spring_preload_rad))
    throw InputError(file.string() + ": field '" + s + ".spring_preload_deg' must be >= 0");
  m.max_curl_rad = PositiveField(node, "max_curl_rad", file, s);
  return m;
}

SkinSpec ReadSkin(const YAML::Node& node, const std::filesystem::path& file) {
  SkinSpec skin;
  if (!node) return skin;
  const std::string s = "skin";
  skin.enabled = true;
  skin.contact_stiffness_n_m = PositiveField(node, "contact_stiffness_n_m", file, s);
  skin.contact_damping_n_s_m = PositiveField(node, "contact_damping_n_s_m", file, s);
  const auto axes = Field<std::vector<double>>(node, "patch_semi_axes_m", file, s);
  if (axes.size() != 2 || !(axes[0] > 0) || !(axes[1] > 0) || !std::isfinite(axes[0] * axes[1]))
    throw InputError(file.string() + ": field 'skin.patch_semi_axes_m' needs 2 positive numbers");
  skin.patch_semi_axis_a_m = axes[0];
  skin.patch_semi_axis_b_m = axes[1];
  return skin;
}

// Every joint must be moved by something: the actuator, a <mimic> leader, or an adaptive
// finger's transmission (proximal) or spring (distal). A joint left out would swing freely.
void CheckEveryJointIsMoved(const HandDescription& hand, const std::filesystem::path& file) {
  if ((hand.actuator.joint >= 0) == hand.adaptive()) {
    throw InputError(file.string() + (hand.adaptive()
                                          ? ": a hand with 'fingers' takes no 'actuator.joint'"
                                          : ": 'actuator.joint' or a 'fingers' list is needed"));
  }
  std::vector<int> claimed(hand.joints.size(), 0);
  if (hand.actuator.joint >= 0) ++claimed[static_cast<size_t>(hand.actuator.joint)];
  for (const AdaptiveFinger& f : hand.fingers) {
    ++claimed[static_cast<size_t>(f.proximal_joint)];
    ++claimed[static_cast<size_t>(f.distal_joint)];
  }
  for (size_t k = 0; k < hand.joints.size(); ++k) {
    const HandJoint& j = hand.joints[k];
    if (j.mimic_leader >= 0) ++claimed[k];
    if (claimed[k] == 0) {
      throw InputError(file.string() + ": joint '" + j.name +
                       "' is neither driven (actuator.joint, a finger's proximal_joint), coupled "
                       "(<mimic>) nor sprung (a finger's distal_joint)");
    }
    if (claimed[k] > 1)
      throw InputError(file.string() + ": joint '" + j.name + "' is claimed more than once");
  }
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
  HandDescription hand = ParseHandUrdf(ReadText(urdf), urdf.string());
  hand.urdf_file = urdf;
  hand.actuator = ReadActuator(root["actuator"], hand, yaml_file);
  hand.fingers = ReadFingers(root["fingers"], hand, yaml_file);
  if (hand.adaptive()) {
    hand.mechanism = ReadMechanism(root["finger_mechanism"], yaml_file);
    hand.actuator.lever_arm_m = hand.ProximalLength(0);
  }
  CheckEveryJointIsMoved(hand, yaml_file);
  CheckActuatorRange(hand, yaml_file);
  hand.skin = ReadSkin(root["skin"], yaml_file);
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
