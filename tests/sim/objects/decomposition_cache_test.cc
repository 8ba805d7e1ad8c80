#include "grasp_sim/objects/decomposition_cache.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "test_utilities/decomposition_meshes.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;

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
  // Another reading of the same file (a hand mesh placed by its nodes) has its own entry.
  EXPECT_NE(cache.CacheFileFor(mesh, "placed"), cache.CacheFileFor(mesh));
  // A corrupt cache file is recomputed, not trusted.
  grasp::testing::WriteTextFile(cache.CacheFileFor(mesh), "garbage\n");
  cache.Parts(mesh, vertices, triangles);
  EXPECT_EQ(cache.decompositions(), 2);
}

}  // namespace
}  // namespace grasp::sim
