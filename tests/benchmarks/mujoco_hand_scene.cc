#include "mujoco_hand_scene.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace grasp::bench {
namespace {

// A contact time constant of 2 time steps is the stiffest MuJoCo integrates stably (its refsafe
// rule); the mechanism's rows (joint and tendon limits, the finger tie) use it, close to Bullet's
// stiff joint-space rows.
constexpr double kStiffTimeSteps = 2.0;
// Memory of the scene: contacts and constraint rows at most (MuJoCo 2.2 sizes them statically).
constexpr int kMaxContacts = 200;
constexpr int kMaxConstraintRows = 2000;
// The mocap body the palm is welded to.
constexpr const char* kHandTarget = "hand_target";

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os << std::setprecision(17) << v.x() << ' ' << v.y() << ' ' << v.z();
  return os.str();
}

std::string Num(double x) {
  std::ostringstream os;
  os << std::setprecision(17) << x;
  return os.str();
}

// A quoted solref value: time constant [s], damping ratio 1.
std::string SolRef(double time_constant_s) {
  std::ostringstream os;
  os << std::setprecision(17) << '"' << time_constant_s << " 1\"";
  return os.str();
}

// MJCF pos="..." quat="..." (w x y z) of a pose.
std::string PoseAttributes(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  std::ostringstream os;
  os << std::setprecision(17) << "pos=\"" << Vec(X.translation()) << "\" quat=\"" << q.w() << ' '
     << q.x() << ' ' << q.y() << ' ' << q.z() << '"';
  return os.str();
}

// <inertial> of a mass at p_Lcm with a (possibly full) inertia matrix about it, axes of L.
std::string Inertial(double mass_kg, const Eigen::Vector3d& p_Lcm, const Eigen::Matrix3d& I) {
  std::ostringstream os;
  os << std::setprecision(17) << "<inertial pos=\"" << Vec(p_Lcm) << "\" mass=\"" << mass_kg
     << "\" fullinertia=\"" << I(0, 0) << ' ' << I(1, 1) << ' ' << I(2, 2) << ' ' << I(0, 1) << ' '
     << I(0, 2) << ' ' << I(1, 2) << "\"/>\n";
  return os.str();
}

std::string LinkGeomName(size_t link, size_t box) {
  return "link" + std::to_string(link) + "_box" + std::to_string(box);
}

// The link `l`'s body (geoms, inertial, joint) and its children, recursively.
void WriteLink(const sim::HandDescription& hand, size_t l, std::ostringstream& os) {
  const sim::HandLink& link = hand.links[l];
  os << Inertial(link.mass_kg, link.p_LLcm,
                 link.R_LI * link.inertia_diag.asDiagonal() * link.R_LI.transpose());
  for (size_t b = 0; b < link.boxes.size(); ++b) {
    const sim::HandBox& box = link.boxes[b];
    os << "<geom name=\"" << LinkGeomName(l, b) << "\" type=\"box\" size=\""
       << Vec(box.half_extents_m) << "\" " << PoseAttributes(box.X_LG)
       << " contype=\"0\" conaffinity=\"0\"/>\n";
  }
  for (const sim::HandJoint& j : hand.joints) {
    if (j.parent_link != static_cast<int>(l)) continue;
    os << "<body name=\"" << hand.links[static_cast<size_t>(j.child_link)].name << "\" "
       << PoseAttributes(j.X_PJ) << ">\n";
    os << "<joint name=\"" << j.name << "\" type=\"hinge\" axis=\"" << Vec(j.axis_J)
       << "\" limited=\"true\" range=\"" << j.lower_rad << ' ' << j.upper_rad << "\"/>\n";
    WriteLink(hand, static_cast<size_t>(j.child_link), os);
    os << "</body>\n";
  }
}

// A fixed tendon sum_i coefficient_i q_i with an optional range.
void WriteTendon(const std::string& name, const std::vector<std::pair<std::string, double>>& terms,
                 const double* range, std::ostringstream& os) {
  os << "<fixed name=\"" << name << '"';
  if (range != nullptr) {
    os << " limited=\"true\" range=\"" << Num(range[0]) << ' ' << Num(range[1]) << '"';
  }
  os << ">\n";
  for (const auto& [joint, coefficient] : terms) {
    os << "<joint joint=\"" << joint << "\" coef=\"" << Num(coefficient) << "\"/>\n";
  }
  os << "</fixed>\n";
}

}  // namespace

std::string MakeHandOnObjectMjcf(const sim::HandDescription& hand, const Eigen::Isometry3d& X_WH,
                                 const sim::ObjectModel& object, const Eigen::Isometry3d& X_WO,
                                 const sim::PhysicsConfig& physics,
                                 const MujocoSettings& settings) {
  if (!hand.adaptive()) {
    throw std::invalid_argument("MakeHandOnObjectMjcf: hand '" + hand.name +
                                "' has no adaptive fingers (mimic hands are not supported)");
  }
  const double dt = physics.time_step_s;
  const std::string stiff = SolRef(kStiffTimeSteps * dt);
  std::ostringstream os;
  os << std::setprecision(17);
  os << "<mujoco model=\"hand_on_object\">\n"
     << "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
     << "<size nconmax=\"" << kMaxContacts << "\" njmax=\"" << kMaxConstraintRows << "\"/>\n"
     << "<option timestep=\"" << dt << "\" gravity=\"0 0 " << physics.gravity_m_s2
     << "\" integrator=\"Euler\" solver=\"Newton\" iterations=\"" << settings.iterations
     << "\" tolerance=\"" << settings.tolerance << "\" cone=\""
     << (settings.elliptic_cone ? "elliptic" : "pyramidal") << "\" impratio=\"" << settings.impratio
     << "\"/>\n"
     << "<default><joint solreflimit=" << stiff << "/><tendon solreflimit=" << stiff
     << "/><equality solref=" << stiff << "/></default>\n";

  os << "<worldbody>\n";
  os << "<geom name=\"table\" type=\"box\" size=\"" << Vec(physics.table_half_extents_m)
     << "\" pos=\"0 0 " << -physics.table_half_extents_m.z()
     << "\" contype=\"0\" conaffinity=\"0\"/>\n";
  // The object: body frame O, its parts as geoms.
  os << "<body name=\"object\" " << PoseAttributes(X_WO) << ">\n<freejoint/>\n"
     << Inertial(object.mass_kg, Eigen::Vector3d::Zero(), object.I_O);
  for (size_t i = 0; i < object.parts.size(); ++i) {
    const sim::ConvexPart& part = object.parts[i];
    os << "<geom name=\"object_" << i << "\" " << PoseAttributes(part.X_OP)
       << " contype=\"0\" conaffinity=\"0\" ";
    switch (part.kind) {
      case sim::ConvexPart::Kind::kBox:
        os << "type=\"box\" size=\"" << Vec(part.half_extents_m) << "\"/>\n";
        break;
      case sim::ConvexPart::Kind::kSphere:
        os << "type=\"sphere\" size=\"" << part.radius_m << "\"/>\n";
        break;
      case sim::ConvexPart::Kind::kCylinder:
        os << "type=\"cylinder\" size=\"" << part.radius_m << ' ' << part.half_height_m << "\"/>\n";
        break;
      case sim::ConvexPart::Kind::kHull:
        throw std::invalid_argument("MakeHandOnObjectMjcf: object '" + object.id +
                                    "' has a hull part (only boxes, spheres, cylinders)");
    }
  }
  os << "</body>\n";
  // The hand: a free palm welded to a mocap body at the commanded pose (a mocap body's motion
  // has no velocity, so friction would not carry an object along with a mocap palm).
  os << "<body name=\"" << kHandTarget << "\" mocap=\"true\" " << PoseAttributes(X_WH) << "/>\n";
  os << "<body name=\"" << hand.links[0].name << "\" " << PoseAttributes(X_WH)
     << ">\n<freejoint/>\n";
  WriteLink(hand, 0, os);
  os << "</body>\n</worldbody>\n";

  // The adaptive fingers' mechanism (file comment of the header).
  const sim::FingerMechanism& mech = hand.mechanism;
  const double c = mech.transmission_ratio;
  const double n = static_cast<double>(hand.fingers.size());
  const auto joint_name = [&](int k) { return hand.joints[static_cast<size_t>(k)].name; };
  os << "<tendon>\n";
  std::vector<std::pair<std::string, double>> mean_drive;
  for (size_t f = 0; f < hand.fingers.size(); ++f) {
    const std::string p = joint_name(hand.fingers[f].proximal_joint);
    const std::string d = joint_name(hand.fingers[f].distal_joint);
    const double curl_range[2] = {0.0, mech.max_curl_rad};
    WriteTendon("curl_" + std::to_string(f), {{p, 1.0}, {d, 1.0}}, curl_range, os);
    WriteTendon("drive_" + std::to_string(f), {{p, 1.0 + c}, {d, c}}, nullptr, os);
    mean_drive.push_back({p, (1.0 + c) / n});
    mean_drive.push_back({d, c / n});
  }
  const double stroke[2] = {hand.actuator.open_position_rad - M_PI,
                            hand.actuator.closed_position_rad};
  WriteTendon("drive_mean", mean_drive, stroke, os);
  os << "</tendon>\n<equality>\n";
  os << "<weld body1=\"" << hand.links[0].name << "\" body2=\"" << kHandTarget << "\"/>\n";
  for (size_t f = 1; f < hand.fingers.size(); ++f) {
    os << "<tendon tendon1=\"drive_" << f << "\" tendon2=\"drive_0\" polycoef=\"0 1 0 0 0\"/>\n";
  }
  os << "</equality>\n<actuator>\n";
  // Motor: per finger the stall torque force_limit_n x L_p on y; on the mean y that is n times it.
  const double stall_torque = hand.actuator.force_limit_n * hand.ProximalLength(0) * n;
  os << "<general name=\"motor\" tendon=\"drive_mean\" gainprm=\"" << settings.motor_kp
     << "\" biastype=\"affine\" biasprm=\"0 " << -settings.motor_kp << ' ' << -settings.motor_kv
     << "\" forcelimited=\"true\" forcerange=\"" << -stall_torque << ' ' << stall_torque
     << "\"/>\n";
  for (size_t f = 0; f < hand.fingers.size(); ++f) {
    const double k = mech.spring_rate_n_m_rad;
    os << "<general name=\"spring_" << f << "\" tendon=\"curl_" << f
       << "\" gainprm=\"0\" biastype=\"affine\" biasprm=\"" << -k * mech.spring_preload_rad << ' '
       << -k << " 0\"/>\n";
  }
  os << "</actuator>\n";

  // Contact pairs with Bullet's combined coefficients.
  os << "<contact>\n";
  const double mu_object = object.friction;
  const std::string skin_ref = SolRef(settings.skin_time_constant_s);
  for (size_t i = 0; i < object.parts.size(); ++i) {
    const std::string part = "object_" + std::to_string(i);
    const double mu_table = physics.table_friction * mu_object;
    os << "<pair geom1=\"table\" geom2=\"" << part << "\" condim=\"4\" friction=\"" << mu_table
       << ' ' << mu_table << ' ' << physics.table_spinning_friction_m * mu_object << " 0 0\"/>\n";
    for (size_t l = 0; l < hand.links.size(); ++l) {
      const bool skin = hand.skin.enabled && l > 0;
      const double mu = hand.link_friction * mu_object;
      const double torsion = skin ? mu * hand.skin.torsional_friction_length_m() : 0.0;
      for (size_t b = 0; b < hand.links[l].boxes.size(); ++b) {
        os << "<pair geom1=\"" << LinkGeomName(l, b) << "\" geom2=\"" << part << "\" condim=\""
           << (skin ? 4 : 3) << "\" friction=\"" << mu << ' ' << mu << ' ' << torsion << " 0 0\"";
        if (skin) os << " solref=" << skin_ref;
        os << "/>\n";
      }
    }
  }
  for (size_t l = 0; l < hand.links.size(); ++l) {
    const double mu = hand.link_friction * physics.table_friction;
    for (size_t b = 0; b < hand.links[l].boxes.size(); ++b) {
      os << "<pair geom1=\"" << LinkGeomName(l, b) << "\" geom2=\"table\" condim=\"3\" friction=\""
         << mu << ' ' << mu << " 0 0 0\"/>\n";
    }
  }
  os << "</contact>\n</mujoco>\n";
  return os.str();
}

MujocoHandScene::MujocoHandScene(const sim::HandDescription& hand, const Eigen::Isometry3d& X_WH,
                                 const sim::ObjectModel& object, const Eigen::Isometry3d& X_WO,
                                 const sim::PhysicsConfig& physics, const MujocoSettings& settings)
    : closed_rad_(hand.actuator.closed_position_rad) {
  const std::string xml = MakeHandOnObjectMjcf(hand, X_WH, object, X_WO, physics, settings);
  // MuJoCo 2.2 compiles from a file name only: hand it the text through its virtual file system.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "hand_on_object.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MujocoHandScene: cannot make the virtual MJCF file");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[index]));
  char error[1000] = "";
  model_ = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (model_ == nullptr) throw std::runtime_error(std::string("MujocoHandScene: ") + error);
  data_ = mj_makeData(model_);
  object_body_ = mj_name2id(model_, mjOBJ_BODY, "object");
  palm_body_ = mj_name2id(model_, mjOBJ_BODY, hand.links[0].name.c_str());
  palm_mocap_ = model_->body_mocapid[mj_name2id(model_, mjOBJ_BODY, kHandTarget)];
  motor_ = mj_name2id(model_, mjOBJ_ACTUATOR, "motor");
  drive_tendon_ = mj_name2id(model_, mjOBJ_TENDON, "drive_mean");
  // Gravity compensation of the hand's links (Hand::PreStep does the same in Bullet).
  for (int b = 0; b < model_->nbody; ++b) {
    if (b == object_body_ || model_->body_mocapid[b] >= 0 || b == 0) continue;
    data_->xfrc_applied[6 * b + 2] = -physics.gravity_m_s2 * model_->body_mass[b];
  }
  mj_forward(model_, data_);
  target_rad_ = data_->ten_length[drive_tendon_];
}

MujocoHandScene::~MujocoHandScene() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void MujocoHandScene::CommandClose(double speed_rad_s) { speed_rad_s_ = speed_rad_s; }

void MujocoHandScene::Step() {
  target_rad_ = std::min(closed_rad_, target_rad_ + speed_rad_s_ * model_->opt.timestep);
  data_->ctrl[motor_] = target_rad_;
  mj_step(model_, data_);
}

void MujocoHandScene::MovePalm(double dz_m) { data_->mocap_pos[3 * palm_mocap_ + 2] += dz_m; }

double MujocoHandScene::time_step_s() const { return model_->opt.timestep; }

Eigen::Vector3d MujocoHandScene::object_position() const {
  const double* p = data_->xpos + 3 * object_body_;
  return {p[0], p[1], p[2]};
}

Eigen::Vector3d MujocoHandScene::palm_position() const {
  const double* p = data_->xpos + 3 * palm_body_;
  return {p[0], p[1], p[2]};
}

double MujocoHandScene::actuator_position() const { return data_->ten_length[drive_tendon_]; }

double MujocoHandScene::max_penetration_m() const {
  double deepest = 0.0;
  for (int i = 0; i < data_->ncon; ++i) deepest = std::max(deepest, -data_->contact[i].dist);
  return deepest;
}

}  // namespace grasp::bench
