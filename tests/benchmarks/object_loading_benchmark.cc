// Loading time of every object of the YCB mirror (GRASP_YCB_DIR) through grasp::sim::ObjectLibrary,
// plus stand-ins and procedural shapes. Per YCB object the counters give what the loader found:
//   volume_cm3       union of the convex hulls of the collision parts
//   mesh_vol_ratio   volume of the parts' own (dented) meshes / hull volume
//   density          manifest mass / volume [kg/m^3]
//   corrected        1 if the manifest mass was replaced (materials.yaml rule), mass_g the mass
//   used com_offset_mm    |p_MOcm|: how far the COM is from the scan frame's origin bbox_err_pct
//   worst relative error of the visual mesh's bounding box vs the manifest coll_bbox_pct    the
//   same for the collision parts
// Run: build/benchmarks/object_loading_benchmark  (with GRASP_YCB_DIR set, from the source tree)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include "grasp_sim/objects/object_library.h"

namespace {

using grasp::sim::ObjectLibrary;

double WorstBboxErrorPct(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                         const std::array<double, 3>& bbox_m) {
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    worst = std::max(worst, std::abs((hi[i] - lo[i]) - bbox_m[i]) / bbox_m[i] * 100.0);
  }
  return worst;
}

void BM_LoadYcb(benchmark::State& state, const ObjectLibrary* library, std::string id) {
  grasp::sim::ObjectLoadReport report;
  for (auto _ : state) {
    report = library->LoadWithReport(id);
    benchmark::DoNotOptimize(report.model.mass_kg);
  }
  const auto& entry = library->manifest()->Find(id);
  const auto& check = *report.mass_check;
  state.counters["volume_cm3"] = check.volume_m3 * 1e6;
  state.counters["mesh_vol_ratio"] = report.mesh_volume_m3 / check.volume_m3;
  state.counters["density"] = check.implied_density_kg_m3;
  state.counters["corrected"] = check.corrected ? 1.0 : 0.0;
  state.counters["mass_g"] = check.mass_kg * 1e3;
  state.counters["com_offset_mm"] = report.model.p_MOcm.norm() * 1e3;
  const auto& v = report.model.visual.vertices_O;
  state.counters["bbox_err_pct"] =
      WorstBboxErrorPct(v.rowwise().minCoeff(), v.rowwise().maxCoeff(), entry.bbox_m);
  const auto bounds = report.model.CollisionBounds_O();
  state.counters["coll_bbox_pct"] = WorstBboxErrorPct(bounds[0], bounds[1], entry.bbox_m);
}

void BM_LoadOther(benchmark::State& state, const ObjectLibrary* library, std::string id) {
  for (auto _ : state) benchmark::DoNotOptimize(library->Load(id).mass_kg);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  static const ObjectLibrary stand_ins(std::nullopt);
  benchmark::RegisterBenchmark("stand_in/006_mustard_bottle", BM_LoadOther, &stand_ins,
                               std::string("006_mustard_bottle"))
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("procedural/proc_ellipsoid_0003", BM_LoadOther, &stand_ins,
                               std::string("proc_ellipsoid_0003"))
      ->Unit(benchmark::kMicrosecond);
  static std::optional<ObjectLibrary> ycb;
  if (const auto dir = grasp::sim::ResolveYcbDir(std::nullopt)) {
    ycb.emplace(*dir);
    for (const std::string& id : ycb->ids()) {
      benchmark::RegisterBenchmark(("ycb/" + id).c_str(), BM_LoadYcb, &*ycb, id)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(3);
    }
  } else {
    std::cerr << "GRASP_YCB_DIR is unset: only stand-ins and procedural shapes are timed\n";
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
