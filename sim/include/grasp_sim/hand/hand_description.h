#pragma once
/// @file
/// A hand as the rest of the simulator sees it, without Bullet: links, joints, how the
/// one actuator moves them, the tactile pads' mounts and the fingers' skin. Read from the hand's
/// URDF and hand YAML by `urdf_hand_loader.h`.
///
/// Two ways for one actuator to move several joints (docs/hand.md):
/// - `<mimic>` couplings (a rigid linkage): q_follower = multiplier q_leader + offset, the
///   actuator drives `ActuatorSpec::joint`.
/// - Adaptive fingers (`HandDescription::fingers`, the Robotiq 2F kind): each finger has a
///   proximal joint q_p and a distal joint q_d about parallel axes; theta = q_p + q_d is the
///   distal phalanx's tilt from parallel (its "curl"). The actuator moves every finger's drive
///   coordinate y = q_p + c theta (c = FingerMechanism::transmission_ratio) together; a
///   pre-loaded torsion spring resists theta and a stop holds theta >= 0. In free air the spring
///   and the stop keep theta = 0 (a parallel pinch, y = q_p); once an object blocks the proximal
///   phalanx, the rest of the actuator's travel curls the distal phalanx (an encompassing
///   grasp). A contact on the distal phalanx at a height h above its joint keeps the pinch when
///   h >= c L_p cos(q_p) (the "equilibrium line", L_p the proximal phalanx length).

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp_sim/objects/object_model.h"

namespace grasp::sim {

/// A collision box of a link, posed in the link frame L.
struct HandBox {
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  ///< box centre and axes in L
  Eigen::Vector3d half_extents_m{0, 0, 0};
};

/// One rigid link. Link 0 is the root (the palm); its frame is the hand frame H. A link joined to
/// its parent by a URDF fixed joint is merged into it (its mass, inertia and geometry combined).
struct HandLink {
  std::string name;
  double mass_kg = 0.0;
  Eigen::Vector3d p_LLcm{0, 0, 0};  ///< centre of mass in the link frame [m]
  /// Principal axes of inertia (columns) in L: the identity when the URDF's tensor is diagonal in
  /// L, else the diagonalised tensor's eigenvectors (a right-handed frame).
  Eigen::Matrix3d R_LI = Eigen::Matrix3d::Identity();
  Eigen::Vector3d inertia_diag{0, 0, 0};  ///< principal inertia about the COM, axes R_LI [kg m^2]
  std::vector<HandBox> boxes;
  /// The other collision geometry, each part posed in L by its X_OP: the convex parts of a mesh
  /// (kHull, from the objects' decomposition and its cache), spheres and cylinders (along z_P, as
  /// URDF has them).
  std::vector<ConvexPart> parts;

  /// Points whose convex hull is the link's collision geometry, in L: the boxes' corners, the
  /// hulls' points, 6 points per sphere and 32 per cylinder (its rims; within 0.5% of its radius).
  Eigen::Matrix3Xd CollisionPoints_L() const;
  /// The link's principal frame Cm in L: origin at the centre of mass, axes R_LI. Bullet's link
  /// frame is this frame.
  Eigen::Isometry3d X_LCm() const;
};

/// A joint: revolute (its position is an angle [rad]) or prismatic (a travel along the axis [m];
/// every field named `_rad` below is then in metres). Joint k moves link k + 1 (so it is also
/// Bullet multibody link k).
struct HandJoint {
  enum class Type { kRevolute, kPrismatic };
  std::string name;
  Type type = Type::kRevolute;
  int parent_link = -1;  ///< index into HandDescription::links
  int child_link = -1;   ///< index into HandDescription::links (always joint index + 1)
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in the parent link frame
  Eigen::Vector3d axis_J{0, 0, 1};  ///< unit rotation axis in the joint (= child link) frame
  double lower_rad = 0.0;
  double upper_rad = 0.0;
  double effort_n_m = 0.0;      ///< torque limit [N m]
  double velocity_rad_s = 0.0;  ///< speed limit [rad/s]
  int mimic_leader = -1;        ///< index of the leader joint, -1 if actuated/independent
  double mimic_multiplier = 1.0;
  double mimic_offset_rad = 0.0;
  /// False for a <mimic> follower whose own <limit> excludes where its leader's range puts it
  /// (the ROS convention: joint_state_publisher and MoveIt place a follower at multiplier q +
  /// offset and never clamp it); the follower is then bounded by its leader's limit only.
  bool limit_enforced = true;

  bool prismatic() const { return type == Type::kPrismatic; }
  /// The joint's own motion at position q: a rotation about, or a translation along, axis_J.
  Eigen::Isometry3d Motion(double q) const;
};

/// A frame of the URDF in the frame of the hand link that carries it: the link itself, or a link
/// merged into it through fixed joints.
struct LinkFrame {
  int link = -1;  ///< index into HandDescription::links
  Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();
};

/// A tactile pad: its frame P in the frame of the link it is mounted on.
struct PadMount {
  std::string name;
  int link = -1;  ///< index into HandDescription::links
  Eigen::Isometry3d X_LP = Eigen::Isometry3d::Identity();
};

/// Hand-level parameters of the single actuator (hand YAML, section `actuator`). Its position is
/// the driven joint's angle (mimic hands) or the fingers' common drive coordinate y (adaptive
/// hands) [rad].
struct ActuatorSpec {
  int joint = -1;                    ///< the driven joint (mimic hands); -1 for adaptive hands
  double closing_speed_rad_s = 0.6;  ///< commanded speed while closing [rad/s]
  double opening_speed_rad_s = 1.5;  ///< speed limit while opening [rad/s]
  double force_limit_n = 40.0;       ///< nominal normal force per pad at stall [N]
  double lever_arm_m = 0.11;         ///< mimic hands: joint axis to pad centre; adaptive: L_p [m]
  double stall_speed_rad_s = 0.02;   ///< stall when |speed| stays below this [rad/s]
  double stall_time_s = 0.08;        ///< ... for this long [s]
  double position_gain = 0.3;        ///< Bullet motor position gain for preshape moves [-]
  double open_position_rad = 0.0;    ///< fully open
  double closed_position_rad = 1.0;  ///< closing limit

  /// Motor torque limit [N m]: two pads share the one motor, 2 * force_limit_n * lever_arm_m.
  /// (Adaptive hands: the pinch force of straight fingers is force_limit_n.)
  double max_torque_n_m() const { return 2.0 * force_limit_n * lever_arm_m; }
};

/// One underactuated finger (hand YAML `fingers:`): see the file comment.
struct AdaptiveFinger {
  int proximal_joint = -1;  ///< driven through the transmission
  int distal_joint = -1;    ///< sprung; the phalanx is parallel to the palm at q_d = -q_p
};

/// The mechanism all adaptive fingers share (hand YAML `finger_mechanism:`).
struct FingerMechanism {
  double transmission_ratio = 0.125;               ///< c: drive coordinate y = q_p + c theta [-]
  double spring_rate_n_m_rad = 0.039;              ///< torsion spring stiffness on theta [N m/rad]
  double spring_preload_rad = 1.5707963267948966;  ///< spring wind-up at theta = 0 [rad]
  double max_curl_rad = 1.4;  ///< theta <= this: the distal phalanx's inner stop [rad]

  /// Spring torque opposing the curl at `theta_rad` [N m]: k (preload + theta).
  double SpringTorque(double theta_rad) const {
    return spring_rate_n_m_rad * (spring_preload_rad + theta_rad);
  }
};

/// The compliant skin of the finger links (hand YAML `skin:`): a soft contact and torsional
/// friction from the contact patch (the soft-finger model of Ciocarlie, Lackner and Allen 2007,
/// as in GraspIt!: the largest torsional moment over mu N is 8 sqrt(a b) / 15 for a patch with
/// semi-axes a, b).
struct SkinSpec {
  bool enabled = false;                  ///< false: rigid links without torsional friction
  double contact_stiffness_n_m = 1.0e4;  ///< normal stiffness of one contact point [N/m]
  double contact_damping_n_s_m = 40.0;   ///< normal damping of one contact point [N s/m]
  double patch_semi_axis_a_m = 0.005;    ///< nominal contact patch, semi-axis a [m]
  double patch_semi_axis_b_m = 0.005;    ///< ... and b [m]

  /// Torsional friction length 8 sqrt(a b) / 15 [m]: the largest spin moment is it x mu N.
  double torsional_friction_length_m() const;
};

/// Everything needed to build and reason about the hand, without Bullet.
struct HandDescription {
  std::string name;                 ///< URDF robot name
  std::filesystem::path urdf_file;  ///< where it came from (for messages)
  std::vector<HandLink> links;      ///< links[0] is the root (palm, frame H)
  std::vector<HandJoint> joints;    ///< joints[k].child_link == k + 1
  /// Links merged into another through fixed joints, by name, with their frame in it.
  std::vector<std::pair<std::string, LinkFrame>> merged_links;
  /// What the loader did that a user should know (a merged link, an unenforced follower limit),
  /// one sentence each; the CLI prints them when it loads the hand.
  std::vector<std::string> notes;
  std::vector<PadMount> pads;
  ActuatorSpec actuator;
  std::vector<AdaptiveFinger> fingers;  ///< empty: the joints follow the actuator by <mimic>
  FingerMechanism mechanism;            ///< used when `fingers` is not empty
  SkinSpec skin;
  double link_friction = 1.0;  ///< Coulomb friction of all hand links [-]

  /// True for a hand of adaptive fingers (see the file comment).
  bool adaptive() const { return !fingers.empty(); }
  /// Drive coordinate y = q_p + c (q_p + q_d) of adaptive finger `f` at joint positions `q`.
  double FingerDrive(int f, const Eigen::VectorXd& q) const;
  /// Curl theta = q_p + q_d of adaptive finger `f` at joint positions `q` [rad].
  double FingerCurl(int f, const Eigen::VectorXd& q) const;
  /// The actuator position at joint positions `q`: the driven joint's angle, or the mean drive
  /// coordinate of the adaptive fingers [rad].
  double ActuatorPosition(const Eigen::VectorXd& q) const;
  /// Mean z_H of the frames of the fingertip links (links without children, at their joints) at
  /// joint positions `q`: how deep the fingertips reach along the approach axis [m].
  double FingertipJointDepth(const Eigen::VectorXd& q) const;
  /// Length of adaptive finger `f`'s proximal phalanx, joint axis to joint axis [m].
  double ProximalLength(int f) const;

  /// Index of the link or joint with this name, or -1.
  int FindLink(const std::string& link_name) const;
  /// The frame of the URDF link `link_name` (a hand link or one merged into it), or link -1.
  LinkFrame FindLinkFrame(const std::string& link_name) const;
  int FindJoint(const std::string& joint_name) const;

  /// Forward kinematics: pose of every link frame in H for joint positions `q` (one per joint).
  /// Throws std::invalid_argument if q has the wrong size.
  std::vector<Eigen::Isometry3d> LinkPosesInHand(const Eigen::VectorXd& q) const;
  /// X_HP of every pad for joint positions `q`.
  std::vector<Eigen::Isometry3d> PadPosesInHand(const Eigen::VectorXd& q) const;
  /// Joint positions implied by the actuator position in free air (the kinematic ideal; the
  /// simulation measures its own): mimic relations, or adaptive fingers at a parallel pinch
  /// (q_p = actuator_rad, q_d = -q_p).
  Eigen::VectorXd JointPositionsForActuator(double actuator_rad) const;
};

}  // namespace grasp::sim
