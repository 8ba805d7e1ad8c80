// Every YAML file the program reads rejects a key it does not know, naming the file and the key
// (issue 15): the project's own asset files, each with one key added at the top level and one in
// a nested mapping.
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp_sim/objects/decomposition_params.h"
#include "grasp_sim/objects/material_table.h"
#include "grasp_sim/objects/object_set.h"
#include "grasp_sim/scene/scene_assets.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;
using grasp::testing::SourceDir;
using grasp::testing::WriteTextFile;

// One variant of an asset file: `inserted` goes before the first `anchor` (a whole line's start),
// or at the end of the file when `anchor` is empty.
struct Variant {
  std::string asset;     // path below assets/
  std::string anchor;    // text the inserted line goes before
  std::string inserted;  // the line with the unknown key
  std::string key;       // its dotted path in the error message
};

// Writes the assets folder's copy with `v` applied into `dir` and returns the changed file.
fs::path WriteVariant(const ScopedTempDir& dir, const Variant& v) {
  const fs::path assets = SourceDir() / "assets";
  for (const char* f : {"configs/sim.yaml", "configs/camera.yaml", "configs/scene.yaml",
                        "configs/decomposition.yaml", "hands/two_finger_adaptive.yaml",
                        "hands/two_finger_adaptive.urdf", "objects/materials.yaml",
                        "objects/test_set.yaml", "objects/training_set.yaml"}) {
    fs::create_directories((dir.path() / f).parent_path());
    WriteTextFile(dir.path() / f, ReadWholeFile(assets / f));
  }
  const fs::path file = dir.path() / v.asset;
  std::string text = ReadWholeFile(file);
  const std::size_t at = v.anchor.empty() ? text.size() : text.find(v.anchor);
  EXPECT_NE(at, std::string::npos) << v.asset << ": no '" << v.anchor << "'";
  text.insert(at == std::string::npos ? text.size() : at, v.inserted);
  WriteTextFile(file, text);
  return file;
}

// Loads the variant's file with the loader the program uses for it.
void Load(const ScopedTempDir& dir, const Variant& v) {
  const fs::path d = dir.path();
  if (v.asset == "configs/decomposition.yaml") {
    (void)DecompositionParams::Load(d / v.asset);
  } else if (v.asset == "objects/materials.yaml") {
    (void)MaterialTable::Load(d / v.asset);
  } else if (v.asset.starts_with("objects/")) {
    (void)LoadObjectSet(d / v.asset);
  } else {
    (void)SceneAssets::LoadDefaults(d);
  }
}

TEST(ConfigFiles, TheProjectsFilesLoad) {
  const ScopedTempDir dir;
  for (const char* asset :
       {"configs/decomposition.yaml", "objects/materials.yaml", "objects/test_set.yaml",
        "objects/training_set.yaml", "configs/sim.yaml"}) {
    const Variant unchanged{asset, "", "", ""};
    WriteVariant(dir, unchanged);
    EXPECT_NO_THROW(Load(dir, unchanged)) << asset;
  }
}

TEST(ConfigFiles, AnUnknownKeyInEveryFileIsAnErrorNamingFileAndKey) {
  const std::vector<Variant> variants = {
      {"configs/sim.yaml", "", "gravity_vector: [0, 0, -9.81]\n", "gravity_vector"},
      {"configs/sim.yaml", "  time_step_s:", "  time_stepp_s: 0.002\n", "physics.time_stepp_s"},
      {"configs/camera.yaml", "", "stereo: true\n", "stereo"},
      {"configs/camera.yaml", "    fy: 525", "    skew: 0.0\n", "depth_camera.intrinsics.skew"},
      {"configs/scene.yaml", "", "table: {}\n", "table"},
      {"configs/scene.yaml", "  x_range_m:", "  z_range_m: 0.1\n", "placement.z_range_m"},
      {"configs/decomposition.yaml", "", "solver: hacd\n", "solver"},
      {"configs/decomposition.yaml", "  grid_cells:", "  grid_size: 8\n",
       "decomposition.grid_size"},
      {"hands/two_finger_adaptive.yaml", "", "thumbs: 2\n", "thumbs"},
      {"hands/two_finger_adaptive.yaml", "  transmission_ratio:", "  transmision_ratio: 1\n",
       "finger_mechanism.transmision_ratio"},
      {"hands/two_finger_adaptive.yaml", "  contact_stiffness_n_m:", "  stifness: 1\n",
       "skin.stifness"},
      {"hands/two_finger_adaptive.yaml", "  closing_speed_rad_s:", "  closing_sped_rad_s: 1\n",
       "actuator.closing_sped_rad_s"},
      {"hands/two_finger_adaptive.yaml", "    link: finger_0_distal", "    colour: red\n",
       "pads[0].colour"},
      {"objects/materials.yaml", "", "units: si\n", "units"},
      {"objects/materials.yaml", "    friction: 0.6", "    colour: brown\n",
       "materials.cardboard.colour"},
      {"objects/test_set.yaml", "", "version: 2\n", "version"},
      {"objects/test_set.yaml", "    use: true", "    weight_kg: 0.4\n", "objects[0].weight_kg"},
      {"objects/training_set.yaml", "  count: 40", "  seed: 1\n", "procedural.seed"},
      {"objects/training_set.yaml", "  count: 24", "  seed: 1\n", "off_centre.seed"},
  };
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.asset + ": " + v.key);
    const ScopedTempDir dir;
    const fs::path file = WriteVariant(dir, v);
    GRASP_EXPECT_THROW_MESSAGE(Load(dir, v), InputError,
                               file.string() + ": unknown key '" + v.key + "'");
  }
}

}  // namespace
}  // namespace grasp::sim
