#include "hand/joint_space_constraint.h"

#include <limits>
#include <stdexcept>
#include <string>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace grasp::sim::internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

int CheckedFirstLink(btMultiBody* body, const std::vector<std::pair<int, double>>& terms) {
  if (body == nullptr) throw std::invalid_argument("JointSpaceConstraint: body is null");
  if (terms.empty()) throw std::invalid_argument("JointSpaceConstraint: a row needs a term");
  for (const auto& [link, c] : terms) {
    if (link < 0 || link >= body->getNumLinks() || body->getLink(link).m_dofCount != 1) {
      throw std::invalid_argument("JointSpaceConstraint: link " + std::to_string(link) +
                                  " is not a one-DOF joint of the multibody");
    }
  }
  return terms.front().first;
}

int IslandOf(const btMultiBody* body, int link) {
  const btMultiBodyLinkCollider* collider =
      link < 0 ? body->getBaseCollider() : body->getLink(link).m_collider;
  return collider != nullptr ? collider->getIslandTag() : -1;
}

}  // namespace

JointSpaceConstraint::JointSpaceConstraint(btMultiBody* body,
                                           std::vector<std::pair<int, double>> terms, Mode mode,
                                           double offset)
    : btMultiBodyConstraint(body, body, CheckedFirstLink(body, terms),
                            body->getLink(terms.front().first).m_parent, 1,
                            mode == Mode::kLowerStop, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR),
      terms_(std::move(terms)),
      mode_(mode),
      offset_(offset) {
  m_maxAppliedImpulse = mode == Mode::kLowerStop ? kInfinity : 0.0;
}

void JointSpaceConstraint::SetTargets(double v_target, double kd, double y_target, double kp) {
  v_target_ = v_target;
  kd_ = kd;
  y_target_ = y_target;
  kp_ = kp;
}

void JointSpaceConstraint::SetMaxImpulse(double max_impulse) { m_maxAppliedImpulse = max_impulse; }

double JointSpaceConstraint::Position() const {
  double y = offset_;
  for (const auto& [link, c] : terms_) y += c * m_bodyA->getJointPos(link);
  return y;
}

double JointSpaceConstraint::Velocity() const {
  double v = 0.0;
  for (const auto& [link, c] : terms_) v += c * m_bodyA->getJointVel(link);
  return v;
}

void JointSpaceConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  // The generalized velocity is (base omega, base v, qdot): joint k's entry is 6 + its offset.
  // Jacobian B (the same multibody) stays zero.
  for (const auto& [link, c] : terms_) jacobianA(0)[6 + m_bodyA->getLink(link).m_dofOffset] += c;
  m_numDofsFinalized = m_jacSizeBoth;
}

int JointSpaceConstraint::getIslandIdA() const { return IslandOf(m_bodyA, m_linkA); }

int JointSpaceConstraint::getIslandIdB() const { return IslandOf(m_bodyB, m_linkB); }

void JointSpaceConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                                btMultiBodyJacobianData& data,
                                                const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  if (m_maxAppliedImpulse == 0.0) return;  // a drive switched off
  const double dt = info.m_timeStep;
  const double y = Position();
  const double ydot = Velocity();
  double desired = 0.0, lower = -m_maxAppliedImpulse, upper = m_maxAppliedImpulse;
  if (mode_ == Mode::kDrive) {
    desired = ydot + kd_ * (v_target_ - ydot) + kp_ * (y_target_ - y) / dt;
  } else {
    desired = y >= 0.0 ? -y / dt : -stop_erp_ * y / dt;
    lower = 0.0;
    upper = kInfinity;
  }
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  const btVector3 zero(0, 0, 0);
  // posError = 0: the whole target is in `desired` (the solver adds no ERP term of its own).
  fillMultiBodyConstraint(row, data, jacobianA(0), jacobianB(0), zero, zero, zero, zero, 0.0, info,
                          lower, upper, false, 1.0, false, desired);
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
  row.m_contactNormal1.setZero();
  row.m_contactNormal2.setZero();
  row.m_relpos1CrossNormal.setZero();
  row.m_relpos2CrossNormal.setZero();
}

}  // namespace grasp::sim::internal
