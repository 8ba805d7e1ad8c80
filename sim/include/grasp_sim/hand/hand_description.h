#pragma once
/// @file
/// A hand as the rest of the simulator sees it, without Bullet: links, revolute joints (with
/// `<mimic>` couplings), the tactile pads' mounts and the actuator. Read from the hand's URDF and
/// hand YAML by `urdf_hand_loader.h`.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp::sim {

/// A collision box of a link, posed in the link frame L.
struct HandBox {
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  ///< box centre and axes in L
  Eigen::Vector3d half_extents_m{0, 0, 0};
};

/// One rigid link. Link 0 is the root (the palm); its frame is the hand frame H.
struct HandLink {
  std::string name;
  double mass_kg = 0.0;
  Eigen::Vector3d p_LLcm{0, 0, 0};        ///< centre of mass in the link frame [m]
  Eigen::Vector3d inertia_diag{0, 0, 0};  ///< principal inertia about the COM, axes of L [kg m^2]
  std::vector<HandBox> boxes;
};

/// A revolute joint; joint k moves link k + 1 (so it is also Bullet multibody link k).
struct HandJoint {
  std::string name;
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
};

/// A tactile pad: its frame P in the frame of the link it is mounted on.
struct PadMount {
  std::string name;
  int link = -1;  ///< index into HandDescription::links
  Eigen::Isometry3d X_LP = Eigen::Isometry3d::Identity();
};

/// Hand-level parameters of the single actuator (hand YAML, section `actuator`).
struct ActuatorSpec {
  int joint = -1;                    ///< the driven joint
  double closing_speed_rad_s = 0.6;  ///< commanded speed while closing [rad/s]
  double opening_speed_rad_s = 1.5;  ///< speed limit while opening [rad/s]
  double force_limit_n = 40.0;       ///< nominal normal force per pad at stall [N]
  double lever_arm_m = 0.11;         ///< joint axis to pad centre [m]
  double stall_speed_rad_s = 0.02;   ///< stall when |speed| stays below this [rad/s]
  double stall_time_s = 0.08;        ///< ... for this long [s]
  double position_gain = 0.3;        ///< Bullet motor position gain for preshape moves [-]
  double open_position_rad = 0.0;    ///< fully open
  double closed_position_rad = 1.0;  ///< closing limit

  /// Motor torque limit [N m]: two pads share the one motor, 2 * force_limit_n * lever_arm_m.
  double max_torque_n_m() const { return 2.0 * force_limit_n * lever_arm_m; }
};

/// Everything needed to build and reason about the hand, without Bullet.
struct HandDescription {
  std::string name;                 ///< URDF robot name
  std::filesystem::path urdf_file;  ///< where it came from (for messages)
  std::vector<HandLink> links;      ///< links[0] is the root (palm, frame H)
  std::vector<HandJoint> joints;    ///< joints[k].child_link == k + 1
  std::vector<PadMount> pads;
  ActuatorSpec actuator;
  double link_friction = 1.0;  ///< Coulomb friction of all hand links [-]

  /// Index of the link or joint with this name, or -1.
  int FindLink(const std::string& link_name) const;
  int FindJoint(const std::string& joint_name) const;

  /// Forward kinematics: pose of every link frame in H for joint positions `q` (one per joint).
  /// Throws std::invalid_argument if q has the wrong size.
  std::vector<Eigen::Isometry3d> LinkPosesInHand(const Eigen::VectorXd& q) const;
  /// X_HP of every pad for joint positions `q`.
  std::vector<Eigen::Isometry3d> PadPosesInHand(const Eigen::VectorXd& q) const;
  /// Joint positions implied by the actuator position through the mimic relations (the
  /// kinematic ideal; the simulation measures its own).
  Eigen::VectorXd JointPositionsForActuator(double actuator_rad) const;
};

}  // namespace grasp::sim
