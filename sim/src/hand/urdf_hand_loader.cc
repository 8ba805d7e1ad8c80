#include "grasp_sim/hand/urdf_hand_loader.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>
#include <Eigen/Eigenvalues>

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

std::string Number(double value) {
  std::ostringstream os;
  os << value;
  return os.str();
}

// One body's mass properties in the frame of the hand link it becomes part of.
struct MassContribution {
  double mass_kg = 0.0;
  Eigen::Vector3d p_Lcm{0, 0, 0};
  Eigen::Matrix3d I_cm_L = Eigen::Matrix3d::Zero();  // about its centre of mass, axes of L
};

// The <inertial> of `link` posed in L by X_LM (M: the URDF link's frame), or nothing when the
// link has none (a frame, merged into its parent). Throws on a non-positive mass.
std::optional<MassContribution> ReadInertial(const urdf::Link& link, const Eigen::Isometry3d& X_LM,
                                             const std::string& where) {
  if (!link.inertial) return std::nullopt;
  const urdf::Inertial& in = *link.inertial;
  if (!(in.mass > 0) || !std::isfinite(in.mass))
    throw InputError(where + ": mass must be positive, is " + Number(in.mass));
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!I.allFinite()) throw InputError(where + ": the inertia tensor must be finite");
  const Eigen::Isometry3d X_LI = X_LM * ToIsometry(in.origin);
  MassContribution c;
  c.mass_kg = in.mass;
  c.p_Lcm = X_LI.translation();
  // Rotated only when it must be, so that a diagonal tensor in L stays exactly as written.
  const bool aligned = X_LI.linear().isApprox(Eigen::Matrix3d::Identity(), 0.0);
  c.I_cm_L = aligned ? I : Eigen::Matrix3d(X_LI.linear() * I * X_LI.linear().transpose());
  return c;
}

// Sets the mass properties of `out` from its contributions: as written for a single diagonal
// one, else combined about their common centre of mass (parallel axes) and diagonalised into
// principal axes.
void SetMassProperties(const std::vector<MassContribution>& parts, const std::string& where,
                       HandLink* out) {
  if (parts.empty()) {
    throw InputError(where +
                     ": no <inertial> (nor on a link fixed to it): a moving link needs "
                     "a mass");
  }
  MassContribution total;
  if (parts.size() == 1) {
    total = parts[0];
  } else {
    for (const MassContribution& c : parts) {
      total.mass_kg += c.mass_kg;
      total.p_Lcm += c.mass_kg * c.p_Lcm;
    }
    total.p_Lcm /= total.mass_kg;
    for (const MassContribution& c : parts) {
      const Eigen::Vector3d d = c.p_Lcm - total.p_Lcm;
      total.I_cm_L += c.I_cm_L + c.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() -
                                              d * d.transpose());
    }
  }
  out->mass_kg = total.mass_kg;
  out->p_LLcm = total.p_Lcm;
  const Eigen::Matrix3d& I = total.I_cm_L;
  if (I.isDiagonal(0.0)) {  // exactly: every off-diagonal term zero
    out->R_LI.setIdentity();
    out->inertia_diag = I.diagonal();
  } else {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(I);
    out->R_LI = eigen.eigenvectors();
    if (out->R_LI.determinant() < 0) out->R_LI.col(2) *= -1.0;  // a right-handed frame
    out->inertia_diag = eigen.eigenvalues();
  }
  const Eigen::Vector3d& d = out->inertia_diag;
  if (!(d.minCoeff() > 0)) {
    throw InputError(where + ": the inertia tensor must be positive definite (principal moments " +
                     Number(d.x()) + ", " + Number(d.y()) + ", " + Number(d.z()) + " kg m^2)");
  }
}

// Appends the <collision> geometry of `link` to `out`, posed in L by X_LM.
void AddCollisions(const urdf::Link& link, const Eigen::Isometry3d& X_LM, const std::string& where,
                   const HandMeshLoader& load_mesh, HandLink* out) {
  for (const auto& collision : link.collision_array) {
    if (!collision->geometry) throw InputError(where + ": <collision> without <geometry>");
    const Eigen::Isometry3d X_LG = X_LM * ToIsometry(collision->origin);
    const urdf::Geometry& geometry = *collision->geometry;
    if (const auto* box = dynamic_cast<const urdf::Box*>(&geometry)) {
      if (!(box->dim.x > 0 && box->dim.y > 0 && box->dim.z > 0))
        throw InputError(where + ": box size must be positive");
      out->boxes.push_back({X_LG, 0.5 * Eigen::Vector3d(box->dim.x, box->dim.y, box->dim.z)});
    } else if (const auto* sphere = dynamic_cast<const urdf::Sphere*>(&geometry)) {
      if (!(sphere->radius > 0)) throw InputError(where + ": sphere radius must be positive");
      ConvexPart part;
      part.kind = ConvexPart::Kind::kSphere;
      part.X_OP = X_LG;
      part.radius_m = sphere->radius;
      out->parts.push_back(part);
    } else if (const auto* cylinder = dynamic_cast<const urdf::Cylinder*>(&geometry)) {
      if (!(cylinder->radius > 0 && cylinder->length > 0))
        throw InputError(where + ": cylinder radius and length must be positive");
      ConvexPart part;
      part.kind = ConvexPart::Kind::kCylinder;
      part.X_OP = X_LG;
      part.radius_m = cylinder->radius;
      part.half_height_m = 0.5 * cylinder->length;
      out->parts.push_back(part);
    } else if (const auto* mesh = dynamic_cast<const urdf::Mesh*>(&geometry)) {
      const Eigen::Vector3d scale(mesh->scale.x, mesh->scale.y, mesh->scale.z);
      const std::string at = where + ": mesh '" + mesh->filename + "'";
      if (!((scale.array() > 0).all() && scale.allFinite()))
        throw InputError(at + ": mesh scale must be positive");
      if (!load_mesh) {
        throw InputError(at +
                         ": mesh collision geometry needs a mesh loader (LoadHandDescription)");
      }
      for (ConvexPart part : load_mesh(mesh->filename, scale, where)) {
        part.X_OP = X_LG * part.X_OP;
        out->parts.push_back(std::move(part));
      }
    } else {
      throw InputError(where + ": unsupported <collision> geometry");
    }
  }
}

HandJoint ConvertJoint(const urdf::Joint& joint, const std::string& source) {
  const std::string where = source + ": joint '" + joint.name + "'";
  HandJoint out;
  out.name = joint.name;
  switch (joint.type) {
    case urdf::Joint::REVOLUTE: out.type = HandJoint::Type::kRevolute; break;
    case urdf::Joint::PRISMATIC: out.type = HandJoint::Type::kPrismatic; break;
    case urdf::Joint::CONTINUOUS:
      throw InputError(where +
                       ": continuous joints are not supported (a finger joint needs a "
                       "<limit>: make it revolute)");
    default: throw InputError(where + ": only revolute, prismatic and fixed joints are supported");
  }
  const std::string kind = out.prismatic() ? "prismatic" : "revolute";
  if (!joint.limits) throw InputError(where + ": " + kind + " joint without <limit>");
  const urdf::JointLimits& lim = *joint.limits;
  if (!(lim.lower < lim.upper)) throw InputError(where + ": <limit> lower must be below upper");
  if (!(lim.effort > 0)) throw InputError(where + ": <limit> effort must be positive");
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
      const urdf::JointConstSharedPtr named = model.getJoint(mimic->joint_name);
      throw InputError(source + ": joint '" + joint.name + "': <mimic> names " +
                       (named != nullptr ? "the fixed joint '" : "unknown joint '") +
                       mimic->joint_name + "'");
    }
    joint.mimic_leader = leader;
    joint.mimic_multiplier = mimic->multiplier;
    joint.mimic_offset_rad = mimic->offset;
  }
  CheckMimicCouplings(hand, source);
}

}  // namespace

void CheckMimicCouplings(HandDescription& hand, const std::string& source) {
  for (size_t k = 0; k < hand.joints.size(); ++k) {  // a chain of leaders must end
    std::set<int> seen;
    for (int j = static_cast<int>(k); j >= 0;
         j = hand.joints[static_cast<size_t>(j)].mimic_leader) {
      if (!seen.insert(j).second)
        throw InputError(source + ": joint '" + hand.joints[k].name + "': <mimic> cycle");
    }
  }
  for (HandJoint& joint : hand.joints) {
    if (joint.mimic_leader < 0) continue;
    if (!std::isfinite(joint.mimic_multiplier) || joint.mimic_multiplier == 0 ||
        !std::isfinite(joint.mimic_offset_rad)) {
      throw InputError(source + ": joint '" + joint.name +
                       "': <mimic> multiplier must be finite and non-zero, offset finite");
    }
    // Where the chain's root leader's range puts the follower.
    double multiplier = joint.mimic_multiplier, offset = joint.mimic_offset_rad;
    int root = joint.mimic_leader;
    while (hand.joints[static_cast<size_t>(root)].mimic_leader >= 0) {
      const HandJoint& leader = hand.joints[static_cast<size_t>(root)];
      offset += multiplier * leader.mimic_offset_rad;
      multiplier *= leader.mimic_multiplier;
      root = leader.mimic_leader;
    }
    const HandJoint& leader = hand.joints[static_cast<size_t>(root)];
    if (leader.prismatic() != joint.prismatic()) {
      throw InputError(source + ": joint '" + joint.name + "': a <mimic> of '" + leader.name +
                       "' must be of the same kind (revolute or prismatic)");
    }
    const double a = multiplier * leader.lower_rad + offset;
    const double b = multiplier * leader.upper_rad + offset;
    const double lo = std::min(a, b), hi = std::max(a, b);
    const double slack = 1e-9 * (1.0 + std::abs(lo) + std::abs(hi));
    const bool noted = !joint.limit_enforced;  // by an earlier check of the same couplings
    joint.limit_enforced = lo >= joint.lower_rad - slack && hi <= joint.upper_rad + slack;
    if (!joint.limit_enforced && !noted) {
      hand.notes.push_back(
          "joint '" + joint.name + "' follows '" + leader.name + "' (<mimic>, multiplier " +
          Number(multiplier) + ", offset " + Number(offset) + ") into [" + Number(lo) + ", " +
          Number(hi) + "], outside its own <limit> [" + Number(joint.lower_rad) + ", " +
          Number(joint.upper_rad) +
          "]: as ROS tools do, that limit is not enforced; its leader's limit bounds it");
    }
  }
}

namespace {

// Builds the hand's links and joints from the URDF tree: a link on a fixed joint is merged into
// its parent (recursively), every other joint starts a new hand link.
class TreeBuilder {
 public:
  TreeBuilder(const urdf::ModelInterface& model, const std::string& source,
              const HandMeshLoader& load_mesh, HandDescription* hand)
      : model_(model), source_(source), load_mesh_(load_mesh), hand_(*hand) {}

  void Build(const urdf::Link& root) {
    NewLink(root.name);
    Visit(root, 0, Eigen::Isometry3d::Identity());
    for (size_t k = 0; k < hand_.links.size(); ++k) {
      HandLink& link = hand_.links[k];
      const std::string where = source_ + ": link '" + link.name + "'";
      SetMassProperties(mass_[k], where, &link);
      if (link.boxes.empty() && link.parts.empty())
        throw InputError(where + ": no <collision> geometry");
    }
  }

 private:
  void NewLink(const std::string& name) {
    HandLink link;
    link.name = name;
    hand_.links.push_back(std::move(link));
    mass_.emplace_back();
  }

  // Adds URDF link `link` (frame M, at X_LM in hand link `index`) and its subtree.
  void Visit(const urdf::Link& link, int index, const Eigen::Isometry3d& X_LM) {
    const std::string where = source_ + ": link '" + link.name + "'";
    HandLink& target = hand_.links[static_cast<size_t>(index)];
    if (std::optional<MassContribution> c = ReadInertial(link, X_LM, where)) {
      mass_[static_cast<size_t>(index)].push_back(*c);
    }
    AddCollisions(link, X_LM, where, load_mesh_, &target);
    for (const auto& child_joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = model_.getLink(child_joint->child_link_name);
      const Eigen::Isometry3d X_MC = ToIsometry(child_joint->parent_to_joint_origin_transform);
      if (child_joint->type == urdf::Joint::FIXED) {
        hand_.merged_links.push_back({child->name, LinkFrame{index, X_LM * X_MC}});
        hand_.notes.push_back("link '" + child->name + "' is merged into '" +
                              hand_.links[static_cast<size_t>(index)].name + "' (fixed joint '" +
                              child_joint->name + "')");
        Visit(*child, index, X_LM * X_MC);
        continue;
      }
      HandJoint joint = ConvertJoint(*child_joint, source_);
      joint.X_PJ = X_LM * joint.X_PJ;
      joint.parent_link = index;
      joint.child_link = static_cast<int>(hand_.links.size());
      hand_.joints.push_back(joint);
      NewLink(child->name);
      Visit(*child, joint.child_link, Eigen::Isometry3d::Identity());
    }
  }

  const urdf::ModelInterface& model_;
  const std::string& source_;
  const HandMeshLoader& load_mesh_;
  HandDescription& hand_;
  std::vector<std::vector<MassContribution>> mass_;  // per hand link
};

}  // namespace

HandDescription ParseHandUrdf(const std::string& urdf_text, const std::string& source,
                              const HandMeshLoader& load_mesh) {
  urdf::ModelInterfaceSharedPtr model = ParseWithMessages(urdf_text, source);
  HandDescription hand;
  hand.name = model->getName();
  hand.urdf_file = source;
  urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw InputError(source + ": URDF has no root link");
  TreeBuilder(*model, source, load_mesh, &hand).Build(*root);
  if (hand.joints.empty()) throw InputError(source + ": the hand has no joints");
  ResolveMimics(*model, hand, source);
  return hand;
}

}  // namespace grasp::sim
