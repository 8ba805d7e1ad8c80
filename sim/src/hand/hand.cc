#include "grasp_sim/hand/hand.h"

#include <algorithm>
#include <cmath>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "grasp/common/error.h"
#include "hand/joint_space_constraint.h"
#include "world/bullet_conversions.h"
#include "world/part_shape.h"

namespace grasp::sim {
namespace {

// Collision margin of the hand's boxes [m]; btBoxShape keeps the margin inside the box, so the
// geometry stays exact. 1 mm is well below every link dimension.
constexpr double kHandMargin = 0.001;
// Bound of the row that ties the fingers' drive coordinates together [N m]: the gear train of a
// real gripper is far stiffer than its motor, so several times the motor's torque.
constexpr double kFingerTieMaxTorqueNm = 100.0;
// Bound of a <mimic> follower's gear row, in multiples of the motor's torque (divided by the
// follower's multiplier, the linkage's ratio): a linkage holds its links much more firmly than the
// motor drives them, but the URDF's `effort` (often a placeholder such as 1000) does not say how.
constexpr double kLinkageTorqueFactor = 3.0;

}  // namespace

std::vector<std::string> HandProprioceptionNames(const HandDescription& hand) {
  std::vector<std::string> names;
  for (const HandJoint& j : hand.joints) names.push_back(j.name + (j.prismatic() ? "_m" : "_rad"));
  const int driven = hand.actuator.joint;
  names.push_back(driven >= 0 && hand.joints[static_cast<size_t>(driven)].prismatic()
                      ? "actuator_m"
                      : "actuator_rad");
  names.push_back("opening_m");
  return names;
}

struct Hand::Impl {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // [0] = palm
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  btMultiBodyFixedConstraint* motion = nullptr;
  btMultiBodyJointMotor* motor = nullptr;  // mimic hands: the motor on the driven joint
  // Adaptive hands: the actuator's row on the fingers' mean drive coordinate.
  internal::JointSpaceConstraint* drive = nullptr;

  std::array<double, 4> command{};  // the last Command's arguments

  // The actuator command, as a target velocity (closing) or position (preshape moves).
  void Command(double v_target, double kd, double y_target, double kp) {
    command = {v_target, kd, y_target, kp};
    if (drive != nullptr) {
      drive->SetTargets(v_target, kd, y_target, kp);
      return;
    }
    motor->setVelocityTarget(v_target, kd);
    motor->setPositionTarget(y_target, kp);
  }
};

Hand::Hand(World& world, HandDescription description, const Eigen::Isometry3d& X_WH,
           double actuator_rad)
    : world_(world), description_(std::move(description)), impl_(std::make_unique<Impl>()) {
  GRASP_DEMAND(description_.actuator.joint >= 0 || description_.adaptive(),
               "hand description without an actuator");
  BuildMultiBody(X_WH, actuator_rad);
  BuildColliders();
  BuildConstraints();
  X_WH_target_ = X_WH;
  SetPoseTarget(X_WH);
  position_goal_rad_ = position_now_rad_ = actuator_rad;
  CommandPosition(actuator_rad);
  callback_id_ = world_.AddPreStepCallback([this] { PreStep(); });
  if (description_.skin.enabled) {
    pre_solve_id_ = world_.AddPreSolveCallback([this] { SizeTorsionalFriction(); });
  }
}

Hand::~Hand() {
  world_.RemovePreStepCallback(callback_id_);
  if (pre_solve_id_ >= 0) world_.RemovePreSolveCallback(pre_solve_id_);
  btMultiBodyDynamicsWorld* w = world_.bullet_world();
  for (auto& c : impl_->constraints) w->removeMultiBodyConstraint(c.get());
  for (auto& c : impl_->colliders) w->removeCollisionObject(c.get());
  w->removeMultiBody(multibody_.get());
}

void Hand::BuildMultiBody(const Eigen::Isometry3d& X_WH, double actuator_rad) {
  const auto& links = description_.links;
  const HandLink& palm = links[0];
  multibody_ =
      std::make_unique<btMultiBody>(static_cast<int>(description_.joints.size()), palm.mass_kg,
                                    ToBullet(palm.inertia_diag), false, false);
  for (size_t k = 0; k < description_.joints.size(); ++k) {
    const HandJoint& j = description_.joints[k];
    const HandLink& parent = links[static_cast<size_t>(j.parent_link)];
    const HandLink& child = links[static_cast<size_t>(j.child_link)];
    // Bullet's link frame is the link's principal frame Cm (HandLink::X_LCm): the parent's Cm to
    // the child's at q = 0, the axis and the pivot offsets in those frames.
    const Eigen::Matrix3d R_PcCc = parent.R_LI.transpose() * j.X_PJ.linear() * child.R_LI;
    const btMatrix3x3 R_CcPc = ToBullet(Eigen::Matrix3d(R_PcCc.transpose()));
    btQuaternion rot_parent_to_this;
    R_CcPc.getRotation(rot_parent_to_this);
    const btVector3 axis = ToBullet(Eigen::Vector3d(child.R_LI.transpose() * j.axis_J));
    const btVector3 parent_com_to_pivot =
        ToBullet(Eigen::Vector3d(parent.R_LI.transpose() * (j.X_PJ.translation() - parent.p_LLcm)));
    const btVector3 pivot_to_com = ToBullet(Eigen::Vector3d(child.R_LI.transpose() * child.p_LLcm));
    if (j.prismatic()) {
      multibody_->setupPrismatic(static_cast<int>(k), child.mass_kg, ToBullet(child.inertia_diag),
                                 BulletLinkIndex(j.parent_link), rot_parent_to_this, axis,
                                 parent_com_to_pivot, pivot_to_com, true);
    } else {
      multibody_->setupRevolute(static_cast<int>(k), child.mass_kg, ToBullet(child.inertia_diag),
                                BulletLinkIndex(j.parent_link), rot_parent_to_this, axis,
                                parent_com_to_pivot, pivot_to_com, true);
    }
  }
  multibody_->finalizeMultiDof();
  multibody_->setHasSelfCollision(false);
  multibody_->setCanSleep(false);
  Eigen::Isometry3d X_WB = X_WH * palm.X_LCm();
  multibody_->setBaseWorldTransform(ToBullet(X_WB));
  const Eigen::VectorXd q = description_.JointPositionsForActuator(actuator_rad);
  for (int k = 0; k < q.size(); ++k) multibody_->setJointPos(k, q[k]);
  world_.bullet_world()->addMultiBody(multibody_.get());
}

void Hand::BuildColliders() {
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  multibody_->forwardKinematics(scratch_q, scratch_m);
  for (size_t i = 0; i < description_.links.size(); ++i) {
    const HandLink& link = description_.links[i];
    auto compound = std::make_unique<btCompoundShape>();
    for (const HandBox& box : link.boxes) {
      auto shape = std::make_unique<btBoxShape>(ToBullet(box.half_extents_m));
      shape->setMargin(kHandMargin);
      const Eigen::Isometry3d X_CmG = link.X_LCm().inverse() * box.X_LG;
      compound->addChildShape(ToBullet(X_CmG), shape.get());
      impl_->shapes.push_back(std::move(shape));
    }
    for (std::size_t p = 0; p < link.parts.size(); ++p) {
      auto shape = MakePartShape(link.parts[p], kHandMargin,
                                 "hand link '" + link.name + "' part " + std::to_string(p));
      const Eigen::Isometry3d X_CmP = link.X_LCm().inverse() * link.parts[p].X_OP;
      compound->addChildShape(ToBullet(X_CmP), shape.get());
      impl_->shapes.push_back(std::move(shape));
    }
    const int bullet_index = BulletLinkIndex(static_cast<int>(i));
    auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody_.get(), bullet_index);
    collider->setCollisionShape(compound.get());
    collider->setFriction(description_.link_friction);
    const SkinSpec& skin = description_.skin;
    if (skin.enabled && i > 0) {  // the fingers' links; the palm stays rigid
      collider->setContactStiffnessAndDamping(skin.contact_stiffness_n_m,
                                              skin.contact_damping_n_s_m);
    }
    if (bullet_index < 0) {
      multibody_->setBaseCollider(collider.get());
    } else {
      multibody_->getLink(bullet_index).m_collider = collider.get();
    }
    world_.bullet_world()->addCollisionObject(collider.get(), collision_group::kHand,
                                              collision_group::kStatic | collision_group::kObject);
    impl_->shapes.push_back(std::move(compound));
    impl_->colliders.push_back(std::move(collider));
  }
  multibody_->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
}

void Hand::BuildConstraints() {
  btMultiBody* mb = multibody_.get();
  auto add = [&](std::unique_ptr<btMultiBodyConstraint> c) {
    c->finalizeMultiDof();
    world_.bullet_world()->addMultiBodyConstraint(c.get());
    impl_->constraints.push_back(std::move(c));
  };
  for (size_t k = 0; k < description_.joints.size(); ++k) {
    const HandJoint& j = description_.joints[k];
    if (!j.limit_enforced) continue;  // a <mimic> follower its leader bounds (HandJoint)
    add(std::make_unique<btMultiBodyJointLimitConstraint>(mb, static_cast<int>(k), j.lower_rad,
                                                          j.upper_rad));
  }
  if (description_.adaptive()) {
    BuildFingerConstraints(add);
  } else {
    BuildMimicConstraints(add);
  }
  const Eigen::Isometry3d X_BH = description_.links[0].X_LCm().inverse();
  auto motion = std::make_unique<btMultiBodyFixedConstraint>(
      mb, -1, static_cast<btRigidBody*>(nullptr), ToBullet(Eigen::Vector3d(X_BH.translation())),
      btVector3(0, 0, 0), ToBullet(Eigen::Matrix3d(X_BH.linear())), btMatrix3x3::getIdentity());
  impl_->motion = motion.get();
  add(std::move(motion));
  SetMotionForceLimit(2000.0);
}

void Hand::BuildMimicConstraints(const AddConstraint& add) {
  const double dt = world_.time_step_s();
  btMultiBody* mb = multibody_.get();
  for (size_t k = 0; k < description_.joints.size(); ++k) {
    const HandJoint& j = description_.joints[k];
    const int link = static_cast<int>(k);
    if (j.mimic_leader < 0) continue;
    // Chains of mimics (d1 -> d0 -> p0) are resolved to their root so that every follower is tied
    // directly to the driven joint: a chain of gear rows converges much more slowly in PGS.
    int root = j.mimic_leader;
    double multiplier = j.mimic_multiplier, offset = j.mimic_offset_rad;
    while (description_.joints[static_cast<size_t>(root)].mimic_leader >= 0) {
      const HandJoint& leader = description_.joints[static_cast<size_t>(root)];
      offset += multiplier * leader.mimic_offset_rad;
      multiplier *= leader.mimic_multiplier;
      root = leader.mimic_leader;
    }
    // Gear row: q_A + ratio q_B = target, with A the follower and B the root leader.
    auto gear = std::make_unique<btMultiBodyGearConstraint>(
        mb, link, mb, root, btVector3(0, 0, 0), btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
        btMatrix3x3::getIdentity());
    gear->setGearRatio(-multiplier);
    gear->setRelativePositionTarget(offset);
    gear->setErp(world_.config().mimic_erp);
    // The hand YAML's force model bounds the linkage, whatever the URDF's effort.
    gear->setMaxAppliedImpulse(kLinkageTorqueFactor * description_.actuator.max_torque_n_m() /
                               std::max(1.0, std::abs(multiplier)) * dt);
    add(std::move(gear));
  }
  auto motor = std::make_unique<btMultiBodyJointMotor>(mb, description_.actuator.joint, 0.0,
                                                       description_.actuator.max_torque_n_m() * dt);
  impl_->motor = motor.get();
  add(std::move(motor));
}

// Adaptive fingers (hand_description.h): per finger a stop theta >= 0, an inner stop theta <=
// max_curl, and a tie y_f = y_0 to the first finger (the fingers share one motor); one drive row
// on the mean y is the actuator, and a stop ends its stroke. The torsion spring is a joint torque
// (PreStep).
void Hand::BuildFingerConstraints(const AddConstraint& add) {
  using internal::JointSpaceConstraint;
  const double dt = world_.time_step_s();
  btMultiBody* mb = multibody_.get();
  const double c = description_.mechanism.transmission_ratio;
  const auto& fingers = description_.fingers;
  const double n = static_cast<double>(fingers.size());
  std::vector<std::pair<int, double>> mean_drive;
  for (size_t f = 0; f < fingers.size(); ++f) {
    const int p = fingers[f].proximal_joint, d = fingers[f].distal_joint;
    add(std::make_unique<JointSpaceConstraint>(
        mb, std::vector<std::pair<int, double>>{{p, 1.0}, {d, 1.0}},
        JointSpaceConstraint::Mode::kLowerStop));
    add(std::make_unique<JointSpaceConstraint>(
        mb, std::vector<std::pair<int, double>>{{p, -1.0}, {d, -1.0}},
        JointSpaceConstraint::Mode::kLowerStop, description_.mechanism.max_curl_rad));
    mean_drive.push_back({p, (1.0 + c) / n});
    mean_drive.push_back({d, c / n});
    if (f == 0) continue;
    const int p0 = fingers[0].proximal_joint, d0 = fingers[0].distal_joint;
    auto tie = std::make_unique<JointSpaceConstraint>(
        mb, std::vector<std::pair<int, double>>{{p0, 1.0 + c}, {d0, c}, {p, -(1.0 + c)}, {d, -c}},
        JointSpaceConstraint::Mode::kDrive);
    tie->SetTargets(0.0, 1.0, 0.0, world_.config().mimic_erp * world_.config().erp);
    tie->SetMaxImpulse(kFingerTieMaxTorqueNm * dt);
    add(std::move(tie));
  }
  // The actuator's stroke ends at closed_position_rad: closed - y_mean >= 0.
  std::vector<std::pair<int, double>> stroke;
  for (const auto& [link, coefficient] : mean_drive) stroke.push_back({link, -coefficient});
  add(std::make_unique<JointSpaceConstraint>(mb, stroke, JointSpaceConstraint::Mode::kLowerStop,
                                             description_.actuator.closed_position_rad));
  auto drive =
      std::make_unique<JointSpaceConstraint>(mb, mean_drive, JointSpaceConstraint::Mode::kDrive);
  drive->SetMaxImpulse(description_.actuator.max_torque_n_m() * dt);
  impl_->drive = drive.get();
  add(std::move(drive));
}

void Hand::SetPoseTarget(const Eigen::Isometry3d& X_WH_target) {
  X_WH_target_ = X_WH_target;
  impl_->motion->setPivotInB(ToBullet(Eigen::Vector3d(X_WH_target.translation())));
  impl_->motion->setFrameInB(ToBullet(Eigen::Matrix3d(X_WH_target.linear())));
}

void Hand::SetMotionForceLimit(double max_force_n) {
  if (!(max_force_n > 0))
    throw std::invalid_argument("Hand::SetMotionForceLimit: force must be positive");
  impl_->motion->setMaxAppliedImpulse(max_force_n * world_.time_step_s());
}

Eigen::Matrix<double, 6, 1> Hand::WristWrench() const {
  // The fixed constraint's rows are three forces at the pivot (H's origin) and three torques,
  // along the axes of W; their impulses are what the target (the arm) applied to the palm. The
  // load is their opposite, turned into H (tests/sim/scene/test_lift_test.cc holds a bar still
  // and compares the reading with its weight and its moment).
  Eigen::Vector3d f_W, tau_W;
  for (int row = 0; row < 3; ++row) {
    f_W[row] = -impl_->motion->getAppliedImpulse(row) / world_.time_step_s();
    tau_W[row] = -impl_->motion->getAppliedImpulse(row + 3) / world_.time_step_s();
  }
  const Eigen::Matrix3d R_HW = X_WH().linear().transpose();
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << R_HW * f_W, R_HW * tau_W;
  return wrench;
}

HandControl Hand::control() const {
  return {X_WH_target_, position_mode_, position_goal_rad_, position_now_rad_, impl_->command};
}

void Hand::SetControl(const HandControl& control) {
  SetPoseTarget(control.X_WH_target);
  position_mode_ = control.position_mode;
  position_goal_rad_ = control.position_goal_rad;
  position_now_rad_ = control.position_now_rad;
  const auto& [v_target, kd, y_target, kp] = control.command;
  impl_->Command(v_target, kd, y_target, kp);
}

void Hand::CommandClose(double speed_rad_s) {
  position_mode_ = false;
  impl_->Command(speed_rad_s, 1.0, 0.0, 0.0);
}

void Hand::CommandPosition(double actuator_rad) {
  const ActuatorSpec& a = description_.actuator;
  if (!position_mode_) position_now_rad_ = actuator_position();
  position_mode_ = true;
  // The loader checks lower <= open < closed <= upper of every driven joint.
  position_goal_rad_ = std::clamp(actuator_rad, a.open_position_rad, a.closed_position_rad);
}

void Hand::PreStep() {
  if (position_mode_) {
    const ActuatorSpec& a = description_.actuator;
    const double max_step = a.opening_speed_rad_s * world_.time_step_s();
    position_now_rad_ += std::clamp(position_goal_rad_ - position_now_rad_, -max_step, max_step);
    impl_->Command(0.0, 1.0, position_now_rad_, a.position_gain);
  }
  // The fingers' torsion springs: a torque k (preload + theta) against each distal curl theta =
  // q_p + q_d, i.e. a generalized force -tau on both joints (the virtual work of -tau dtheta).
  if (description_.adaptive()) {
    const Eigen::VectorXd q = joint_positions();
    for (size_t f = 0; f < description_.fingers.size(); ++f) {
      const AdaptiveFinger& finger = description_.fingers[f];
      const double tau =
          description_.mechanism.SpringTorque(description_.FingerCurl(static_cast<int>(f), q));
      multibody_->addJointTorque(finger.proximal_joint, -tau);
      multibody_->addJointTorque(finger.distal_joint, -tau);
    }
  }
  // Gravity compensation: cancel the weight the world adds to every hand link this step.
  const btVector3 g = world_.bullet_world()->getGravity();
  multibody_->addBaseForce(-g * multibody_->getBaseMass());
  for (int i = 0; i < multibody_->getNumLinks(); ++i)
    multibody_->addLinkForce(i, -g * multibody_->getLinkMass(i));
}

// The soft-finger torsional friction of every finger-link contact, set on its manifold points
// before each solve. A patch of semi-axes a, b resists a spin moment of up to mu N 8 sqrt(ab)/15
// (SkinSpec). Bullet's points of one manifold already resist spin through their lateral friction
// at their distance r_i from the centre, about mu N mean(r_i): only the rest of the patch's
// moment is given to them as spinning friction, so a point contact (a sphere) gets all of it and
// a face contact, whose points span the patch, none.
// The skin's contacts get no rolling resistance: Bullet would add two rolling rows per finger
// manifold for the object's rolling_friction (0.1 mm, there only so that the table solves its
// spinning friction), a moment of 0.1 mm x mu N that the skin's patch dwarfs, and they were a
// third of the step's solver time (docs/performance.md).
void Hand::SizeTorsionalFriction() {
  const double patch_length = description_.skin.torsional_friction_length_m();
  btDispatcher* dispatcher = world_.bullet_world()->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const int n = manifold->getNumContacts();
    if (n == 0) continue;
    const auto* c0 = btMultiBodyLinkCollider::upcast(manifold->getBody0());
    const auto* c1 = btMultiBodyLinkCollider::upcast(manifold->getBody1());
    const bool on_a = c0 != nullptr && c0->m_multiBody == multibody_.get() && c0->m_link >= 0;
    const bool on_b = c1 != nullptr && c1->m_multiBody == multibody_.get() && c1->m_link >= 0;
    if (on_a == on_b) continue;  // not a finger contact, or the hand against itself
    btVector3 centre(0, 0, 0);
    for (int i = 0; i < n; ++i) centre += manifold->getContactPoint(i).getPositionWorldOnB();
    centre /= static_cast<double>(n);
    double spread = 0.0;
    for (int i = 0; i < n; ++i) {
      const btManifoldPoint& point = manifold->getContactPoint(i);
      const btVector3 d = point.getPositionWorldOnB() - centre;
      spread += (d - d.dot(point.m_normalWorldOnB) * point.m_normalWorldOnB).length() / n;
    }
    const double length = std::max(0.0, patch_length - spread);
    for (int i = 0; i < n; ++i) {
      btManifoldPoint& point = manifold->getContactPoint(i);
      point.m_combinedSpinningFriction = point.m_combinedFriction * length;
      point.m_combinedRollingFriction = 0.0;
    }
  }
}

Eigen::Isometry3d Hand::X_WH() const {
  return ToEigen(multibody_->getBaseWorldTransform()) * description_.links[0].X_LCm().inverse();
}

Eigen::VectorXd Hand::joint_positions() const {
  Eigen::VectorXd q(multibody_->getNumLinks());
  for (int k = 0; k < q.size(); ++k) q[k] = multibody_->getJointPos(k);
  return q;
}

Eigen::VectorXd Hand::joint_velocities() const {
  Eigen::VectorXd v(multibody_->getNumLinks());
  for (int k = 0; k < v.size(); ++k) v[k] = multibody_->getJointVel(k);
  return v;
}

double Hand::actuator_position() const { return description_.ActuatorPosition(joint_positions()); }
double Hand::actuator_velocity() const {
  return description_.adaptive() ? impl_->drive->Velocity()
                                 : multibody_->getJointVel(description_.actuator.joint);
}

double Hand::opening_m() const {
  const std::vector<Eigen::Isometry3d> X_HP = PadPosesInHand();
  if (X_HP.size() < 2) return 0.0;
  return X_HP[0].translation().x() - X_HP[1].translation().x();
}

Eigen::VectorXd Hand::proprioception() const {
  const Eigen::VectorXd q = joint_positions();
  Eigen::VectorXd out(q.size() + 2);
  out << q, actuator_position(), opening_m();
  return out;
}

double Hand::MaxMimicErrorRad() const {
  const Eigen::VectorXd q = joint_positions();
  double worst = 0.0;
  for (size_t k = 0; k < description_.joints.size(); ++k) {
    const HandJoint& j = description_.joints[k];
    if (j.mimic_leader < 0) continue;
    const double expected = j.mimic_multiplier * q[j.mimic_leader] + j.mimic_offset_rad;
    worst = std::max(worst, std::abs(q[static_cast<int>(k)] - expected));
  }
  return worst;
}

std::vector<Eigen::Isometry3d> Hand::PadPosesInHand() const {
  return description_.PadPosesInHand(joint_positions());
}

std::vector<int> Hand::pad_link_indices() const {
  std::vector<int> out;
  for (const PadMount& pad : description_.pads) out.push_back(BulletLinkIndex(pad.link));
  return out;
}

btMultiBodyLinkCollider* Hand::collider(int hand_link) const {
  if (hand_link < 0 || hand_link >= static_cast<int>(impl_->colliders.size())) {
    throw std::invalid_argument("Hand::collider: no link " + std::to_string(hand_link));
  }
  return impl_->colliders[static_cast<size_t>(hand_link)].get();
}

std::vector<int> Hand::LinksTouching(const btCollisionObject* body, double distance_m) const {
  return LinksWhere(body, [distance_m](const btManifoldPoint& point) {
    return point.getDistance() < distance_m;
  });
}

std::vector<int> Hand::LinksPressing(const btCollisionObject* body) const {
  return LinksWhere(body,
                    [](const btManifoldPoint& point) { return point.getAppliedImpulse() > 0.0; });
}

std::vector<int> Hand::LinksWhere(const btCollisionObject* body,
                                  const std::function<bool(const btManifoldPoint&)>& pick) const {
  std::vector<int> touching;
  btDispatcher* dispatcher = world_.bullet_world()->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const btCollisionObject* other = nullptr;
    if (manifold->getBody0() == body) other = manifold->getBody1();
    if (manifold->getBody1() == body) other = manifold->getBody0();
    if (other == nullptr) continue;  // a manifold of two other bodies
    const auto* col = btMultiBodyLinkCollider::upcast(other);
    if (col == nullptr || col->m_multiBody != multibody_.get()) continue;
    bool close = false;
    for (int p = 0; p < manifold->getNumContacts(); ++p)
      close |= pick(manifold->getContactPoint(p));
    const int hand_link = col->m_link + 1;
    if (close && std::find(touching.begin(), touching.end(), hand_link) == touching.end())
      touching.push_back(hand_link);
  }
  std::sort(touching.begin(), touching.end());
  return touching;
}

}  // namespace grasp::sim
