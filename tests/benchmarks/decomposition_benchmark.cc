// Convex decomposition time (Bullet HACD on the grid-clustered mesh, no cache) of the visual meshes
// of the 42 test objects (assets/objects/test_set.yaml) from the YCB mirror (GRASP_YCB_DIR), with
// the parameters of assets/configs/decomposition.yaml. One iteration per object (each takes
// seconds). Counters, against the mirror's shipped CoACD parts of the same object:
//   parts          number of convex parts (shipped_parts: CoACD's)
//   hull_verts     total hull vertices of the parts
//   vol_ratio      sum of part volumes / shipped parts' volume (parts overlap: > 1 is expected)
//   com_diff_mm    distance between the two centres of mass
//   bbox_diff_mm   worst difference of the collision bounding-box sizes
// Run from the source tree: GRASP_YCB_DIR=... build/benchmarks/decomposition_benchmark
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "grasp_sim/objects/convex_decomposition.h"
#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/objects/mesh_loading.h"
#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/objects/object_set.h"

namespace {

namespace fs = std::filesystem;
using grasp::sim::ObjectLibrary;

void BM_Decompose(benchmark::State& state, const ObjectLibrary* library,
                  const grasp::sim::DecompositionParams* params, std::string id) {
  const auto& entry = library->manifest()->Find(id);
  const grasp::sim::TriangleMesh visual = grasp::sim::LoadVisualMesh(entry.visual_file);
  std::vector<Eigen::Matrix3Xd> parts;
  for (auto _ : state) {
    parts = grasp::sim::DecomposeConvex(visual.vertices_O, visual.triangles, *params, id);
    benchmark::DoNotOptimize(parts.data());
  }
  const grasp::sim::ObjectModel shipped = library->Load(id);
  grasp::sim::MassProperties solid;
  double hull_verts = 0.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const Eigen::Matrix3Xd& part : parts) {
    solid = grasp::sim::CombineMassProperties(solid, grasp::sim::HullMassProperties(part));
    hull_verts += static_cast<double>(part.cols());
    lo = lo.cwiseMin(part.rowwise().minCoeff());
    hi = hi.cwiseMax(part.rowwise().maxCoeff());
  }
  grasp::sim::MassProperties shipped_solid;
  for (const auto& part : shipped.parts) {
    shipped_solid = grasp::sim::CombineMassProperties(
        shipped_solid, grasp::sim::HullMassProperties(part.points_P));
  }
  const auto bounds = shipped.CollisionBounds_O();
  state.counters["parts"] = static_cast<double>(parts.size());
  state.counters["shipped_parts"] = static_cast<double>(shipped.parts.size());
  state.counters["hull_verts"] = hull_verts;
  state.counters["vol_ratio"] = solid.volume_m3 / shipped_solid.volume_m3;
  state.counters["com_diff_mm"] = (solid.p_Mcm - shipped.p_MOcm).norm() * 1e3;
  state.counters["bbox_diff_mm"] =
      ((hi - lo) - (bounds[1] - bounds[0])).cwiseAbs().maxCoeff() * 1e3;
}

}  // namespace

int main(int argc, char** argv) {
  const char* ycb = std::getenv("GRASP_YCB_DIR");
  if (ycb == nullptr || *ycb == '\0') {
    std::cerr << "decomposition_benchmark: GRASP_YCB_DIR is not set; nothing to measure\n";
    return 0;
  }
  const ObjectLibrary library{fs::path(ycb)};
  static const grasp::sim::DecompositionParams params = grasp::sim::DecompositionParams::Load(
      grasp::sim::DefaultObjectAssetsDir().parent_path() / "configs" / "decomposition.yaml");
  const auto set =
      grasp::sim::LoadObjectSet(grasp::sim::DefaultObjectAssetsDir() / "test_set.yaml");
  for (const std::string& id : set.ids()) {
    benchmark::RegisterBenchmark(("BM_Decompose/" + id).c_str(), BM_Decompose, &library, &params,
                                 id)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
