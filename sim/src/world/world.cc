#include "grasp_sim/world/world.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "grasp/common/error.h"
#include "world/bullet_conversions.h"
#include "world/part_shape.h"

namespace grasp::sim {
namespace {

// Collision margin of every object shape [m]. Bullet's default (4 cm) would inflate hulls visibly;
// 1 mm keeps the GJK/EPA contact generation robust while staying below the tactile layer depth.
constexpr double kShapeMargin = 0.001;
// Perturbation iterations / minimum manifold size of Bullet's multi-point contact generation.
constexpr int kMultipointIterations = 3;
constexpr int kMultipointThreshold = 3;

void Require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

bool Finite(const btVector3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace

std::unique_ptr<btCollisionShape> MakePartShape(const ConvexPart& part, double margin_m,
                                                const std::string& where) {
  std::unique_ptr<btCollisionShape> shape;
  switch (part.kind) {
    case ConvexPart::Kind::kHull: {
      Require(part.points_P.cols() >= 4 && part.points_P.allFinite(),
              where + ": hull needs at least 4 finite points, has " +
                  std::to_string(part.points_P.cols()));
      auto hull = std::make_unique<btConvexHullShape>();
      for (int i = 0; i < part.points_P.cols(); ++i) {
        hull->addPoint(ToBullet(Eigen::Vector3d(part.points_P.col(i))), false);
      }
      hull->recalcLocalAabb();
      shape = std::move(hull);
      break;
    }
    case ConvexPart::Kind::kBox:
      Require((part.half_extents_m.array() > 0).all() && part.half_extents_m.allFinite(),
              where + ": box half extents must be positive");
      shape = std::make_unique<btBoxShape>(ToBullet(part.half_extents_m));
      break;
    case ConvexPart::Kind::kSphere:
      Require(part.radius_m > 0 && std::isfinite(part.radius_m),
              where + ": sphere radius must be positive");
      shape = std::make_unique<btSphereShape>(part.radius_m);
      break;
    case ConvexPart::Kind::kCylinder:
      Require(part.radius_m > 0 && part.half_height_m > 0,
              where + ": cylinder radius and half height must be positive");
      shape = std::make_unique<btCylinderShapeZ>(
          btVector3(part.radius_m, part.radius_m, part.half_height_m));
      break;
  }
  if (part.kind != ConvexPart::Kind::kSphere) shape->setMargin(margin_m);
  return shape;
}

std::string ToString(SimStatus status) {
  switch (status) {
    case SimStatus::kOk: return "ok";
    case SimStatus::kNonFinite: return "non_finite";
    case SimStatus::kExplodingVelocity: return "exploding_velocity";
    case SimStatus::kBelowTable: return "below_table";
  }
  return "unknown";
}

void PhysicsConfig::Validate() const {
  auto bad = [](const std::string& field, double value) {
    std::ostringstream os;
    os << "physics config: " << field << " = " << value << " is out of range";
    throw InputError(os.str());
  };
  if (!(time_step_s > 0 && time_step_s <= 1.0 / 240.0))
    bad("time_step_s (needs (0, 1/240])", time_step_s);
  if (solver_iterations < 1 || solver_iterations > 10000)
    bad("solver_iterations", solver_iterations);
  if (!(articulated_warmstarting >= 0 && articulated_warmstarting <= 1))
    bad("articulated_warmstarting (needs [0, 1])", articulated_warmstarting);
  if (!std::isfinite(gravity_m_s2)) bad("gravity_m_s2", gravity_m_s2);
  if (!(erp > 0 && erp <= 1)) bad("erp (needs (0, 1])", erp);
  if (!(mimic_erp >= 0 && mimic_erp <= 10)) bad("mimic_erp (needs [0, 10])", mimic_erp);
  if (!((table_half_extents_m.array() > 0).all()))
    bad("table_half_extents_m", table_half_extents_m.minCoeff());
  if (!(table_friction >= 0)) bad("table_friction", table_friction);
  if (!(table_spinning_friction_m >= 0 && table_spinning_friction_m < 0.1))
    bad("table_spinning_friction_m (needs [0, 0.1))", table_spinning_friction_m);
  if (!(object_rolling_friction_m >= 0 && object_rolling_friction_m < 0.1))
    bad("object_rolling_friction_m (needs [0, 0.1))", object_rolling_friction_m);
  if (!(fault_max_speed_m_s > 0)) bad("fault_max_speed_m_s", fault_max_speed_m_s);
  if (!std::isfinite(fault_min_z_m)) bad("fault_min_z_m", fault_min_z_m);
}

// Convex-convex contacts without Bullet's perturbed multi-point generation between a true sphere
// (btSphereShape) and a collider with its own contact stiffness (the hand's skin), with it for
// every other pair. The perturbation rotates one shape by up to 22 degrees and keeps the points it
// then finds: a sphere on a pad always touches in one point, and the extra points (measured: 3,
// 11-14 mm around it) would resist spin like a patch of that size whatever the load. There the
// skin's torsional friction (sized from the patch, Hand) holds the spin instead. Polyhedra (the
// YCB hulls) keep the multi-point manifold: their facets do touch over an area.
class SkinAwareConvexConvexCreateFunc : public btCollisionAlgorithmCreateFunc {
 public:
  explicit SkinAwareConvexConvexCreateFunc(btConvexConvexAlgorithm::CreateFunc* multipoint)
      : multipoint_(multipoint), single_point_(multipoint->m_pdSolver) {}
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override {
    const int skin = btCollisionObject::CF_HAS_CONTACT_STIFFNESS_DAMPING;
    const auto soft = [&](const btCollisionObjectWrapper* w) {
      return (w->getCollisionObject()->getCollisionFlags() & skin) != 0;
    };
    const auto sphere = [](const btCollisionObjectWrapper* w) {
      return w->getCollisionShape()->getShapeType() == SPHERE_SHAPE_PROXYTYPE;
    };
    const bool point = (soft(body0) && sphere(body1)) || (soft(body1) && sphere(body0));
    return (point ? &single_point_ : multipoint_)->CreateCollisionAlgorithm(info, body0, body1);
  }

 private:
  btConvexConvexAlgorithm::CreateFunc* multipoint_;
  btConvexConvexAlgorithm::CreateFunc single_point_;
};

// The Bullet world with one hook: callbacks that run after collision detection and before the
// solve, when this step's contact points exist (e.g. to size their torsional friction).
class HookedMultiBodyWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;
  void solveConstraints(btContactSolverInfo& info) override {
    for (auto& [id, callback] : pre_solve) callback();
    btMultiBodyDynamicsWorld::solveConstraints(info);
  }
  std::vector<std::pair<int, std::function<void()>>> pre_solve;
};

struct World::Impl {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  std::unique_ptr<SkinAwareConvexConvexCreateFunc> convex_convex;
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<HookedMultiBodyWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
};

World::World(const PhysicsConfig& config) : config_(config), impl_(std::make_unique<Impl>()) {
  config_.Validate();
  // Convex-convex pairs (hulls, cylinders) otherwise add one contact point per step; perturbed
  // multi-point generation fills the manifold at once so that a pad-object contact has a patch and
  // resists torsion. Box-box pairs use Bullet's box-box detector (up to 4 points) anyway.
  impl_->collision_config.setConvexConvexMultipointIterations(kMultipointIterations,
                                                              kMultipointThreshold);
  impl_->collision_config.setPlaneConvexMultipointIterations(kMultipointIterations,
                                                             kMultipointThreshold);
  auto* multipoint = static_cast<btConvexConvexAlgorithm::CreateFunc*>(
      impl_->collision_config.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE,
                                                              CONVEX_HULL_SHAPE_PROXYTYPE));
  impl_->convex_convex = std::make_unique<SkinAwareConvexConvexCreateFunc>(multipoint);
  for (int i = 0; i < MAX_BROADPHASE_COLLISION_TYPES; ++i) {
    for (int j = 0; j < MAX_BROADPHASE_COLLISION_TYPES; ++j) {
      if (impl_->collision_config.getCollisionAlgorithmCreateFunc(i, j) == multipoint) {
        impl_->dispatcher.registerCollisionCreateFunc(i, j, impl_->convex_convex.get());
      }
    }
  }
  impl_->world = std::make_unique<HookedMultiBodyWorld>(&impl_->dispatcher, &impl_->broadphase,
                                                        &impl_->solver, &impl_->collision_config);
  auto* w = impl_->world.get();
  w->setGravity(btVector3(0, 0, config_.gravity_m_s2));
  btContactSolverInfo& info = w->getSolverInfo();
  info.m_numIterations = config_.solver_iterations;
  info.m_erp = config_.erp;
  info.m_erp2 = config_.erp;
  info.m_timeStep = config_.time_step_s;
  if (config_.articulated_warmstarting > 0) {
    // Or-ed in: assigning m_solverMode would drop the flags the spinning friction needs
    // (docs/hand.md).
    info.m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
    info.m_articulatedWarmstartingFactor = config_.articulated_warmstarting;
  }

  auto table_shape = std::make_unique<btBoxShape>(ToBullet(config_.table_half_extents_m));
  btRigidBody::btRigidBodyConstructionInfo ci(0.0, nullptr, table_shape.get());
  auto table = std::make_unique<btRigidBody>(ci);
  btTransform X_WT = btTransform::getIdentity();
  X_WT.setOrigin(btVector3(0, 0, -config_.table_half_extents_m.z()));
  table->setWorldTransform(X_WT);
  table->setFriction(config_.table_friction);
  table->setSpinningFriction(config_.table_spinning_friction_m);
  w->addRigidBody(table.get(), collision_group::kStatic,
                  collision_group::kObject | collision_group::kHand);
  impl_->shapes.push_back(std::move(table_shape));
  impl_->bodies.push_back(std::move(table));
}

World::~World() {
  for (auto& body : impl_->bodies) impl_->world->removeRigidBody(body.get());
}

ObjectHandle World::AddObject(const ObjectModel& model, const Eigen::Isometry3d& X_WO) {
  const std::string where = "object '" + model.id + "'";
  Require(!model.parts.empty(), where + ": has no collision parts");
  Require(model.mass_kg > 0 && std::isfinite(model.mass_kg),
          where + ": mass_kg = " + std::to_string(model.mass_kg) + " must be positive");
  Require(model.I_O.allFinite() &&
              (model.I_O - model.I_O.transpose()).norm() <= 1e-9 * model.I_O.norm(),
          where + ": inertia I_O must be finite and symmetric");
  Require(model.friction >= 0 && std::isfinite(model.friction), where + ": friction must be >= 0");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(model.I_O);
  Require(eig.eigenvalues().minCoeff() > 0, where + ": inertia I_O is not positive definite");
  Eigen::Matrix3d R_OB = eig.eigenvectors();
  if (R_OB.determinant() < 0) R_OB.col(2) *= -1.0;
  Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();
  X_OB.linear() = R_OB;

  auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(model.parts.size()));
  for (size_t i = 0; i < model.parts.size(); ++i) {
    auto child = MakePartShape(model.parts[i], kShapeMargin, where + " part " + std::to_string(i));
    const Eigen::Isometry3d X_BP = X_OB.inverse() * model.parts[i].X_OP;
    compound->addChildShape(ToBullet(X_BP), child.get());
    impl_->shapes.push_back(std::move(child));
  }
  btRigidBody::btRigidBodyConstructionInfo ci(model.mass_kg, nullptr, compound.get(),
                                              ToBullet(Eigen::Vector3d(eig.eigenvalues())));
  auto body = std::make_unique<btRigidBody>(ci);
  body->setWorldTransform(ToBullet(Eigen::Isometry3d(X_WO * X_OB)));
  body->setFriction(model.friction);
  // Bullet combines rolling friction as r_0 mu_1 + r_1 mu_0 and spinning friction likewise; on
  // rigid-rigid contacts (object on table) it solves the spinning row only when the combined
  // rolling friction is > 0, hence a small rolling resistance on every object.
  body->setRollingFriction(config_.object_rolling_friction_m);
  body->setActivationState(DISABLE_DEACTIVATION);
  impl_->world->addRigidBody(
      body.get(), collision_group::kObject,
      collision_group::kStatic | collision_group::kObject | collision_group::kHand);
  objects_.push_back({body.get(), X_OB.inverse()});
  impl_->shapes.push_back(std::move(compound));
  impl_->bodies.push_back(std::move(body));
  return ObjectHandle{static_cast<int>(objects_.size()) - 1};
}

const World::ObjectEntry& World::entry(ObjectHandle handle) const {
  if (handle.index < 0 || handle.index >= num_objects()) {
    throw std::invalid_argument("World: unknown object handle " + std::to_string(handle.index));
  }
  return objects_[static_cast<size_t>(handle.index)];
}

Eigen::Isometry3d World::object_pose(ObjectHandle handle) const {
  const ObjectEntry& e = entry(handle);
  return ToEigen(e.body->getWorldTransform()) * e.X_BO;
}

Eigen::Vector3d World::object_linear_velocity(ObjectHandle handle) const {
  return ToEigen(entry(handle).body->getLinearVelocity());
}

Eigen::Vector3d World::object_angular_velocity(ObjectHandle handle) const {
  return ToEigen(entry(handle).body->getAngularVelocity());
}

void World::SetObjectPose(ObjectHandle handle, const Eigen::Isometry3d& X_WO) {
  const ObjectEntry& e = entry(handle);
  e.body->setWorldTransform(ToBullet(Eigen::Isometry3d(X_WO * e.X_BO.inverse())));
  e.body->setLinearVelocity(btVector3(0, 0, 0));
  e.body->setAngularVelocity(btVector3(0, 0, 0));
}

btRigidBody* World::object_body(ObjectHandle handle) const { return entry(handle).body; }

int World::AddPreStepCallback(std::function<void()> callback) {
  pre_step_.emplace_back(next_callback_id_, std::move(callback));
  return next_callback_id_++;
}

void World::RemovePreStepCallback(int id) {
  std::erase_if(pre_step_, [id](const auto& entry_) { return entry_.first == id; });
}

int World::AddPreSolveCallback(std::function<void()> callback) {
  impl_->world->pre_solve.emplace_back(next_callback_id_, std::move(callback));
  return next_callback_id_++;
}

void World::RemovePreSolveCallback(int id) {
  std::erase_if(impl_->world->pre_solve, [id](const auto& entry_) { return entry_.first == id; });
}

SimStatus World::Step() {
  for (auto& [id, callback] : pre_step_) callback();
  // maxSubSteps = 0: exactly one step of exactly time_step_s, no interpolation or accumulation.
  impl_->world->stepSimulation(config_.time_step_s, 0, config_.time_step_s);
  ++num_steps_;
  TrackTablePenetration();
  return CheckHealth();
}

void World::TrackTablePenetration() {
  const btCollisionObject* table_body = table();
  btDispatcher* dispatcher = impl_->world->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const btCollisionObject* other = manifold->getBody0() == table_body   ? manifold->getBody1()
                                     : manifold->getBody1() == table_body ? manifold->getBody0()
                                                                          : nullptr;
    if (other == nullptr || btMultiBodyLinkCollider::upcast(other) == nullptr) continue;
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      max_table_penetration_m_ =
          std::max(max_table_penetration_m_, -manifold->getContactPoint(i).getDistance());
    }
  }
}

const btCollisionObject* World::table() const { return impl_->bodies.front().get(); }

SimStatus World::StepN(long n) {
  SimStatus status = SimStatus::kOk;
  for (long i = 0; i < n && status == SimStatus::kOk; ++i) status = Step();
  return status;
}

SimStatus World::CheckHealth() const {
  const double max_speed = config_.fault_max_speed_m_s;
  for (const ObjectEntry& e : objects_) {
    const btVector3& p = e.body->getWorldTransform().getOrigin();
    const btVector3& v = e.body->getLinearVelocity();
    const btVector3& w = e.body->getAngularVelocity();
    if (!Finite(p) || !Finite(v) || !Finite(w)) return SimStatus::kNonFinite;
    if (v.length() > max_speed) return SimStatus::kExplodingVelocity;
    if (p.z() < config_.fault_min_z_m) return SimStatus::kBelowTable;
  }
  for (int i = 0; i < impl_->world->getNumMultibodies(); ++i) {
    const btMultiBody* mb = impl_->world->getMultiBody(i);
    if (!Finite(mb->getBasePos()) || !Finite(mb->getBaseVel())) return SimStatus::kNonFinite;
    if (mb->getBaseVel().length() > max_speed) return SimStatus::kExplodingVelocity;
    for (int j = 0; j < mb->getNumLinks(); ++j) {
      if (!std::isfinite(mb->getJointPos(j)) || !std::isfinite(mb->getJointVel(j)))
        return SimStatus::kNonFinite;
    }
  }
  return SimStatus::kOk;
}

btMultiBodyDynamicsWorld* World::bullet_world() const { return impl_->world.get(); }

}  // namespace grasp::sim
