// Rendering speed on OSMesa (software, single thread): the depth image the planner sees and a
// colour snapshot. Scene: a table and a 16k-triangle sphere standing in for a YCB visual mesh.
// Units: wall time per image (Google Benchmark reports ms).

#include <numbers>

#include <benchmark/benchmark.h>

#include "grasp_sim/render/camera_pose.h"
#include "grasp_sim/render/depth_camera.h"
#include "grasp_sim/render/primitive_meshes.h"
#include "grasp_sim/render/renderer.h"

namespace grasp::sim {
namespace {

RenderScene BenchmarkScene() {
  RenderScene scene;
  scene.AddItem("table", MakeBoxMesh({0.4, 0.4, 0.02}, {0.6, 0.45, 0.3}),
                Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.02)));
  // 64 rings x 128 segments = 16256 triangles, the size of a YCB google_16k mesh.
  scene.AddItem("object", MakeSphereMesh(0.05, 64, 128, {0.8, 0.3, 0.2}),
                Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.05)));
  return scene;
}

DepthCameraConfig DepthConfig(bool noise) {
  DepthCameraConfig config;  // 640 x 480, fx = fy = 525
  const Eigen::Vector3d target(0, 0, 0.05);
  config.X_WC = LookAt(OrbitEye(target, 0.7, 0.0, std::numbers::pi / 4), target);
  config.noise.enabled = noise;
  return config;
}

void BM_DepthImage640x480(benchmark::State& state) {
  const RenderScene scene = BenchmarkScene();
  DepthCamera camera(DepthConfig(state.range(0) != 0));
  Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(camera.Render(scene, rng));
}
BENCHMARK(BM_DepthImage640x480)->Arg(0)->Arg(1)->ArgName("noise")->Unit(benchmark::kMillisecond);

void BM_ColourImage640x480(benchmark::State& state) {
  const RenderScene scene = BenchmarkScene();
  ColorCameraConfig camera;
  camera.X_WC = DepthConfig(false).X_WC;
  camera.supersampling = static_cast<int>(state.range(0));
  Renderer renderer;
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Render(scene, camera));
}
BENCHMARK(BM_ColourImage640x480)
    ->Arg(1)
    ->Arg(3)
    ->ArgName("supersampling")
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grasp::sim
