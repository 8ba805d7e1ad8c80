#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/objects/decomposition_params.h"
#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/scene/grasp_executor.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "test_utilities/decomposition_meshes.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;
using grasp::testing::SourceDir;
using grasp::testing::WriteTextFile;
using grasp::testing::YcbDir;

fs::path AssetsDir() { return SourceDir() / "assets" / "objects"; }

// The shipped parameters with the cache in `dir`.
DecompositionParams ParamsWithCache(const fs::path& dir) {
  DecompositionParams p =
      DecompositionParams::Load(SourceDir() / "assets" / "configs" / "decomposition.yaml");
  p.cache_dir = dir;
  return p;
}

// Polyhedral integrals over an exact box mesh: only rounding error (1e-12 relative).
constexpr double kIntegralRelTol = 1e-9;

TEST(LoadMeshObject, BoxWithMassOrDensityHasTheBoxMassProperties) {
  ScopedTempDir tmp;
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
  grasp::testing::BoxVoxelMesh({2, 3, 4}, 10.0, &vertices, &triangles);  // 20 x 30 x 40 mm in mm
  WriteTextFile(tmp.path() / "box.obj", grasp::testing::ObjText(vertices, triangles));
  const ObjectLibrary library(std::nullopt, AssetsDir(), {}, ParamsWithCache(tmp.path() / "c"));
  MeshObjectSpec spec{tmp.path() / "box.obj", 0.3, std::nullopt, 0.001, ""};
  const ObjectLoadReport report = library.LoadMeshObject(spec);
  const ObjectModel& box = report.model;
  EXPECT_EQ(box.id, "mesh_box");
  EXPECT_EQ(report.mass_source, "given");
  EXPECT_DOUBLE_EQ(box.mass_kg, 0.3);
  const Eigen::Vector3d size(0.02, 0.03, 0.04);
  EXPECT_LT((box.p_MOcm - size / 2).norm(), kIntegralRelTol * size.norm());
  const Eigen::Matrix3d I_expected = BoxMassProperties(size / 2).InertiaForMass(0.3);
  GRASP_EXPECT_MATRIX_NEAR(box.I_O, I_expected, kIntegralRelTol * I_expected.norm());
  const auto bounds = box.CollisionBounds_O();
  EXPECT_LT((bounds[1] - bounds[0] - size).norm(), kIntegralRelTol * size.norm());
  // With a density instead: mass = 24 cm^3 x 500 kg/m^3 = 12 g.
  spec.mass_kg.reset();
  spec.density_kg_m3 = 500.0;
  const ObjectLoadReport by_density = library.LoadMeshObject(spec);
  EXPECT_EQ(by_density.mass_source, "volume x density");
  EXPECT_NEAR(by_density.model.mass_kg, 0.012, kIntegralRelTol * 0.012);
  EXPECT_EQ(library.decomposition().decompositions(), 1);  // the second load hit the cache
  EXPECT_EQ(library.decomposition().cache_hits(), 1);
}

TEST(LoadMeshObject, BadMeshesAndArgumentsGiveClearErrors) {
  ScopedTempDir tmp;
  const ObjectLibrary library(std::nullopt, AssetsDir(), {}, ParamsWithCache(tmp.path() / "c"));
  auto load = [&](const std::string& name, double scale) {
    return library.LoadMeshObject({tmp.path() / name, 0.1, std::nullopt, scale, ""});
  };
  WriteTextFile(tmp.path() / "empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  GRASP_EXPECT_THROW_MESSAGE(load("empty.obj", 1.0), InputError, "empty.obj");
  WriteTextFile(tmp.path() / "nan.obj",
                "v 0 0 0\nv 0.1 0 0\nv 0 nan 0\nv 0 0 0.1\n"
                "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
  GRASP_EXPECT_THROW_MESSAGE(load("nan.obj", 1.0), InputError, "is not finite (0, nan, 0)");
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
  grasp::testing::BoxVoxelMesh({1, 1, 1}, 0.1, &vertices, &triangles);
  WriteTextFile(tmp.path() / "cube.obj", grasp::testing::ObjText(vertices, triangles));
  GRASP_EXPECT_THROW_MESSAGE(load("cube.obj", 1000.0), InputError, "is 100 m across");
  GRASP_EXPECT_THROW_MESSAGE(load("cube.obj", -1.0), InputError, "scale -1 must be finite and > 0");
  GRASP_EXPECT_THROW_MESSAGE(load("missing.obj", 1.0), InputError,
                             "missing.obj: mesh file not found");
  GRASP_EXPECT_THROW_MESSAGE(library.LoadMeshObject({tmp.path() / "cube.obj", 0.1, 100.0, 1.0, ""}),
                             InputError, "give a mass or a density, not both");
}

// A one-object mirror in `dir` holding the visual mesh of `id` from the YCB mirror and no parts.
void CopyWithoutParts(const fs::path& ycb, const std::string& id, const std::string& mass,
                      const fs::path& dir) {
  fs::create_directories(dir / id);
  for (const char* f : {"textured.obj", "textured.mtl", "texture_map.png"}) {
    fs::copy_file(ycb / id / f, dir / id / f);
  }
  WriteTextFile(dir / "manifest.tsv",
                "id\tmass_kg\tbbox_x_m\tbbox_y_m\tbbox_z_m\ttriangles\tvisual_file\t"
                "collision_file\tsource_repo\tsource_commit\n" +
                    id + "\t" + mass + "\t0.1\t0.1\t0.1\t16384\t" + id +
                    "/textured.obj\t\trepo\tabc\n");
}

// Decomposed vs shipped (CoACD) parts of the same scan. Both are hull unions covering the visual
// mesh, so their bounding boxes agree to the CoACD parts' own deviation from the visual mesh
// (<= 1.5 mm seen on the test objects); 3 mm is the bound. The COM differs because the hull
// sets differ (HACD parts overlap by up to a grid cell, extent / 16 ~ 13 mm for the cracker box,
// near the cuts): 5 mm (2.3% of the 213 mm box) is the bound.
constexpr double kBoundsTol = 0.003;  // [m]
constexpr double kComTol = 0.005;     // [m]

TEST(LoadYcbWithoutParts, CrackerBoxMatchesTheShippedPartsAndHitsTheCache) {
  const auto ycb = YcbDir();
  if (!ycb) GTEST_SKIP() << "GRASP_YCB_DIR not set";
  ScopedTempDir tmp;
  const std::string id = "003_cracker_box";
  CopyWithoutParts(*ycb, id, "0.411", tmp.path() / "mirror");
  const DecompositionParams params = ParamsWithCache(tmp.path() / "cache");
  const ObjectModel shipped = ObjectLibrary(*ycb, AssetsDir()).Load(id);
  const ObjectLibrary library(tmp.path() / "mirror", AssetsDir(), {}, params);
  const ObjectLoadReport report = library.LoadWithReport(id);
  EXPECT_TRUE(report.decomposed);
  EXPECT_EQ(report.mass_source, "manifest");
  EXPECT_EQ(report.model.mass_kg, shipped.mass_kg);
  const auto b = report.model.CollisionBounds_O(), s = shipped.CollisionBounds_O();
  EXPECT_LT(((b[1] - b[0]) - (s[1] - s[0])).cwiseAbs().maxCoeff(), kBoundsTol);
  EXPECT_LT((report.model.p_MOcm - shipped.p_MOcm).norm(), kComTol);
  EXPECT_EQ(library.decomposition().decompositions(), 1);
  // A second library (a new run) on the same cache decomposes nothing.
  const ObjectLibrary again(tmp.path() / "mirror", AssetsDir(), {}, params);
  const ObjectModel cached = again.Load(id);
  EXPECT_EQ(again.decomposition().decompositions(), 0);
  EXPECT_EQ(again.decomposition().cache_hits(), 1);
  EXPECT_TRUE(cached.p_MOcm == report.model.p_MOcm);  // exact: same parts from the cache
}

TEST(LoadYcbWithoutParts, MugGetsSeveralPartsAndAMassFromItsVolume) {
  const auto ycb = YcbDir();
  if (!ycb) GTEST_SKIP() << "GRASP_YCB_DIR not set";
  ScopedTempDir tmp;
  const std::string id = "025_mug";
  CopyWithoutParts(*ycb, id, "-", tmp.path() / "mirror");
  const ObjectLibrary library(tmp.path() / "mirror", AssetsDir(), {},
                              ParamsWithCache(tmp.path() / "cache"));
  const ObjectLoadReport report = library.LoadWithReport(id);
  EXPECT_GT(report.model.parts.size(), 1u);
  EXPECT_EQ(report.mass_source, "volume x density");
  const Material& material = library.materials().ForObject(id);
  EXPECT_DOUBLE_EQ(report.model.mass_kg, report.mass_volume_m3 * material.density_kg_m3);
  // The scan's enclosed volume (the ceramic, not the cup's inside) is far below the filled hull
  // parts' volume.
  EXPECT_LT(report.mass_volume_m3, report.mesh_volume_m3);
}

// A top-down grasp on the rim of an upright mug: the palm above the cup's axis, the pads closing
// across the cup (perpendicular to the handle) on the outside of the wall just below the rim. The
// mesh frame's z is the cup's axis (YCB scan frame) and the handle lies along x (the long side of
// the 117 x 93 mm box). The top-down frame comes from TopDownGraspPose, turned so that x_H (the
// closing axis) is the mug's y axis.
Eigen::Isometry3d RimGraspPose(const ObjectModel& mug, const Eigen::Isometry3d& X_WO,
                               const HandDescription& hand) {
  constexpr double kRimBand_m = 0.003;     // vertices this close to the top are on the rim
  constexpr double kPadBelowRim_m = 0.02;  // pad centres this far below the rim's top
  const Eigen::Matrix3Xd& v = mug.visual.vertices_O;
  const double top = v.row(2).maxCoeff();
  double y_min = 1e9, y_max = -1e9, x_at_y_min = 0.0;
  for (Eigen::Index i = 0; i < v.cols(); ++i) {
    if (v(2, i) < top - kRimBand_m) continue;
    if (v(1, i) < y_min) {
      y_min = v(1, i);
      x_at_y_min = v(0, i);
    }
    y_max = std::max(y_max, v(1, i));
  }
  EXPECT_GT(y_max - y_min, 0.08) << "the rim should span the cup's ~93 mm diameter";
  const Eigen::Vector3d p_W_rim = X_WO * Eigen::Vector3d(x_at_y_min, 0.5 * (y_min + y_max), top);
  // Pad centre below the palm centre along z_H at the open preshape.
  const Eigen::VectorXd q = hand.JointPositionsForActuator(hand.actuator.open_position_rad);
  const double pad_z_H = hand.PadPosesInHand(q).at(0).translation().z();
  Eigen::Isometry3d X_WH = TopDownGraspPose(mug, X_WO, hand);
  X_WH.linear() = X_WH.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  X_WH.translation() = p_W_rim + Eigen::Vector3d(0, 0, pad_z_H - kPadBelowRim_m);
  return X_WH;
}

struct RimGraspResult {
  ClosingStatus grasp = ClosingStatus::kSimFault;
  GraspStatus lift = GraspStatus::kSimFault;  // of the lift, or why there was none
  double pad_sum[2] = {0.0, 0.0};
  double displacement_m = 0.0;  // of the mug in the hand from the reading to the decision
};

RimGraspResult GraspTheRim(const ObjectModel& mug, std::uint64_t seed) {
  static const SceneAssets assets = SceneAssets::LoadDefaults(SourceDir() / "assets");
  // The 93 mm cup plus 23 mm on each side: at 12 cm the open fingertips of the adaptive hand land
  // on the rim while approaching (seed 1: the distal phalanx curls on it and knocks the mug away).
  constexpr double kOpening_m = 0.14;
  GraspScene scene(assets, mug, seed);
  const GraspAttempt attempt =
      scene.Grasp(RimGraspPose(mug, scene.X_WO_true(), assets.hand), kOpening_m);
  RimGraspResult r;
  r.grasp = attempt.closing.status;
  r.pad_sum[0] = attempt.reading.PadSum(0);
  r.pad_sum[1] = attempt.reading.PadSum(1);
  if (attempt.closing.touching()) {
    const LiftResult lifted = scene.Lift();
    r.lift = lifted.status;
    r.displacement_m = lifted.displacement_m;
  } else {
    r.lift = attempt.closing.UnliftedOutcome();
  }
  return r;
}

// The mug decomposed from its visual mesh, with the manifest's mass, lifted by its rim: the same
// outcome as with the shipped CoACD parts, both pads on the wall, and the mug moves in the hand by
// about as much. (Both part sets fill the cup's opening, docs/objects.md, so a finger cannot go
// inside; the rim grasp tests the wall's outside near the top, where the hulls are cut.)
TEST(LoadYcbWithoutParts, MugRimGraspBehavesLikeWithTheShippedParts) {
  const auto ycb = YcbDir();
  if (!ycb) GTEST_SKIP() << "GRASP_YCB_DIR not set";
  ScopedTempDir tmp;
  const std::string id = "025_mug";
  CopyWithoutParts(*ycb, id, "0.118", tmp.path() / "mirror");  // the manifest's mass
  const ObjectModel shipped = ObjectLibrary(*ycb, AssetsDir()).Load(id);
  const ObjectModel decomposed =
      ObjectLibrary(tmp.path() / "mirror", AssetsDir(), {}, ParamsWithCache(tmp.path() / "cache"))
          .Load(id);
  ASSERT_GT(decomposed.parts.size(), 1u);
  // The mug's motion in the hand during lift, hold and shake: the part sets differ near the rim by
  // up to a grid cell (extent / 16 ~ 7 mm), which moves where the pads meet the wall; 6.1 vs
  // 13.0 mm was seen (seed 1). 10 mm, half the stability threshold of sim.yaml, is the bound.
  constexpr double kDisplacementTol_m = 0.010;
  for (const std::uint64_t seed : {1u, 2u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const RimGraspResult a = GraspTheRim(shipped, seed);
    const RimGraspResult b = GraspTheRim(decomposed, seed);
    ASSERT_EQ(ToString(a.lift), "stable") << "the scenario: the shipped mug lifts by its rim";
    EXPECT_EQ(ToString(b.grasp), ToString(a.grasp));
    EXPECT_EQ(ToString(b.lift), ToString(a.lift));
    EXPECT_NEAR(b.displacement_m, a.displacement_m, kDisplacementTol_m);
    std::printf("seed %d: shipped %s %.4f m, decomposed %s %.4f m, pads %.2f %.2f / %.2f %.2f\n",
                static_cast<int>(seed), ToString(a.lift).c_str(), a.displacement_m,
                ToString(b.lift).c_str(), b.displacement_m, a.pad_sum[0], a.pad_sum[1],
                b.pad_sum[0], b.pad_sum[1]);
    for (int k = 0; k < 2; ++k) {
      EXPECT_GT(a.pad_sum[k], 0.0) << "shipped: pad " << k << " touches the wall";
      EXPECT_GT(b.pad_sum[k], 0.0) << "decomposed: pad " << k << " touches the wall";
    }
  }
}

}  // namespace
}  // namespace grasp::sim
