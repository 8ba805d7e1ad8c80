// Cost of sensing both pads against one physics step of a comparable grasp scene: two pad-carrying
// fingers (prismatic, 20 N motors) squeezing a 0.3 kg object on a table, 480 Hz, 100 iterations.
//
//   build/benchmarks/tactile_benchmark
//
// The target: sensing both pads costs at most 10% of one step.
#include <cmath>
#include <memory>
#include <numbers>

#include <benchmark/benchmark.h>

#include "../test_utilities/tactile_scene.h"
#include "grasp_sim/tactile/tactile_sensor.h"

namespace grasp::sim {
namespace {

using testing::TactileScene;

enum class Object { kBox, kHull, kCylinder };

// A convex hull of `n` points on an ellipsoid (a YCB-like convex part).
std::unique_ptr<btCollisionShape> Hull(int n) {
  auto hull = std::make_unique<btConvexHullShape>();
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {  // Fibonacci sphere
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
    hull->addPoint(
        btVector3(0.02 * r * std::cos(golden * i), 0.03 * r * std::sin(golden * i), 0.03 * z),
        false);
  }
  hull->recalcLocalAabb();
  hull->setMargin(0.001);
  return hull;
}

std::unique_ptr<btCollisionShape> MakeShape(Object kind) {
  switch (kind) {
    case Object::kBox: return std::make_unique<btBoxShape>(btVector3(0.02, 0.03, 0.03));
    case Object::kHull: return Hull(64);
    case Object::kCylinder: return std::make_unique<btCylinderShapeZ>(btVector3(0.02, 0.02, 0.03));
  }
  return nullptr;
}

// The grasp scene, settled for 0.5 s so the fingers hold the object.
struct GraspScene {
  TactileScene scene{9.81};
  std::vector<TactileSensor> sensors;

  explicit GraspScene(Object kind) {
    scene.AddBody(std::make_unique<btBoxShape>(btVector3(0.2, 0.2, 0.01)), 0.0,
                  Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.01)));
    const btRigidBody* object =
        scene.AddBody(MakeShape(kind), 0.3, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.0305)));
    for (int side : {1, -1}) {  // finger 0 at +x pressing along -x, finger 1 the mirror image
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.linear() = Eigen::AngleAxisd(-side * std::numbers::pi / 2, Eigen::Vector3d::UnitY())
                          .toRotationMatrix();
      X_WB.translation() = Eigen::Vector3d(side * 0.027, 0, 0.035);
      const auto finger = scene.AddFinger(X_WB, 20.0, 0.05);
      sensors.emplace_back(TactileScene::PadConfig(), scene.world(), finger.collider,
                           TactileScene::kTimeStep);
      sensors.back().SetObject(object);
    }
    scene.Step(240);
  }
};

void BM_PhysicsStep(benchmark::State& state) {
  GraspScene grasp(Object::kBox);
  for (auto _ : state) grasp.scene.Step(1);
}
BENCHMARK(BM_PhysicsStep)->Unit(benchmark::kMicrosecond);

void BM_SenseBothPads(benchmark::State& state) {
  GraspScene grasp(static_cast<Object>(state.range(0)));
  Rng rng(1);
  double force = 0.0;
  for (auto _ : state) {
    for (const TactileSensor& sensor : grasp.sensors) {
      const Eigen::MatrixXd image = sensor.Sense(rng);
      benchmark::DoNotOptimize(image.data());
      force += SensedNormalForce(image, sensor.config());
    }
  }
  // Mean sensed force a pad (checks the pads really are in contact while timed).
  state.counters["pad_force_N"] = force / (2.0 * static_cast<double>(state.iterations()));
}
BENCHMARK(BM_SenseBothPads)
    ->ArgName("object_box0_hull1_cylinder2")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMicrosecond);

// The parts of one pad's Sense: geometry + scaling, and digitisation (noise, rounding).
void BM_ComputePressureOnePad(benchmark::State& state) {
  GraspScene grasp(static_cast<Object>(state.range(0)));
  for (auto _ : state) {
    const Eigen::MatrixXd pressure = grasp.sensors[0].ComputePressure();
    benchmark::DoNotOptimize(pressure.data());
  }
}
BENCHMARK(BM_ComputePressureOnePad)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_DigitiseOnePad(benchmark::State& state) {
  GraspScene grasp(Object::kBox);
  const Eigen::MatrixXd pressure = grasp.sensors[0].ComputePressure();
  Rng rng(1);
  for (auto _ : state) {
    const Eigen::MatrixXd image = grasp.sensors[0].Digitise(pressure, rng);
    benchmark::DoNotOptimize(image.data());
  }
}
BENCHMARK(BM_DigitiseOnePad)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace grasp::sim
