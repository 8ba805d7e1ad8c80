#include "cli/mesh_object_flags.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "grasp/common/error.h"
#include "test_utilities/decomposition_meshes.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

using grasp::testing::ScopedTempDir;
using grasp::testing::SourceDir;

// Parses `args` (after the program name) on an app carrying only the mesh-object flags.
// The flags outlive the app: the options write into the shared MeshObjectFlags.
std::shared_ptr<MeshObjectFlags> ParseFlags(std::vector<std::string> args) {
  CLI::App app("test");
  std::shared_ptr<MeshObjectFlags> flags = AddMeshObjectFlags(app);
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  app.parse(args);
  return flags;
}

TEST(MeshObjectFlags, LoadTheObjectAndRejectBadInput) {
  ScopedTempDir tmp;
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
  grasp::testing::BoxVoxelMesh({1, 1, 2}, 40.0, &vertices, &triangles);  // 40 x 40 x 80 mm, in mm
  const std::string mesh = (tmp.path() / "block.obj").string();
  grasp::testing::WriteTextFile(mesh, grasp::testing::ObjText(vertices, triangles));
  sim::DecompositionParams params =
      sim::DecompositionParams::Load(SourceDir() / "assets" / "configs" / "decomposition.yaml");
  params.cache_dir = tmp.path() / "cache";
  const sim::ObjectLibrary library(std::nullopt, SourceDir() / "assets" / "objects", {}, params);

  EXPECT_FALSE(LoadMeshObjectFromFlags(*ParseFlags({}), library).has_value());
  const auto report = LoadMeshObjectFromFlags(
      *ParseFlags({"--mesh", mesh, "--mass", "0.25", "--scale", "0.001"}), library);
  ASSERT_TRUE(report.has_value());
  EXPECT_EQ(report->model.id, "mesh_block");
  EXPECT_EQ(report->model.mass_kg, 0.25);
  // Without --scale the block is 80 m tall: an InputError (exit status 2 in `grasp`).
  GRASP_EXPECT_THROW_MESSAGE(LoadMeshObjectFromFlags(*ParseFlags({"--mesh", mesh}), library),
                             InputError, "the object is 80 m across");
  EXPECT_THROW(ParseFlags({"--mass", "0.3"}), CLI::ParseError);  // --mass needs --mesh
  EXPECT_THROW(ParseFlags({"--mesh", mesh, "--mass", "1", "--density", "2"}), CLI::ParseError);
}

}  // namespace
}  // namespace grasp::cli
