#include "grasp_sim/objects/convex_decomposition.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/objects/mass_properties.h"
#include "test_utilities/decomposition_meshes.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;
using grasp::testing::SourceDir;

// Box union bounds: the parts are hulls of the mesh's own vertices, so their union's bounding box
// is the mesh's exactly (up to the hull computer's snapping back onto input points: exact).
constexpr double kExactBoundsTol = 1e-12;  // [m]

Eigen::Matrix3Xd AllPoints(const std::vector<Eigen::Matrix3Xd>& parts) {
  Eigen::Index total = 0;
  for (const auto& p : parts) total += p.cols();
  Eigen::Matrix3Xd all(3, total);
  Eigen::Index at = 0;
  for (const auto& p : parts) {
    all.middleCols(at, p.cols()) = p;
    at += p.cols();
  }
  return all;
}

TEST(DecompositionParams, ShippedConfigLoadsAndBadValuesAreNamed) {
  const fs::path file = SourceDir() / "assets" / "configs" / "decomposition.yaml";
  const DecompositionParams p = DecompositionParams::Load(file);
  EXPECT_EQ(p.grid_cells, 16);
  EXPECT_TRUE(p.cache_dir.empty());
  ScopedTempDir tmp;
  grasp::testing::WriteTextFile(tmp.path() / "d.yaml", "decomposition:\n  grid_cells: 2\n");
  GRASP_EXPECT_THROW_MESSAGE(DecompositionParams::Load(tmp.path() / "d.yaml"), InputError,
                             "missing field 'decomposition.max_concavity'");
  DecompositionParams bad = p;
  bad.grid_cells = 2;
  GRASP_EXPECT_THROW_MESSAGE(bad.Validate("cfg"), InputError,
                             "cfg: field 'decomposition.grid_cells' = 2 must be in [4, 256]");
}

TEST(DecomposeConvex, ConcaveUShapeGetsSeveralPartsCoveringEveryVertex) {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
  grasp::testing::UMesh(0.02, &vertices, &triangles);
  ASSERT_GT(MeshMassProperties(vertices, triangles).volume_m3, 0.0);  // the helper is outward
  const DecompositionParams params;
  const auto parts = DecomposeConvex(vertices, triangles, params, "u");
  EXPECT_GE(parts.size(), 2u);  // one hull would fill the notch
  const Eigen::Matrix3Xd all = AllPoints(parts);
  EXPECT_LT((all.rowwise().minCoeff() - vertices.rowwise().minCoeff()).norm(), kExactBoundsTol);
  EXPECT_LT((all.rowwise().maxCoeff() - vertices.rowwise().maxCoeff()).norm(), kExactBoundsTol);
  // The block is 0.12 x 0.04 x 0.08 m (one hull: 3.84e-4 m^3); the notch (x, z in [0.04, 0.08],
  // 0.04 x 0.04 x 0.04 = 6.4e-5 m^3) must be mostly left out. Parts may overlap by up to one grid
  // cell (0.12 / 16 = 7.5 mm), so the bound is the one-hull volume less half the notch.
  double volume = 0.0;
  for (const auto& part : parts) volume += HullMassProperties(part).volume_m3;
  EXPECT_LT(volume, 3.84e-4 - 0.5 * 6.4e-5);
  EXPECT_GE(volume, 3.2e-4 * (1.0 - 1e-9));  // at least the solid (3.2e-4 m^3): nothing is cut off
  // Deterministic: the same input gives the same parts, bit for bit.
  const auto again = DecomposeConvex(vertices, triangles, params, "u");
  ASSERT_EQ(again.size(), parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) EXPECT_TRUE(again[i] == parts[i]);
}

TEST(DecomposeConvex, BadMeshesAreNamed) {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
  grasp::testing::BoxVoxelMesh({2, 2, 2}, 0.05, &vertices, &triangles);
  const DecompositionParams params;
  Eigen::Matrix3Xd nan_vertices = vertices;
  nan_vertices(1, 3) = std::numeric_limits<double>::quiet_NaN();
  GRASP_EXPECT_THROW_MESSAGE(DecomposeConvex(nan_vertices, triangles, params, "m.obj"), InputError,
                             "m.obj: vertex 3 is not finite");
  GRASP_EXPECT_THROW_MESSAGE(DecomposeConvex(vertices, Eigen::Matrix3Xi(3, 0), params, "m.obj"),
                             InputError, "m.obj: mesh has no triangles");
  Eigen::Matrix3Xd flat = vertices;
  flat.row(2).setZero();
  GRASP_EXPECT_THROW_MESSAGE(DecomposeConvex(flat, triangles, params, "m.obj"), InputError,
                             "m.obj: mesh spans no volume");
  GRASP_EXPECT_THROW_MESSAGE(CheckObjectExtent(1000.0 * vertices, params, "m.obj"), InputError,
                             "m.obj: the object is 100 m across");
}

TEST(DecompositionFile, RoundTripsExactlyAndRejectsCorruptFiles) {
  ScopedTempDir tmp;
  Eigen::Matrix3Xd a(3, 2), b(3, 1);
  a << 0.1, 1.0 / 3.0, -2e-17, 5.0, 7.25, 1e-300;
  b << -0.0, 123456.789, 2.0 / 7.0;
  WriteDecompositionFile(tmp.path() / "x.parts", {a, b});
  const auto read = ReadDecompositionFile(tmp.path() / "x.parts");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_TRUE(read[0] == a);  // exact: shortest round-trip decimals
  EXPECT_TRUE(read[1] == b);
  grasp::testing::WriteTextFile(tmp.path() / "bad.parts",
                                "grasp-convex-decomposition 1\nparts 1\npoints 2\n1 2 3\n");
  GRASP_EXPECT_THROW_MESSAGE(ReadDecompositionFile(tmp.path() / "bad.parts"), InputError,
                             "bad.parts:5: expected three numbers");
  // No temporary files are left behind by the atomic write.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(tmp.path())) files += entry.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST(DecompositionCache, SecondRequestIsAHitAndParametersChangeTheKey) {
  ScopedTempDir tmp;
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
  grasp::testing::UMesh(0.02, &vertices, &triangles);
  const fs::path mesh = tmp.path() / "u.obj";
  grasp::testing::WriteTextFile(mesh, grasp::testing::ObjText(vertices, triangles));
  DecompositionParams params;
  params.cache_dir = tmp.path() / "cache";
  const DecompositionCache cache(params);
  const auto first = cache.Parts(mesh, vertices, triangles);
  const auto second = cache.Parts(mesh, vertices, triangles);
  EXPECT_EQ(cache.decompositions(), 1);
  EXPECT_EQ(cache.cache_hits(), 1);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_TRUE(first[i] == second[i]);
  EXPECT_TRUE(fs::is_regular_file(cache.CacheFileFor(mesh)));
  params.grid_cells = 12;
  EXPECT_NE(DecompositionCache(params).CacheFileFor(mesh), cache.CacheFileFor(mesh));
  // A corrupt cache file is recomputed, not trusted.
  grasp::testing::WriteTextFile(cache.CacheFileFor(mesh), "garbage\n");
  cache.Parts(mesh, vertices, triangles);
  EXPECT_EQ(cache.decompositions(), 2);
}

}  // namespace
}  // namespace grasp::sim
