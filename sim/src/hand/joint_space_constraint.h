#pragma once
/// @file
/// One constraint row on a linear combination of a multibody's joint coordinates,
///
///   y = sum_k c_k q_k + y_0,   ydot = sum_k c_k qdot_k,
///
/// for what Bullet's one-joint rows (btMultiBodyJointMotor, btMultiBodyJointLimitConstraint,
/// btMultiBodyGearConstraint) cannot say: the drive of an underactuated finger's transmission
/// (y = q_proximal + c theta), the stop of its distal phalanx at parallel (theta = q_proximal +
/// q_distal >= 0) and the tie that makes two fingers share one motor (y_0 - y_1 = 0).
///
/// The row asks the solver for ydot = v_desired with
///
///   v_desired = ydot + kd (v_target - ydot) + kp (y_target - y) / dt        (drive)
///   v_desired = -y / dt  if y >= 0,  -erp y / dt  if y < 0                 (lower stop)
///
/// and bounds the impulse it applies along c to [lower, upper] (a drive: +-max torque x dt; a
/// stop: [0, inf), it can only push y up). The generalized force of an impulse lambda is
/// lambda c_k on joint k: the virtual work of a force lambda along y.

#include <utility>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace grasp::sim::internal {

class JointSpaceConstraint : public btMultiBodyConstraint {
 public:
  /// How the row turns y into a velocity target.
  enum class Mode {
    kDrive,      ///< velocity and position targets (see the file comment)
    kLowerStop,  ///< keeps y >= 0, impulse in [0, inf)
  };

  /// A row on `body` (kept by pointer; it must outlive the constraint) over the coefficients
  /// `terms` = {(Bullet link index of a one-DOF joint, c_k)} and the offset y_0. Throws
  /// std::invalid_argument for an empty row or a link index out of range.
  JointSpaceConstraint(btMultiBody* body, std::vector<std::pair<int, double>> terms, Mode mode,
                       double offset = 0.0);

  /// Drive targets: velocity `v_target` [unit of y / s] with gain `kd` (1 = reach it in one
  /// step), position `y_target` with gain `kp` (fraction of the error corrected per step).
  void SetTargets(double v_target, double kd, double y_target, double kp);
  /// Impulse bound per step of a drive row: |impulse| <= max_impulse.
  void SetMaxImpulse(double max_impulse);
  /// Position feedback of a stop row (fraction of a violation corrected per step).
  void SetStopErp(double erp) { stop_erp_ = erp; }

  /// y and ydot at the multibody's current state.
  double Position() const;
  double Velocity() const;
  /// Impulse the row applied in the last step (along c) [unit of y x N s].
  double LastImpulse() { return getAppliedImpulse(0); }

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(class btIDebugDraw*) override {}

 private:
  std::vector<std::pair<int, double>> terms_;
  Mode mode_;
  double offset_ = 0.0;
  double v_target_ = 0.0, kd_ = 0.0, y_target_ = 0.0, kp_ = 0.0;
  double stop_erp_ = 0.2;
};

}  // namespace grasp::sim::internal
