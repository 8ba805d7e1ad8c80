#pragma once
/// @file
/// Minimal Bullet scenes for the tactile-pad tests and benchmark: fixed-base multibody "fingers"
/// whose single link slides on a prismatic joint driven by a force-limited motor, plus rigid
/// bodies to press. Header-only; needs Bullet (grasp::sim), not GoogleTest.

#include <memory>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>
#include <Eigen/Geometry>

#include "grasp_sim/tactile/tactile_pad_config.h"

namespace grasp::testing {

inline btTransform ToBtTransform(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d& p = X.translation();
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), btVector3(p.x(), p.y(), p.z()));
}

/// A multibody world at 480 Hz with 100 solver iterations (the settings the brief found to hold a
/// 0.5 kg box) and optional gravity along -z_W.
class TactileScene {
 public:
  static constexpr double kTimeStep = 1.0 / 480.0;  ///< [s]
  /// Finger link: a box collider with these half extents [m]; the pad is on its +z face.
  static constexpr double kLinkHalfX = 0.030, kLinkHalfY = 0.015, kLinkHalfZ = 0.005;
  static constexpr double kLinkMass = 0.1;  ///< [kg]

  /// One finger: the link slides along z_B of its base frame B.
  struct Finger {
    btMultiBody* body = nullptr;
    btMultiBodyLinkCollider* collider = nullptr;
    btMultiBodyJointMotor* motor = nullptr;
  };

  explicit TactileScene(double gravity_mps2 = 0.0, int solver_iterations = 100)
      : dispatcher_(&collision_config_),
        world_(&dispatcher_, &broadphase_, &solver_, &collision_config_) {
    world_.setGravity(btVector3(0, 0, -gravity_mps2));
    world_.getSolverInfo().m_numIterations = solver_iterations;
  }

  ~TactileScene() {
    for (auto& m : motors_) world_.removeMultiBodyConstraint(m.get());
    for (auto& c : colliders_) world_.removeCollisionObject(c.get());
    for (auto& b : multibodies_) world_.removeMultiBody(b.get());
    for (auto& b : bodies_) world_.removeRigidBody(b.get());
  }
  TactileScene(const TactileScene&) = delete;
  TactileScene& operator=(const TactileScene&) = delete;

  /// The pad on the finger link's +z face: X_LP = (0, 0, kLinkHalfZ), axes of the link.
  static grasp::sim::TactilePadConfig PadConfig() {
    grasp::sim::TactilePadConfig pad;
    pad.link = "finger_link";
    pad.X_LP = Eigen::Translation3d(0, 0, kLinkHalfZ) * Eigen::Isometry3d::Identity();
    return pad;
  }

  /// Adds a finger with its base at X_WB (link centre at the base for joint position 0). The motor
  /// drives the joint at `velocity_mps` along +z_B with at most `max_force_n`.
  Finger AddFinger(const Eigen::Isometry3d& X_WB, double max_force_n, double velocity_mps) {
    auto body = std::make_unique<btMultiBody>(1, 0.0, btVector3(0, 0, 0), true, false);
    const btTransform base = ToBtTransform(X_WB);
    body->setBasePos(base.getOrigin());
    body->setWorldToBaseRot(base.getRotation().inverse());
    const double a = 2 * kLinkHalfX, b = 2 * kLinkHalfY, c = 2 * kLinkHalfZ;
    const btVector3 inertia(kLinkMass * (b * b + c * c) / 12, kLinkMass * (a * a + c * c) / 12,
                            kLinkMass * (a * a + b * b) / 12);
    body->setupPrismatic(0, kLinkMass, inertia, -1, btQuaternion::getIdentity(), btVector3(0, 0, 1),
                         btVector3(0, 0, 0), btVector3(0, 0, 0), true);
    body->finalizeMultiDof();
    world_.addMultiBody(body.get());
    shapes_.push_back(std::make_unique<btBoxShape>(btVector3(kLinkHalfX, kLinkHalfY, kLinkHalfZ)));
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), 0);
    collider->setCollisionShape(shapes_.back().get());
    collider->setFriction(0.8);
    world_.addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter,
                              btBroadphaseProxy::AllFilter);
    body->getLink(0).m_collider = collider.get();
    btAlignedObjectArray<btQuaternion> scratch_q;
    btAlignedObjectArray<btVector3> scratch_m;
    body->forwardKinematics(scratch_q, scratch_m);
    body->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
    auto motor = std::make_unique<btMultiBodyJointMotor>(body.get(), 0, 0, velocity_mps,
                                                         max_force_n * kTimeStep);
    world_.addMultiBodyConstraint(motor.get());
    Finger finger{body.get(), collider.get(), motor.get()};
    multibodies_.push_back(std::move(body));
    colliders_.push_back(std::move(collider));
    motors_.push_back(std::move(motor));
    return finger;
  }

  /// Adds a rigid body (static when mass_kg == 0) with its frame at X_WO.
  btRigidBody* AddBody(std::unique_ptr<btCollisionShape> shape, double mass_kg,
                       const Eigen::Isometry3d& X_WO, double friction = 0.8) {
    btVector3 inertia(0, 0, 0);
    if (mass_kg > 0) shape->calculateLocalInertia(mass_kg, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass_kg, nullptr, shape.get(), inertia);
    info.m_startWorldTransform = ToBtTransform(X_WO);
    info.m_friction = friction;
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    world_.addRigidBody(body.get());
    shapes_.push_back(std::move(shape));
    bodies_.push_back(std::move(body));
    return bodies_.back().get();
  }

  /// Advances `steps` fixed steps.
  void Step(int steps) {
    for (int i = 0; i < steps; ++i) world_.stepSimulation(kTimeStep, 1, kTimeStep);
  }

  btMultiBodyDynamicsWorld* world() { return &world_; }

 private:
  btDefaultCollisionConfiguration collision_config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btMultiBodyConstraintSolver solver_;
  btMultiBodyDynamicsWorld world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBody>> multibodies_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
};

}  // namespace grasp::testing
