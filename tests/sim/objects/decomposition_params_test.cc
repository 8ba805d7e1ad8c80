#include "grasp_sim/objects/decomposition_params.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;
using grasp::testing::SourceDir;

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

}  // namespace
}  // namespace grasp::sim
