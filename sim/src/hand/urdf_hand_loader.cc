#include "grasp_sim/hand/urdf_hand_loader.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <mutex>
#include <set>
#include <sstream>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include "grasp/common/error.h"

namespace grasp::sim {
namespace {

// Collects urdfdom's error messages (it reports through console_bridge and returns null).
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!messages_.empty()) messages_ += "; ";
      messages_ += text;
    }
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

// Rejects text that is not well-formed UTF-8 or holds a NUL byte, naming the line and column.
// TinyXML (under urdfdom) steps over a multi-byte character by the length its lead byte claims,
// so a truncated sequence before the end makes it read past the buffer (found by fuzz_urdf);
// a NUL would silently cut the document short.
void RequireUtf8Text(const std::string& text, const std::string& source) {
  // The length of a sequence from its lead byte (0: not a lead byte) and the smallest code point
  // each length may encode (shorter, overlong forms are invalid).
  const auto sequence_length = [](unsigned char lead) {
    if (lead < 0x80) return 1;
    if (lead >= 0xC2 && lead <= 0xDF) return 2;
    if (lead >= 0xE0 && lead <= 0xEF) return 3;
    if (lead >= 0xF0 && lead <= 0xF4) return 4;
    return 0;
  };
  constexpr std::uint32_t kMinCode[] = {0, 0, 0x80, 0x800, 0x10000};
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const int length = sequence_length(lead);
    bool valid = lead != 0 && length > 0 && i + static_cast<std::size_t>(length) <= text.size();
    std::uint32_t code = length > 1 ? lead & (0x7Fu >> length) : lead;
    for (int k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      valid = (next & 0xC0u) == 0x80u;
      code = (code << 6) | (next & 0x3Fu);
    }
    const bool surrogate = code >= 0xD800 && code <= 0xDFFF;
    valid = valid && code >= kMinCode[length] && code <= 0x10FFFF && !surrogate;
    if (!valid) {
      throw InputError(
          source + ": line " + std::to_string(line) + ", column " +
          std::to_string(i - line_start + 1) +
          (lead == 0 ? ": NUL byte in the URDF text" : ": the URDF text is not valid UTF-8"));
    }
    if (lead == '\n') {
      ++line;
      line_start = i + 1;
    }
    i += static_cast<std::size_t>(length);
  }
}

urdf::ModelInterfaceSharedPtr ParseWithMessages(const std::string& text,
                                                const std::string& source) {
  RequireUtf8Text(text, source);
  static std::mutex mutex;  // console_bridge's handler is process global
  std::lock_guard<std::mutex> lock(mutex);
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw InputError(
        source + ": malformed URDF: " +
        (handler.messages().empty() ? std::string("urdfdom rejected it") : handler.messages()));
  }
  return model;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return X;
}

HandLink ConvertLink(const urdf::Link& link, const std::string& source,
                     const HandMeshLoader& load_mesh) {
  const std::string where = source + ": link '" + link.name + "'";
  HandLink out;
  out.name = link.name;
  if (!link.inertial) throw InputError(where + ": no <inertial>");
  const urdf::Inertial& in = *link.inertial;
  if (!(in.mass > 0))
    throw InputError(where + ": mass must be positive, is " + std::to_string(in.mass));
  double r, p, y;
  in.origin.rotation.getRPY(r, p, y);
  if (std::abs(r) + std::abs(p) + std::abs(y) > 1e-12)
    throw InputError(where + ": rotated <inertial> origin is not supported");
  if (in.ixy != 0 || in.ixz != 0 || in.iyz != 0)
    throw InputError(where + ": non-diagonal inertia is not supported");
  if (!(in.ixx > 0 && in.iyy > 0 && in.izz > 0))
    throw InputError(where + ": inertia diagonal must be positive");
  out.mass_kg = in.mass;
  out.p_LLcm = Eigen::Vector3d(in.origin.position.x, in.origin.position.y, in.origin.position.z);
  out.inertia_diag = Eigen::Vector3d(in.ixx, in.iyy, in.izz);
  for (const auto& collision : link.collision_array) {
    if (!collision->geometry) throw InputError(where + ": <collision> without <geometry>");
    const Eigen::Isometry3d X_LG = ToIsometry(collision->origin);
    const urdf::Geometry& geometry = *collision->geometry;
    if (const auto* box = dynamic_cast<const urdf::Box*>(&geometry)) {
      if (!(box->dim.x > 0 && box->dim.y > 0 && box->dim.z > 0))
        throw InputError(where + ": box size must be positive");
      out.boxes.push_back({X_LG, 0.5 * Eigen::Vector3d(box->dim.x, box->dim.y, box->dim.z)});
    } else if (const auto* sphere = dynamic_cast<const urdf::Sphere*>(&geometry)) {
      if (!(sphere->radius > 0)) throw InputError(where + ": sphere radius must be positive");
      ConvexPart part;
      part.kind = ConvexPart::Kind::kSphere;
      part.X_OP = X_LG;
      part.radius_m = sphere->radius;
      out.parts.push_back(part);
    } else if (const auto* cylinder = dynamic_cast<const urdf::Cylinder*>(&geometry)) {
      if (!(cylinder->radius > 0 && cylinder->length > 0))
        throw InputError(where + ": cylinder radius and length must be positive");
      ConvexPart part;
      part.kind = ConvexPart::Kind::kCylinder;
      part.X_OP = X_LG;
      part.radius_m = cylinder->radius;
      part.half_height_m = 0.5 * cylinder->length;
      out.parts.push_back(part);
    } else if (const auto* mesh = dynamic_cast<const urdf::Mesh*>(&geometry)) {
      const Eigen::Vector3d scale(mesh->scale.x, mesh->scale.y, mesh->scale.z);
      if (!((scale.array() > 0).all() && scale.allFinite()))
        throw InputError(where + ": mesh scale must be positive");
      if (!load_mesh) {
        throw InputError(where + ": mesh '" + mesh->filename +
                         "': mesh collision geometry needs a mesh loader (LoadHandDescription)");
      }
      for (ConvexPart part : load_mesh(mesh->filename, scale, where)) {
        part.X_OP = X_LG * part.X_OP;
        out.parts.push_back(std::move(part));
      }
    } else {
      throw InputError(where + ": unsupported <collision> geometry");
    }
  }
  if (out.boxes.empty() && out.parts.empty()) throw InputError(where + ": no <collision> geometry");
  return out;
}

HandJoint ConvertJoint(const urdf::Joint& joint, const std::string& source) {
  const std::string where = source + ": joint '" + joint.name + "'";
  if (joint.type != urdf::Joint::REVOLUTE)
    throw InputError(where + ": only revolute joints are supported");
  if (!joint.limits) throw InputError(where + ": revolute joint without <limit>");
  const urdf::JointLimits& lim = *joint.limits;
  if (!(lim.lower < lim.upper)) throw InputError(where + ": <limit> lower must be below upper");
  if (!(lim.effort > 0)) throw InputError(where + ": <limit> effort must be positive");
  HandJoint out;
  out.name = joint.name;
  out.X_PJ = ToIsometry(joint.parent_to_joint_origin_transform);
  Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!(axis.norm() > 1e-9)) throw InputError(where + ": zero <axis>");
  out.axis_J = axis.normalized();
  out.lower_rad = lim.lower;
  out.upper_rad = lim.upper;
  out.effort_n_m = lim.effort;
  out.velocity_rad_s = lim.velocity;
  return out;
}

void ResolveMimics(const urdf::ModelInterface& model, HandDescription& hand,
                   const std::string& source) {
  for (HandJoint& joint : hand.joints) {
    const urdf::JointConstSharedPtr urdf_joint = model.getJoint(joint.name);
    if (urdf_joint == nullptr || urdf_joint->mimic == nullptr) continue;
    const urdf::JointMimic* mimic = urdf_joint->mimic.get();
    const int leader = hand.FindJoint(mimic->joint_name);
    if (leader < 0) {
      throw InputError(source + ": joint '" + joint.name + "': <mimic> names unknown joint '" +
                       mimic->joint_name + "'");
    }
    joint.mimic_leader = leader;
    joint.mimic_multiplier = mimic->multiplier;
    joint.mimic_offset_rad = mimic->offset;
  }
  for (size_t k = 0; k < hand.joints.size(); ++k) {  // a chain of leaders must end
    std::set<int> seen;
    for (int j = static_cast<int>(k); j >= 0;
         j = hand.joints[static_cast<size_t>(j)].mimic_leader) {
      if (!seen.insert(j).second)
        throw InputError(source + ": joint '" + hand.joints[k].name + "': <mimic> cycle");
    }
  }
}

}  // namespace

HandDescription ParseHandUrdf(const std::string& urdf_text, const std::string& source,
                              const HandMeshLoader& load_mesh) {
  urdf::ModelInterfaceSharedPtr model = ParseWithMessages(urdf_text, source);
  HandDescription hand;
  hand.name = model->getName();
  hand.urdf_file = source;
  urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw InputError(source + ": URDF has no root link");
  hand.links.push_back(ConvertLink(*root, source, load_mesh));
  std::function<void(const urdf::Link&, int)> visit = [&](const urdf::Link& link, int index) {
    for (const auto& child_joint : link.child_joints) {
      HandJoint joint = ConvertJoint(*child_joint, source);
      urdf::LinkConstSharedPtr child = model->getLink(child_joint->child_link_name);
      joint.parent_link = index;
      joint.child_link = static_cast<int>(hand.links.size());
      hand.joints.push_back(joint);
      hand.links.push_back(ConvertLink(*child, source, load_mesh));
      visit(*child, joint.child_link);
    }
  };
  visit(*root, 0);
  if (hand.joints.empty()) throw InputError(source + ": the hand has no joints");
  ResolveMimics(*model, hand, source);
  return hand;
}

}  // namespace grasp::sim
