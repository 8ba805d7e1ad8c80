#include "grasp_sim/world/world.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <tuple>

#include <Eigen/Eigenvalues>

#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "grasp/common/error.h"
#include "grasp/common/random.h"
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

namespace {
thread_local long thread_simulated_steps = 0;
}  // namespace

long ThreadSimulatedSteps() { return thread_simulated_steps; }

SimStatus World::Step() {
  for (auto& [id, callback] : pre_step_) callback();
  // maxSubSteps = 0: exactly one step of exactly time_step_s, no interpolation or accumulation.
  impl_->world->stepSimulation(config_.time_step_s, 0, config_.time_step_s);
  ++num_steps_;
  ++thread_simulated_steps;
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

// ---- Save and restore ---------------------------------------------------------------------

namespace world_state {

// A rigid body's motion state: what its next steps depend on beyond its shape and mass.
struct RigidBodyState {
  btTransform X_WB;
  btTransform X_WB_interpolation;
  btVector3 v, w, v_interpolation, w_interpolation;
  btScalar deactivation_time = 0.0;
  btScalar hit_fraction = 1.0;
};

struct MultiBodyState {
  btVector3 base_position, base_v, base_w;
  btQuaternion R_BW;  // world-to-base rotation, as btMultiBody stores it
  std::vector<btScalar> q, qd;
};

// A body of the world by what it is, not by where Bullet keeps it: 0 the table, 1 + i the i-th
// object, 1000 (1 + m) + 1 + link a link collider of the m-th multibody (link -1: its base).
using BodyKey = int;

// A manifold's identity: its two bodies and the shape children of its points (a compound's
// child pair has one manifold of its own).
using ManifoldKey = std::tuple<BodyKey, BodyKey, int, int, int, int>;

ManifoldKey KeyOf(BodyKey a, BodyKey b, const btManifoldPoint& p) {
  return {a, b, p.m_partId0, p.m_partId1, p.m_index0, p.m_index1};
}

void HashDouble(double x, std::uint64_t& h) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  h = Mix64(h ^ bits);
}
void HashVector(const btVector3& v, std::uint64_t& h) {
  for (int i = 0; i < 3; ++i) HashDouble(v[i], h);
}
void HashTransform(const btTransform& X, std::uint64_t& h) {
  HashVector(X.getOrigin(), h);
  for (int r = 0; r < 3; ++r) HashVector(X.getBasis()[r], h);
}

// Every field of a contact point the solver and the next collision pass read (the vectors'
// unused fourth components and the user pointer are not part of the state).
void HashPoint(const btManifoldPoint& p, std::uint64_t& h) {
  for (const btVector3* v :
       {&p.m_localPointA, &p.m_localPointB, &p.m_positionWorldOnB, &p.m_positionWorldOnA,
        &p.m_normalWorldOnB, &p.m_lateralFrictionDir1, &p.m_lateralFrictionDir2}) {
    HashVector(*v, h);
  }
  for (double x :
       {p.m_distance1, p.m_combinedFriction, p.m_combinedRollingFriction,
        p.m_combinedSpinningFriction, p.m_combinedRestitution, p.m_appliedImpulse, p.m_prevRHS,
        p.m_appliedImpulseLateral1, p.m_appliedImpulseLateral2, p.m_contactMotion1,
        p.m_contactMotion2, p.m_contactCFM, p.m_contactERP, p.m_frictionCFM}) {
    HashDouble(x, h);
  }
  for (int i :
       {p.m_partId0, p.m_partId1, p.m_index0, p.m_index1, p.m_contactPointFlags, p.m_lifeTime}) {
    h = Mix64(h ^ static_cast<std::uint64_t>(static_cast<std::int64_t>(i)));
  }
}

}  // namespace world_state

using world_state::BodyKey;
using world_state::HashDouble;
using world_state::HashPoint;
using world_state::HashTransform;
using world_state::HashVector;
using world_state::KeyOf;
using world_state::ManifoldKey;
using world_state::MultiBodyState;
using world_state::RigidBodyState;

struct WorldState::Data {
  long num_steps = 0;
  double max_table_penetration_m = 0.0;
  std::vector<RigidBodyState> objects;
  std::vector<MultiBodyState> multibodies;
  /// The contact points of every manifold that has any, by manifold (canonical order).
  std::map<ManifoldKey, std::vector<btManifoldPoint>> manifolds;
};

WorldState::WorldState() : data_(std::make_shared<const Data>()) {}
WorldState::~WorldState() = default;
WorldState::WorldState(const WorldState&) = default;
WorldState& WorldState::operator=(const WorldState&) = default;

std::uint64_t WorldState::Digest() const {
  const Data& d = *data_;
  std::uint64_t h = Mix64(static_cast<std::uint64_t>(d.num_steps));
  HashDouble(d.max_table_penetration_m, h);
  for (const RigidBodyState& b : d.objects) {
    HashTransform(b.X_WB, h);
    HashTransform(b.X_WB_interpolation, h);
    for (const btVector3* v : {&b.v, &b.w, &b.v_interpolation, &b.w_interpolation})
      HashVector(*v, h);
    HashDouble(b.deactivation_time, h);
    HashDouble(b.hit_fraction, h);
  }
  for (const MultiBodyState& m : d.multibodies) {
    for (const btVector3* v : {&m.base_position, &m.base_v, &m.base_w}) HashVector(*v, h);
    for (int i = 0; i < 4; ++i) HashDouble(m.R_BW[i], h);
    for (double x : m.q) HashDouble(x, h);
    for (double x : m.qd) HashDouble(x, h);
  }
  for (const auto& [key, points] : d.manifolds) {
    h = Mix64(h ^ static_cast<std::uint64_t>(std::get<0>(key) * 65536 + std::get<1>(key)));
    for (const btManifoldPoint& p : points) HashPoint(p, h);
  }
  return h;
}

namespace {

// BodyKey of `body` in `world` (whose objects are `objects`, in order); -1 for a body not
// the project's.
template <typename Objects>
BodyKey KeyOfBody(const btMultiBodyDynamicsWorld& world, const btCollisionObject* table,
                  const Objects& objects, const btCollisionObject* body) {
  if (body == table) return 0;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].body == body) return 1 + static_cast<int>(i);
  }
  if (const auto* link = btMultiBodyLinkCollider::upcast(body)) {
    for (int m = 0; m < world.getNumMultibodies(); ++m) {
      if (world.getMultiBody(m) == link->m_multiBody) return 1000 * (1 + m) + 1 + link->m_link;
    }
  }
  return -1;
}

}  // namespace

WorldState World::SaveState() const {
  auto data = std::make_shared<WorldState::Data>();
  data->num_steps = num_steps_;
  data->max_table_penetration_m = max_table_penetration_m_;
  for (const ObjectEntry& e : objects_) {
    const btRigidBody& b = *e.body;
    data->objects.push_back(
        {b.getWorldTransform(), b.getInterpolationWorldTransform(), b.getLinearVelocity(),
         b.getAngularVelocity(), b.getInterpolationLinearVelocity(),
         b.getInterpolationAngularVelocity(), b.getDeactivationTime(), b.getHitFraction()});
  }
  const btMultiBodyDynamicsWorld& w = *impl_->world;
  for (int m = 0; m < w.getNumMultibodies(); ++m) {
    const btMultiBody& mb = *w.getMultiBody(m);
    MultiBodyState s{
        mb.getBasePos(), mb.getBaseVel(), mb.getBaseOmega(), mb.getWorldToBaseRot(), {}, {}};
    for (int j = 0; j < mb.getNumLinks(); ++j) {
      s.q.push_back(mb.getJointPos(j));
      s.qd.push_back(mb.getJointVel(j));
    }
    data->multibodies.push_back(std::move(s));
  }
  const btDispatcher& dispatcher = *w.getDispatcher();
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold& manifold =
        *const_cast<btDispatcher&>(dispatcher).getManifoldByIndexInternal(i);
    if (manifold.getNumContacts() == 0) continue;
    const BodyKey a = KeyOfBody(w, table(), objects_, manifold.getBody0());
    const BodyKey b = KeyOfBody(w, table(), objects_, manifold.getBody1());
    std::vector<btManifoldPoint>& points =
        data->manifolds[KeyOf(a, b, manifold.getContactPoint(0))];
    for (int p = 0; p < manifold.getNumContacts(); ++p) {
      points.push_back(manifold.getContactPoint(p));
      points.back().m_userPersistentData = nullptr;
    }
  }
  WorldState state;
  state.data_ = std::move(data);
  return state;
}

void World::RestoreState(const WorldState& state) {
  const WorldState::Data& d = *state.data_;
  btMultiBodyDynamicsWorld& w = *impl_->world;
  if (num_steps_ != 0) {
    throw std::invalid_argument(
        "World::RestoreState: the world has stepped; restore into a fresh "
        "world built like the saved one");
  }
  bool same = d.objects.size() == objects_.size() &&
              static_cast<int>(d.multibodies.size()) == w.getNumMultibodies();
  for (int m = 0; same && m < w.getNumMultibodies(); ++m) {
    same = static_cast<int>(d.multibodies[static_cast<std::size_t>(m)].q.size()) ==
           w.getMultiBody(m)->getNumLinks();
  }
  if (!same) {
    throw std::invalid_argument(
        "World::RestoreState: the saved world has other bodies (" +
        std::to_string(d.objects.size()) + " objects, " + std::to_string(d.multibodies.size()) +
        " multibodies) than this "
        "one (" +
        std::to_string(objects_.size()) + ", " + std::to_string(w.getNumMultibodies()) + ")");
  }
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    btRigidBody& b = *objects_[i].body;
    const RigidBodyState& s = d.objects[i];
    b.setCenterOfMassTransform(s.X_WB);  // also updates the world inertia
    b.setInterpolationWorldTransform(s.X_WB_interpolation);
    b.setLinearVelocity(s.v);
    b.setAngularVelocity(s.w);
    b.setInterpolationLinearVelocity(s.v_interpolation);
    b.setInterpolationAngularVelocity(s.w_interpolation);
    b.setDeactivationTime(s.deactivation_time);
    b.setHitFraction(s.hit_fraction);
  }
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  for (int m = 0; m < w.getNumMultibodies(); ++m) {
    btMultiBody& mb = *w.getMultiBody(m);
    const MultiBodyState& s = d.multibodies[static_cast<std::size_t>(m)];
    mb.setBasePos(s.base_position);
    mb.setWorldToBaseRot(s.R_BW);
    mb.setBaseVel(s.base_v);
    mb.setBaseOmega(s.base_w);
    for (int j = 0; j < mb.getNumLinks(); ++j) {
      mb.setJointPos(j, s.q[static_cast<std::size_t>(j)]);
      mb.setJointVel(j, s.qd[static_cast<std::size_t>(j)]);
    }
    mb.forwardKinematics(scratch_q, scratch_m);
    mb.updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
  }
  num_steps_ = d.num_steps;
  max_table_penetration_m_ = d.max_table_penetration_m;
  lost_contact_points_ = 0;
  // A faulted world's state (non-finite poses) gets no collision pass: Bullet's broadphase
  // cannot take a non-finite box. Such a world is to be destroyed, not stepped; CheckHealth
  // says so.
  if (CheckHealth() == SimStatus::kNonFinite) return;
  // One collision pass creates the pairs, the shape children's algorithms and their manifolds
  // for these poses; each manifold then gets the saved points of its bodies and children.
  w.performDiscreteCollisionDetection();
  std::map<ManifoldKey, const std::vector<btManifoldPoint>*> unused;
  for (const auto& [key, points] : d.manifolds) unused[key] = &points;
  btDispatcher& dispatcher = *w.getDispatcher();
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(i);
    if (manifold.getNumContacts() == 0) continue;
    const BodyKey a = KeyOfBody(w, table(), objects_, manifold.getBody0());
    const BodyKey b = KeyOfBody(w, table(), objects_, manifold.getBody1());
    const auto found = unused.find(KeyOf(a, b, manifold.getContactPoint(0)));
    if (found == unused.end()) {
      manifold.setNumContacts(0);  // the saved world had no points there
      continue;
    }
    const std::vector<btManifoldPoint>& points = *found->second;
    manifold.setNumContacts(static_cast<int>(points.size()));
    for (std::size_t p = 0; p < points.size(); ++p)
      manifold.getContactPoint(static_cast<int>(p)) = points[p];
    unused.erase(found);
  }
  for (const auto& [key, points] : unused) lost_contact_points_ += static_cast<int>(points->size());
}

}  // namespace grasp::sim
