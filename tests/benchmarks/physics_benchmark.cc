// Physics steps per second of the hand + box scene while the hand is closed on the box, through
// the project's World/Hand, through a bare-Bullet loop stepping the same shapes and, when MuJoCo is
// found (cmake/GraspMujoco.cmake), through MuJoCo on the same hand and box built from the hand
// files (mujoco_hand_scene.h).
// Run: build/benchmarks/physics_benchmark (from the source tree, which holds assets/). Every row
// steps at the project's physics settings (assets/configs/sim.yaml): the World rows take all of
// them, the bare-Bullet row the time step and the solver's (iterations, warm starting), MuJoCo the
// time step, gravity and table; so a change of those settings shows in every row.
//
// Counters of every row: steps_per_s; rtf, the real-time factor (simulated seconds per CPU
// second); drive_rad, the fingers' drive coordinate when timing starts (how far they closed); and
// held, from a lift after the timed steps (not timed): the hand rises kLiftM in kLiftS seconds
// and holds as long, held = the box's rise / kLiftM (1: held, 0: left on the table).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include "grasp_sim/hand/hand.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "grasp_sim/scene/sim_config.h"
#ifdef GRASP_HAVE_MUJOCO
#include "mujoco_hand_scene.h"
#endif

namespace {

constexpr double kClosedQ = 0.65;  // proximal angle closed on the 5 cm box [rad]
constexpr double kCloseS = 1.5;    // closing time: closed and stalled on the box [s]
constexpr double kLiftM = 0.05;    // the lift check's rise [m] ...
constexpr double kLiftS = 0.5;     // ... in this time (0.1 m/s), then held as long [s]

// The project's physics settings, read once.
const grasp::sim::PhysicsConfig& Physics() {
  static const grasp::sim::PhysicsConfig physics =
      grasp::sim::LoadSimConfig("assets/configs/sim.yaml").physics;
  return physics;
}
double Dt() { return Physics().time_step_s; }
int Steps(double seconds) { return static_cast<int>(std::lround(seconds / Dt())); }

// The counters every row reports (file comment).
void SetCounters(benchmark::State& state, double drive_rad, double box_rise_m) {
  state.SetItemsProcessed(state.iterations());
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rtf"] = benchmark::Counter(static_cast<double>(state.iterations()) * Dt(),
                                             benchmark::Counter::kIsRate);
  state.counters["drive_rad"] = drive_rad;
  state.counters["held"] = box_rise_m / kLiftM;
}

// The 5 x 5 x 10 cm box standing on the table, and the hand above it (z_H down).
Eigen::Isometry3d BoxPose() {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation().z() = 0.05;
  return X_WO;
}
Eigen::Isometry3d HandPose() {
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  X_WH.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_WH.translation() = Eigen::Vector3d(0, 0, 0.18);
  return X_WH;
}

// The project hand of `hand_yaml` closed on the 5 x 5 x 10 cm box, stepped through World/Hand.
void StepHandOnBox(benchmark::State& state, const char* hand_yaml) {
  grasp::sim::World world(Physics());
  const auto box = grasp::sim::BuiltInObject("box");
  const grasp::sim::ObjectHandle handle = world.AddObject(box, BoxPose());
  grasp::sim::Hand hand(world, grasp::sim::LoadHandDescription(hand_yaml), HandPose(), 0.0);
  hand.CommandClose(0.6);
  world.StepN(Steps(kCloseS));
  const double drive_rad = hand.actuator_position();
  for (auto _ : state) world.Step();
  const double z0 = world.object_pose(handle).translation().z();
  const int lift_steps = Steps(kLiftS);
  for (int i = 1; i <= 2 * lift_steps; ++i) {
    Eigen::Isometry3d X_WH = HandPose();
    X_WH.translation().z() += kLiftM * std::min(1.0, static_cast<double>(i) / lift_steps);
    hand.SetPoseTarget(X_WH);
    world.Step();
  }
  SetCounters(state, drive_rad, world.object_pose(handle).translation().z() - z0);
}

// A trial's branch starts from the state saved after the grasp (GraspScene::Save): the cost of
// saving it and of a scene restored from it (a fresh world, table, box and hand, the state put
// back, one collision pass), with the hand closed on the box.
grasp::sim::SceneState GraspedBoxState(const grasp::sim::SceneAssets& assets,
                                       const grasp::sim::ObjectModel& box) {
  grasp::sim::GraspScene scene(assets, box, 3);
  scene.Grasp(grasp::sim::TopDownGraspPose(box, scene.X_WO_true(), assets.hand), 0.07);
  return scene.Save();
}

void BM_SaveGraspScene(benchmark::State& state) {
  const auto assets = grasp::sim::SceneAssets::LoadDefaults("assets");
  const auto box = grasp::sim::BuiltInObject("box");
  grasp::sim::GraspScene scene(assets, box, 3);
  scene.Grasp(grasp::sim::TopDownGraspPose(box, scene.X_WO_true(), assets.hand), 0.07);
  for (auto _ : state) benchmark::DoNotOptimize(scene.Save());
}
BENCHMARK(BM_SaveGraspScene)->Unit(benchmark::kMicrosecond);

void BM_RestoreGraspScene(benchmark::State& state) {
  const auto assets = grasp::sim::SceneAssets::LoadDefaults("assets");
  const auto box = grasp::sim::BuiltInObject("box");
  const grasp::sim::SceneState saved = GraspedBoxState(assets, box);
  for (auto _ : state) grasp::sim::GraspScene restored(assets, box, saved);
}
BENCHMARK(BM_RestoreGraspScene)->Unit(benchmark::kMicrosecond);

// The project's adaptive hand (two_finger_adaptive: soft skin, four pads, finger rows).
void BM_ProjectHandOnBox(benchmark::State& state) {
  StepHandOnBox(state, "assets/hands/two_finger_adaptive.yaml");
}
BENCHMARK(BM_ProjectHandOnBox)->Unit(benchmark::kMicrosecond);

// The earlier hand of rigid parallel fingers (<mimic> gears), for the step cost of the change.
void BM_ParallelHandOnBox(benchmark::State& state) {
  StepHandOnBox(state, "assets/hands/two_finger_parallel.yaml");
}
BENCHMARK(BM_ParallelHandOnBox)->Unit(benchmark::kMicrosecond);

// The same scene written against Bullet directly: table, box, 5-link hand with the same boxes,
// three gear constraints, a motor and a fixed constraint holding the palm.
struct BareScene {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::unique_ptr<btMultiBody> hand;
  btMultiBodyFixedConstraint* fixed = nullptr;  // holds the palm

  btRigidBody* box() const { return static_cast<btRigidBody*>(objects[1].get()); }

  btCollisionShape* Box(double x, double y, double z) {
    shapes.push_back(std::make_unique<btBoxShape>(btVector3(x, y, z)));
    shapes.back()->setMargin(0.001);
    return shapes.back().get();
  }
  void AddRigid(double mass, btCollisionShape* shape, const btVector3& p) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    auto body = std::make_unique<btRigidBody>(
        btRigidBody::btRigidBodyConstructionInfo(mass, nullptr, shape, inertia));
    body->setWorldTransform(btTransform(btQuaternion::getIdentity(), p));
    body->setFriction(0.8);
    body->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(body.get());
    objects.push_back(std::move(body));
  }
  void AddCollider(int link, btCollisionShape* shape) {
    auto col = std::make_unique<btMultiBodyLinkCollider>(hand.get(), link);
    col->setCollisionShape(shape);
    if (link < 0)
      hand->setBaseCollider(col.get());
    else
      hand->getLink(link).m_collider = col.get();
    world.addCollisionObject(col.get(), 2, 1);
    objects.push_back(std::move(col));
  }
  BareScene() {
    world.setGravity(btVector3(0, 0, -9.81));
    btContactSolverInfo& info = world.getSolverInfo();
    info.m_numIterations = Physics().solver_iterations;
    if (Physics().articulated_warmstarting > 0) {  // the project's solver settings (World)
      info.m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
      info.m_articulatedWarmstartingFactor = Physics().articulated_warmstarting;
    }
    AddRigid(0, Box(0.5, 0.5, 0.05), btVector3(0, 0, -0.05));
    AddRigid(0.3, Box(0.025, 0.025, 0.05), btVector3(0, 0, 0.05));
    hand =
        std::make_unique<btMultiBody>(4, 0.6, btVector3(3.05e-4, 2.125e-3, 2.18e-3), false, false);
    const btQuaternion flip(btVector3(1, 0, 0), M_PI);
    for (int f = 0; f < 2; ++f) {
      const double s = f == 0 ? 1.0 : -1.0;
      hand->setupRevolute(2 * f, 0.08, btVector3(4.9e-5, 4.4e-5, 7.7e-6), -1,
                          btQuaternion::getIdentity(), btVector3(0, -s, 0),
                          btVector3(0.08 * s, 0, 0.025), btVector3(0.004 * s, 0, 0.04), true);
      hand->setupRevolute(2 * f + 1, 0.06, btVector3(2.3e-5, 1.9e-5, 5.2e-6), 2 * f,
                          btQuaternion::getIdentity(), btVector3(0, -s, 0),
                          btVector3(-0.004 * s, 0, 0.04), btVector3(-0.001 * s, 0, 0.03), true);
    }
    hand->finalizeMultiDof();
    hand->setBaseWorldTransform(btTransform(flip, btVector3(0, 0, 0.18)));
    for (int k = 0; k < 4; ++k) hand->setJointPos(k, k % 2 == 0 ? kClosedQ : -kClosedQ);
    world.addMultiBody(hand.get());
    AddCollider(-1, Box(0.1, 0.03, 0.025));
    for (int k = 0; k < 4; ++k)
      AddCollider(k, k % 2 == 0 ? Box(0.008, 0.015, 0.04) : Box(0.006, 0.015, 0.03));
    btAlignedObjectArray<btQuaternion> sq;
    btAlignedObjectArray<btVector3> sm;
    hand->forwardKinematics(sq, sm);
    hand->updateCollisionObjectWorldTransforms(sq, sm);
    const int followers[3][2] = {{1, 0}, {2, 0}, {3, 0}};
    const double ratios[3] = {1.0, -1.0, 1.0};
    for (int i = 0; i < 3; ++i) {
      auto gear = std::make_unique<btMultiBodyGearConstraint>(
          hand.get(), followers[i][0], hand.get(), followers[i][1], btVector3(0, 0, 0),
          btVector3(0, 0, 0), btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
      gear->setGearRatio(ratios[i]);
      gear->setErp(2.0);
      gear->setMaxAppliedImpulse(20.0 * Dt());
      constraints.push_back(std::move(gear));
    }
    constraints.push_back(std::make_unique<btMultiBodyJointMotor>(hand.get(), 0, 0.6, 8.8 * Dt()));
    auto palm_hold = std::make_unique<btMultiBodyFixedConstraint>(
        hand.get(), -1, static_cast<btRigidBody*>(nullptr), btVector3(0, 0, 0),
        btVector3(0, 0, 0.18), btMatrix3x3::getIdentity(), btMatrix3x3(flip));
    palm_hold->setMaxAppliedImpulse(2000.0 * Dt());
    fixed = palm_hold.get();
    constraints.push_back(std::move(palm_hold));
    for (auto& c : constraints) {
      c->finalizeMultiDof();
      world.addMultiBodyConstraint(c.get());
    }
    for (int i = 0; i < Steps(kCloseS); ++i) world.stepSimulation(Dt(), 0, Dt());
  }
  ~BareScene() {
    for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
    for (auto& o : objects) world.removeCollisionObject(o.get());
    world.removeMultiBody(hand.get());
  }
};

void BM_BareBulletHandOnBox(benchmark::State& state) {
  BareScene scene;
  const double drive_rad = scene.hand->getJointPos(0);
  for (auto _ : state) scene.world.stepSimulation(Dt(), 0, Dt());
  const double z0 = scene.box()->getWorldTransform().getOrigin().z();
  const int lift_steps = Steps(kLiftS);
  for (int i = 1; i <= 2 * lift_steps; ++i) {
    const double dz = kLiftM * std::min(1.0, static_cast<double>(i) / lift_steps);
    scene.fixed->setPivotInB(btVector3(0, 0, 0.18 + dz));
    scene.world.stepSimulation(Dt(), 0, Dt());
  }
  SetCounters(state, drive_rad, scene.box()->getWorldTransform().getOrigin().z() - z0);
}
BENCHMARK(BM_BareBulletHandOnBox)->Unit(benchmark::kMicrosecond);

#ifdef GRASP_HAVE_MUJOCO
// The same adaptive hand and box in MuJoCo (mujoco_hand_scene.h): elliptic cones, Newton solver,
// the project's time step.
void BM_MuJoCoHandOnBox(benchmark::State& state) {
  const auto hand = grasp::sim::LoadHandDescription("assets/hands/two_finger_adaptive.yaml");
  grasp::bench::MujocoHandScene scene(hand, HandPose(), grasp::sim::BuiltInObject("box"), BoxPose(),
                                      Physics());
  scene.CommandClose(0.6);
  for (int i = 0; i < Steps(kCloseS); ++i) scene.Step();
  const double drive_rad = scene.actuator_position();
  for (auto _ : state) scene.Step();
  const double z0 = scene.object_position().z();
  const int lift_steps = Steps(kLiftS);
  for (int i = 1; i <= 2 * lift_steps; ++i) {
    if (i <= lift_steps) scene.MovePalm(kLiftM / lift_steps);
    scene.Step();
  }
  SetCounters(state, drive_rad, scene.object_position().z() - z0);
  state.counters["penetration_mm"] = 1e3 * scene.max_penetration_m();
}
BENCHMARK(BM_MuJoCoHandOnBox)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace
