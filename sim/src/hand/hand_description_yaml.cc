// LoadHandDescription: the hand YAML (actuator, adaptive fingers, skin, pads) on top of its URDF.
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <vector>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp_sim/common/rpy.h"
#include "grasp_sim/common/yaml_map.h"
#include "grasp_sim/hand/urdf_hand_loader.h"
#include "grasp_sim/objects/decomposition_cache.h"
#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/objects/mesh_loading.h"

namespace grasp::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// A joint of the URDF named by `key`, not a <mimic> follower.
int JointByName(YamlMap& node, const std::string& key, const HandDescription& hand) {
  const auto name = node.Get<std::string>(key);
  const int k = hand.FindJoint(name);
  if (k < 0) node.Fail(key, "'" + name + "' is not a joint of the URDF");
  if (hand.joints[static_cast<size_t>(k)].mimic_leader >= 0) {
    node.Fail(key, "'" + name + "' is a <mimic> follower");
  }
  return k;
}

// `actuator:`. Its `joint` is the driven joint of a mimic hand; an adaptive hand (with
// `fingers:`) drives its fingers' transmissions instead and takes no `joint` nor `lever_arm_m`
// (the proximal length comes from the URDF). A prismatic driven joint's positions and speeds are
// in metres (`open_position_m`, `closing_speed_m_s`, ...) and its force is the joint's own: it
// takes no `lever_arm_m`.
ActuatorSpec ReadActuator(YamlMap node, const HandDescription& hand) {
  ActuatorSpec a;
  if (node.Has("joint")) a.joint = JointByName(node, "joint", hand);
  const bool prismatic = a.joint >= 0 && hand.joints[static_cast<size_t>(a.joint)].prismatic();
  const std::string position = prismatic ? "_m" : "_rad", speed = prismatic ? "_m_s" : "_rad_s";
  a.closing_speed_rad_s = node.GetPositive("closing_speed" + speed);
  a.opening_speed_rad_s = node.GetPositive("opening_speed" + speed);
  a.force_limit_n = node.GetPositive("force_limit_n");
  if (a.joint >= 0) a.lever_arm_m = prismatic ? 1.0 : node.GetPositive("lever_arm_m");
  a.stall_speed_rad_s = node.GetPositive("stall_speed" + speed);
  a.stall_time_s = node.GetPositive("stall_time_s");
  a.position_gain = node.GetPositive("position_gain");
  a.open_position_rad = node.Get<double>("open_position" + position);
  a.closed_position_rad = node.Get<double>("closed_position" + position);
  node.RejectUnknownKeys();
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
                       ": actuator open/closed positions must satisfy lower <= open < closed <= "
                       "upper of joint '" +
                       j.name + "'");
    }
    const double torque = hand.adaptive() ? a.force_limit_n * a.lever_arm_m : a.max_torque_n_m();
    if (torque > j.effort_n_m) {
      std::ostringstream os;
      os << file.string() << ": actuator " << (j.prismatic() ? "force " : "torque ") << torque
         << (j.prismatic() ? " N" : " N m")
         << " (from force_limit_n) exceeds the URDF effort limit " << j.effort_n_m << " of '"
         << j.name << "'";
      throw InputError(os.str());
    }
  }
}

// `fingers:` (adaptive hands): each a proximal joint on the palm and a distal joint on it, about
// parallel axes.
std::vector<AdaptiveFinger> ReadFingers(YamlMap& root, const HandDescription& hand) {
  std::vector<AdaptiveFinger> fingers;
  if (!root.Has("fingers")) return fingers;
  for (YamlMap node : root.MapList("fingers")) {
    AdaptiveFinger f;
    f.proximal_joint = JointByName(node, "proximal_joint", hand);
    f.distal_joint = JointByName(node, "distal_joint", hand);
    node.RejectUnknownKeys();
    const HandJoint& p = hand.joints[static_cast<size_t>(f.proximal_joint)];
    const HandJoint& d = hand.joints[static_cast<size_t>(f.distal_joint)];
    if (p.prismatic() || d.prismatic())
      node.Fail("proximal_joint", "an adaptive finger's joints must be revolute");
    if (p.parent_link != 0 || d.parent_link != p.child_link) {
      node.Fail("distal_joint", "'" + d.name + "' must join the child link of '" + p.name +
                                    "', which joins the palm");
    }
    // theta = q_p + q_d is the distal tilt only when both axes are the same direction in the
    // proximal link frame (1e-9: axes are parsed from decimal text).
    const Eigen::Vector3d axis_d_in_p = d.X_PJ.linear() * d.axis_J;
    if ((axis_d_in_p - p.axis_J).norm() > 1e-9) {
      node.Fail("distal_joint", "the axes of '" + p.name + "' and '" + d.name +
                                    "' must be parallel and of the same sense");
    }
    fingers.push_back(f);
  }
  return fingers;
}

FingerMechanism ReadMechanism(YamlMap node) {
  FingerMechanism m;
  m.transmission_ratio = node.GetPositive("transmission_ratio");
  m.spring_rate_n_m_rad = node.GetPositive("spring_rate_n_m_per_deg") / kDegToRad;
  const double preload_deg = node.Get<double>("spring_preload_deg");
  if (!(preload_deg >= 0.0) || !std::isfinite(preload_deg)) {
    node.Fail("spring_preload_deg", "must be >= 0 and finite");
  }
  m.spring_preload_rad = preload_deg * kDegToRad;
  m.max_curl_rad = node.GetPositive("max_curl_rad");
  node.RejectUnknownKeys();
  return m;
}

SkinSpec ReadSkin(YamlMap node) {
  SkinSpec skin;
  skin.enabled = true;
  skin.contact_stiffness_n_m = node.GetPositive("contact_stiffness_n_m");
  skin.contact_damping_n_s_m = node.GetPositive("contact_damping_n_s_m");
  const auto axes = node.Get<std::vector<double>>("patch_semi_axes_m");
  if (axes.size() != 2 || !(axes[0] > 0) || !(axes[1] > 0) || !std::isfinite(axes[0] * axes[1])) {
    node.Fail("patch_semi_axes_m", "needs 2 positive numbers");
  }
  skin.patch_semi_axis_a_m = axes[0];
  skin.patch_semi_axis_b_m = axes[1];
  node.RejectUnknownKeys();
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

// `origin_xyz` and `origin_rpy` (URDF's convention, rpy.h) of `node`.
Eigen::Isometry3d ReadOrigin(YamlMap& node) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = RotationFromRpy(node.GetVector3("origin_rpy"));
  X.translation() = node.GetVector3("origin_xyz");
  return X;
}

// The pad's mount; its other keys (the taxel layout, ...) are the tactile pad config's
// (LoadTactilePadConfigs), which also rejects unknown ones.
PadMount ReadPad(YamlMap node, const HandDescription& hand) {
  PadMount pad;
  pad.name = node.Get<std::string>("name");
  const auto link = node.Get<std::string>("link");
  const LinkFrame frame = hand.FindLinkFrame(link);
  if (frame.link < 0) node.Fail("link", "'" + link + "' is not a link of the URDF");
  pad.link = frame.link;
  pad.X_LP = frame.X_LF * ReadOrigin(node);
  return pad;
}

// `palm_frame:` (optional): the hand frame H in the URDF root link's frame R, for a gripper whose
// root frame does not have z along the approach and x along the closing axis. Re-expresses the
// root link and everything posed in it in H.
void MovePalmFrame(YamlMap node, HandDescription& hand) {
  const Eigen::Isometry3d X_HR = ReadOrigin(node).inverse();
  node.RejectUnknownKeys();
  HandLink& palm = hand.links[0];
  for (HandBox& box : palm.boxes) box.X_LG = X_HR * box.X_LG;
  for (ConvexPart& part : palm.parts) part.X_OP = X_HR * part.X_OP;
  palm.p_LLcm = X_HR * palm.p_LLcm;
  palm.R_LI = X_HR.linear() * palm.R_LI;
  for (HandJoint& joint : hand.joints) {
    if (joint.parent_link == 0) joint.X_PJ = X_HR * joint.X_PJ;
  }
  for (auto& [name, frame] : hand.merged_links) {
    if (frame.link == 0) frame.X_LF = X_HR * frame.X_LF;
  }
  hand.merged_links.insert(hand.merged_links.begin(), {palm.name, LinkFrame{0, X_HR}});
}

// `couplings:` (optional): <mimic> relations the URDF does not write, e.g. two finger joints the
// gripper's one motor moves together, each {joint, leader, multiplier, offset}.
void ReadCouplings(YamlMap& root, HandDescription& hand, const std::filesystem::path& file) {
  if (!root.Has("couplings")) return;
  for (YamlMap node : root.MapList("couplings")) {
    const int follower = JointByName(node, "joint", hand);
    const int leader = JointByName(node, "leader", hand);
    if (follower == leader) node.Fail("leader", "a joint cannot follow itself");
    HandJoint& joint = hand.joints[static_cast<size_t>(follower)];
    joint.mimic_leader = leader;
    joint.mimic_multiplier = node.Get<double>("multiplier");
    joint.mimic_offset_rad = node.GetOr<double>("offset", 0.0);
    node.RejectUnknownKeys();
  }
  CheckMimicCouplings(hand, file.string());
}

// The plausible size of a hand link's mesh after its scale [m]: a finger is millimetres to
// decimetres; a mesh in millimetres read as metres is 1000x that.
constexpr double kMinHandMeshExtentM = 0.001, kMaxHandMeshExtentM = 0.5;

// Refuses a mesh whose longest bounding-box edge after `scale` is outside the plausible range.
void CheckHandMeshSize(const Eigen::Matrix3Xd& vertices, const Eigen::Vector3d& scale,
                       const std::filesystem::path& file) {
  const Eigen::Vector3d size =
      scale.cwiseProduct(vertices.rowwise().maxCoeff() - vertices.rowwise().minCoeff());
  const double extent = size.maxCoeff();
  if (extent >= kMinHandMeshExtentM && extent <= kMaxHandMeshExtentM) return;
  std::ostringstream os;
  os << file.string() << " is " << extent << " m across (" << size.x() << " x " << size.y() << " x "
     << size.z() << " m after scale " << scale.x() << " " << scale.y() << " " << scale.z()
     << "), outside the plausible [" << kMinHandMeshExtentM << ", " << kMaxHandMeshExtentM
     << "] m for a hand link; check the mesh's unit and the <mesh> scale (scale=\"0.001 0.001 "
        "0.001\" for a mesh in millimetres)";
  throw InputError(os.str());
}

}  // namespace

std::vector<std::filesystem::path> PackagePathFromEnvironment() {
  std::vector<std::filesystem::path> roots;
  const char* env = std::getenv("GRASP_PACKAGE_PATH");
  std::stringstream list(env != nullptr ? env : "");
  for (std::string entry; std::getline(list, entry, ':');) {
    if (!entry.empty()) roots.emplace_back(entry);
  }
  return roots;
}

std::filesystem::path ResolveMeshFilename(const std::string& filename,
                                          const std::filesystem::path& base_dir,
                                          const std::vector<std::filesystem::path>& package_path) {
  namespace fs = std::filesystem;
  const std::string kPackage = "package://", kFile = "file://";
  if (filename.rfind(kPackage, 0) == 0) {
    const std::string rest = filename.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size()) {
      throw InputError("mesh '" + filename + "': expected package://NAME/PATH");
    }
    const std::string package = rest.substr(0, slash), inside = rest.substr(slash + 1);
    std::string searched;
    std::vector<fs::path> found;  // the package's folders on the path
    for (const fs::path& root : package_path) {
      for (const fs::path& folder :
           {root / package, root.filename() == package ? root : fs::path()}) {
        if (folder.empty() || !fs::is_directory(folder)) continue;
        if (fs::is_regular_file(folder / inside)) return folder / inside;
        found.push_back(folder);
      }
      if (!searched.empty()) searched += ':';
      searched += root.string();
    }
    if (!found.empty()) {
      std::string folders;
      for (const fs::path& folder : found)
        folders += (folders.empty() ? "" : ", ") + folder.string();
      throw InputError("mesh '" + filename + "': package '" + package + "' is found (" + folders +
                       ") but has no file '" + inside + "'");
    }
    throw InputError("mesh '" + filename + "': package '" + package + "' not found on the " +
                     "package path (" + (searched.empty() ? "empty" : searched) +
                     "; give --package-path or GRASP_PACKAGE_PATH)");
  }
  const fs::path file =
      filename.rfind(kFile, 0) == 0 ? fs::path(filename.substr(kFile.size())) : base_dir / filename;
  if (!fs::is_regular_file(file)) {
    throw InputError("mesh '" + filename + "': no such file " + file.string());
  }
  return file;
}

HandDescription LoadHandDescription(const std::filesystem::path& yaml_file,
                                    const std::vector<std::filesystem::path>& package_path) {
  YamlMap root = YamlMap::LoadFile(yaml_file);
  const std::filesystem::path urdf = yaml_file.parent_path() / root.Get<std::string>("urdf");
  const std::vector<std::filesystem::path> roots =
      package_path.empty() ? PackagePathFromEnvironment() : package_path;
  std::optional<DecompositionCache> cache;  // made on the first mesh
  const HandMeshLoader load_mesh = [&](const std::string& filename, const Eigen::Vector3d& scale,
                                       const std::string& where) {
    std::vector<ConvexPart> parts;
    try {
      const std::filesystem::path file = ResolveMeshFilename(filename, urdf.parent_path(), roots);
      const HullMesh mesh = LoadPlacedMesh(file);
      CheckHandMeshSize(mesh.vertices, scale, file);
      if (!cache) cache.emplace(DecompositionParams{});
      // The cache is keyed by the file's bytes: decompose in the file's units, then scale.
      for (const Eigen::Matrix3Xd& points :
           cache->Parts(file, mesh.vertices, mesh.triangles, "placed")) {
        ConvexPart part;
        part.kind = ConvexPart::Kind::kHull;
        part.points_P = scale.asDiagonal() * points;
        parts.push_back(std::move(part));
      }
    } catch (const InputError& e) {
      const std::string what = e.what();  // name the link, and the URI unless it does already
      throw InputError(where + ": " +
                       (what.rfind("mesh '", 0) == 0 ? what : "mesh '" + filename + "': " + what));
    }
    return parts;
  };
  HandDescription hand = ParseHandUrdf(ReadWholeFile(urdf), urdf.string(), load_mesh);
  hand.urdf_file = urdf;
  if (std::optional<YamlMap> frame = root.OptionalMap("palm_frame")) MovePalmFrame(*frame, hand);
  ReadCouplings(root, hand, yaml_file);
  hand.actuator = ReadActuator(root.Map("actuator"), hand);
  hand.fingers = ReadFingers(root, hand);
  if (hand.adaptive()) {
    hand.mechanism = ReadMechanism(root.Map("finger_mechanism"));
    hand.actuator.lever_arm_m = hand.ProximalLength(0);
  }
  CheckEveryJointIsMoved(hand, yaml_file);
  CheckActuatorRange(hand, yaml_file);
  if (std::optional<YamlMap> skin = root.OptionalMap("skin")) hand.skin = ReadSkin(*skin);
  for (YamlMap pad : root.MapList("pads")) hand.pads.push_back(ReadPad(pad, hand));
  hand.link_friction = root.GetOr<double>("link_friction", 1.0);
  if (!(hand.link_friction >= 0))
    throw InputError(yaml_file.string() + ": link_friction must be >= 0");
  root.RejectUnknownKeys();
  return hand;
}

}  // namespace grasp::sim
