// The config hash covers every file the loaders read (pipeline/pipeline_context.h): a run folder
// resumes only under the config it was made with, so a file that shapes results but is left out
// of the hash would let a run resume under changed settings.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "experiments/batch/batch_test_utilities.h"
#include "pipeline/pipeline_context.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

namespace fs = std::filesystem;
using grasp::testing::ScratchDir;

PipelineContext Context(const fs::path& assets, const fs::path& out) {
  return MakePipelineContext(assets, assets / "configs" / "reproduce.yaml", /*quick=*/true,
                             std::nullopt, out, BatchOptions{});
}

bool Hashes(const PipelineContext& ctx, const fs::path& file) {
  return std::any_of(ctx.hashed_files.begin(), ctx.hashed_files.end(), [&](const fs::path& f) {
    return fs::weakly_canonical(f) == fs::weakly_canonical(file);
  });
}

// Every file of the assets whose absence stops the context from loading is one the loaders read:
// it must be hashed. (A file read only later, on demand, would escape this check: the loaders
// read every config when they are made, which the decomposition config's case below pins.)
TEST(ConfigHash, CoversEveryFileTheLoadersRead) {
  ScratchDir dir;
  const fs::path assets = dir.path() / "assets";
  fs::copy(grasp::testing::SourceDir() / "assets", assets, fs::copy_options::recursive);
  const PipelineContext ctx = Context(assets, dir.path() / "out");
  EXPECT_TRUE(Hashes(ctx, assets / "configs" / "decomposition.yaml"));
  int needed = 0;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(assets)) {
    if (!entry.is_regular_file()) continue;
    const fs::path file = entry.path();
    if (file.filename() == "reproduce.yaml") continue;  // the config itself: its text hash
    const fs::path aside = dir.path() / "aside";
    fs::rename(file, aside);
    bool loads = true;
    try {
      Context(assets, dir.path() / "out");
    } catch (const std::exception&) {
      loads = false;
    }
    fs::rename(aside, file);
    if (loads) continue;
    ++needed;
    EXPECT_TRUE(Hashes(ctx, file)) << file << " is read by the loaders but not hashed";
  }
  EXPECT_GE(needed, 9);  // hand YAML and URDF, sim, camera, scene, materials, stand-ins, sets
}

TEST(ConfigHash, ChangesWithTheDecompositionConfig) {
  ScratchDir dir;
  const fs::path assets = dir.path() / "assets";
  fs::copy(grasp::testing::SourceDir() / "assets", assets, fs::copy_options::recursive);
  const std::string before = Context(assets, dir.path() / "out").config_hash;
  // A comment changes nothing that shapes results (ContentForHash re-emits the YAML).
  std::ofstream(assets / "configs" / "decomposition.yaml", std::ios::app) << "# a note\n";
  EXPECT_EQ(Context(assets, dir.path() / "out").config_hash, before);
  const fs::path file = assets / "configs" / "decomposition.yaml";
  std::string text = grasp::testing::ReadBytes(file);
  const std::size_t at = text.find("grid_cells: 16");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "grid_cells: 17");
  std::ofstream(file) << text;
  EXPECT_NE(Context(assets, dir.path() / "out").config_hash, before);
}

}  // namespace
}  // namespace grasp::cli
