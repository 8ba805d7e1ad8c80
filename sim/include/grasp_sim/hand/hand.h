#pragma once
/// @file
/// The simulated underactuated hand: a floating-base btMultiBody built from a HandDescription.
///
/// - Coupling: every `<mimic>` joint is tied to its leader by a btMultiBodyGearConstraint
///   (q_follower - multiplier * q_leader = offset) with position feedback
///   (PhysicsConfig::mimic_erp) so that it does not drift, and an impulse bound of the follower's
///   URDF effort x time step.
/// - Actuator: one btMultiBodyJointMotor on the driven joint; its max impulse per step is the
///   torque limit (ActuatorSpec::max_torque_n_m) x time step. Closing is velocity control until
///   stall; opening is a position target moved at the opening speed.
/// - Motion: the palm (the base) is held by a btMultiBodyFixedConstraint to a target frame in W
///   that the caller moves each step; the constraint's impulse is bounded (SetMotionForceLimit), so
///   contacts stay physical. Gravity on all hand links is compensated each step.
/// - Sensing: joint positions are the measured (simulated) ones; PadPosesInHand() is forward
///   kinematics of the URDF at those measured positions, which is what a robot knows.
///
/// The Hand must be destroyed before its World.

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp_sim/hand/urdf_hand_loader.h"
#include "grasp_sim/world/world.h"

class btMultiBody;
class btMultiBodyConstraint;
class btMultiBodyLinkCollider;
class btCollisionObject;
class btManifoldPoint;

namespace grasp::sim {

/// Names of the entries of Hand::proprioception() for `hand`: one "<joint>_rad" per joint, then
/// "actuator_rad" and "opening_m".
std::vector<std::string> HandProprioceptionNames(const HandDescription& hand);

/// How a hand is being driven (Hand::control, Hand::SetControl): the arm's pose target and the
/// actuator's command. With the multibody's state (World::SaveState) it is all a hand's next
/// steps depend on.
struct HandControl {
  Eigen::Isometry3d X_WH_target = Eigen::Isometry3d::Identity();
  bool position_mode = true;       ///< moving to a position (else closing at a speed)
  double position_goal_rad = 0.0;  ///< the position mode's goal [rad]
  double position_now_rad = 0.0;   ///< its ramped target this step [rad]
  /// The actuator row's last targets: velocity, its gain, position, its gain.
  std::array<double, 4> command{};
};

class Hand {
 public:
  /// Adds the hand to `world` with its frame H at `X_WH` and the actuator at `actuator_rad`
  /// (joints set kinematically consistent with the mimic relations, at rest).
  Hand(World& world, HandDescription description, const Eigen::Isometry3d& X_WH,
       double actuator_rad);
  ~Hand();
  Hand(const Hand&) = delete;
  Hand& operator=(const Hand&) = delete;

  const HandDescription& description() const { return description_; }

  /// Measured pose of the hand frame H in W.
  Eigen::Isometry3d X_WH() const;
  /// The frame the motion constraint pulls H toward.
  const Eigen::Isometry3d& pose_target() const { return X_WH_target_; }
  void SetPoseTarget(const Eigen::Isometry3d& X_WH_target);
  /// Bound of the motion constraint's force [N] (impulse per step = force x time step).
  void SetMotionForceLimit(double max_force_n);
  /// The load on the wrist in the last step, as an ideal six-axis wrist sensor at H reads it: the
  /// force [N] and torque [N m] about H's origin that the palm applies to the arm, both in H
  /// (the motion constraint's impulses over the time step). The hand links' weight is
  /// compensated (never in it), so it is the sensor tared with the hand empty: a held object's
  /// weight w at its centre of mass r reads (w, r x w).
  Eigen::Matrix<double, 6, 1> WristWrench() const;

  /// The pose target and the actuator's command (HandControl).
  HandControl control() const;
  /// Drives the hand as `control` says, as if the commands that led to it had been given.
  void SetControl(const HandControl& control);

  /// Close at `speed_rad_s` (actuator joint speed) with the actuator torque limit.
  void CommandClose(double speed_rad_s);
  /// Move the actuator to `actuator_rad` at the opening speed limit, torque limited.
  void CommandPosition(double actuator_rad);
  /// True unless a CommandPosition is still ramping its target toward its goal.
  bool actuator_ramp_done() const {
    return !position_mode_ || position_now_rad_ == position_goal_rad_;
  }

  /// Measured joint positions [rad] / velocities [rad/s], in the order of description().joints.
  Eigen::VectorXd joint_positions() const;
  Eigen::VectorXd joint_velocities() const;
  double actuator_position() const;
  double actuator_velocity() const;
  /// Distance between the pad centres along x_H from the measured joints [m].
  double opening_m() const;
  /// Joint positions, actuator position and opening (see ProprioceptionNames()).
  Eigen::VectorXd proprioception() const;
  std::vector<std::string> ProprioceptionNames() const {
    return HandProprioceptionNames(description_);
  }
  /// Largest |q_follower - (multiplier q_leader + offset)| over the mimic joints [rad].
  double MaxMimicErrorRad() const;

  /// X_HP of every pad, forward kinematics at the measured joint positions.
  std::vector<Eigen::Isometry3d> PadPosesInHand() const;
  /// Bullet multibody link index of every pad's link (the palm would be -1).
  std::vector<int> pad_link_indices() const;
  /// Bullet link index of description link `hand_link` (hand_link - 1; -1 for the palm).
  static int BulletLinkIndex(int hand_link) { return hand_link - 1; }

  /// Hand links (description indices) that touch `body` closer than `distance_m`.
  std::vector<int> LinksTouching(const btCollisionObject* body, double distance_m) const;
  /// Hand links (description indices) in contact with `body`: the solver applied a normal
  /// impulse between them in the last step (the force that scales a pad's image,
  /// docs/tactile.md). Unlike LinksTouching, a link merely near `body` is not in it.
  std::vector<int> LinksPressing(const btCollisionObject* body) const;

  btMultiBody* multibody() const { return multibody_.get(); }
  /// Collider of description link `hand_link` (0 = palm).
  btMultiBodyLinkCollider* collider(int hand_link) const;

 private:
  // Hand links with a manifold point against `body` for which `pick` holds, sorted.
  std::vector<int> LinksWhere(const btCollisionObject* body,
                              const std::function<bool(const btManifoldPoint&)>& pick) const;
  struct Impl;
  using AddConstraint = std::function<void(std::unique_ptr<btMultiBodyConstraint>)>;
  void BuildMultiBody(const Eigen::Isometry3d& X_WH, double actuator_rad);
  void BuildColliders();
  void BuildConstraints();
  void BuildMimicConstraints(const AddConstraint& add);
  void BuildFingerConstraints(const AddConstraint& add);
  void PreStep();
  void SizeTorsionalFriction();

  World& world_;
  HandDescription description_;
  std::unique_ptr<btMultiBody> multibody_;
  std::unique_ptr<Impl> impl_;
  Eigen::Isometry3d X_WH_target_ = Eigen::Isometry3d::Identity();
  bool position_mode_ = true;
  double position_goal_rad_ = 0.0;
  double position_now_rad_ = 0.0;
  int callback_id_ = -1;
  int pre_solve_id_ = -1;
};

}  // namespace grasp::sim
