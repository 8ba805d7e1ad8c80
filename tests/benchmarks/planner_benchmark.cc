// Planner timings on a synthetic 640 x 480 depth image of a cylinder on a table.
//   build/benchmarks/planner_benchmark
// Reported times are wall-clock per iteration (ms); the dictionary holds K = 10 prototypes
// learned from synthetic experience (tests/test_utilities/planner_training.h).

#include <benchmark/benchmark.h>

#include "../test_utilities/planner_training.h"
#include "grasp/planner/grasp_planner.h"

namespace grasp {
namespace {

const PrototypeDictionary& TenPrototypes() {
  static const PrototypeDictionary dictionary = [] {
    PrototypeLearner learner{testing::CompactTestHand()};
    testing::AddSyntheticExperience(learner, 3, 40);
    Rng rng(3);
    return learner.Learn(10, rng).dictionary;
  }();
  return dictionary;
}

DepthImage CylinderImage() {
  testing::SyntheticScene s;
  s.cylinders.push_back(testing::SceneCylinder{{0.03, -0.02}, 0.032, 0.14});
  Rng noise(1);
  return testing::RenderDepth(s, testing::StandardCamera(0.8), {}, 0.001, &noise);
}

// Perception only: cloud + normals, voxel grid, RANSAC table removal.
void BM_PerceiveScene(benchmark::State& state) {
  const DepthImage image = CylinderImage();
  for (auto _ : state) {
    Rng rng(2);
    benchmark::DoNotOptimize(PerceiveScene(image, PerceptionSettings{}, rng));
  }
}
BENCHMARK(BM_PerceiveScene)->Unit(benchmark::kMillisecond);

// One whole plan: perception + candidates + fitting K = 10 prototypes.
void BM_PlanOneGrasp(benchmark::State& state) {
  const GraspPlanner planner(TenPrototypes());
  const DepthImage image = CylinderImage();
  for (auto _ : state) {
    Rng rng(2);
    const GraspPlan plan = planner.Plan(image, rng);
    benchmark::DoNotOptimize(plan);
    state.counters["candidates"] = plan.num_candidates;
    state.counters["object_points"] = plan.num_object_points;
    state.counters["prototype"] = plan.prototype_id;
    state.counters["score"] = plan.score;
    // Quality of the plan on this scene: closing line to cylinder axis [mm].
    state.counters["axis_offset_mm"] =
        1e3 * testing::ClosingLineToAxis(plan.X_WA, planner.dictionary().hand(), {0.03, -0.02});
  }
}
BENCHMARK(BM_PlanOneGrasp)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grasp
