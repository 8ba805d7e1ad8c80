#include "grasp_sim/objects/material_table.h"

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

using grasp::testing::ScopedTempDir;
using grasp::testing::WriteTextFile;

TEST(MaterialTable, ProjectTableResolvesIdsAndFamilies) {
  const MaterialTable table =
      MaterialTable::Load(grasp::testing::SourceDir() / "assets/objects/materials.yaml");
  EXPECT_EQ(table.ForObject("003_cracker_box").name, "cardboard");
  EXPECT_EQ(table.ForObject("073-c_lego_duplo").name, "hollow_toy_plastic");  // prefix "073-"
  EXPECT_EQ(table.ForObject("proc_box_0001").name, "procedural");             // prefix "proc_"
  EXPECT_EQ(table.ForObject("999_unlisted").name, "plastic");                 // default
  GRASP_EXPECT_THROW_MESSAGE(table.Get("unobtainium"), InputError, "'unobtainium'");
}

TEST(MaterialTable, BadValuesNameFileAndField) {
  ScopedTempDir tmp;
  const auto file = tmp.path() / "m.yaml";
  const std::string good =
      "default_material: a\nobjects: {x: a}\nmaterials:\n  a: {friction: 0.5, density_kg_m3: 100, "
      "plausible_density_kg_m3: [50, 200]}\n";
  WriteTextFile(file, good);
  EXPECT_NO_THROW(MaterialTable::Load(file));
  WriteTextFile(file,
                "default_material: a\nobjects: {}\nmaterials:\n  a: {friction: -1, "
                "density_kg_m3: 100, plausible_density_kg_m3: [50, 200]}\n");
  GRASP_EXPECT_THROW_MESSAGE(MaterialTable::Load(file), InputError, "materials.a.friction");
  WriteTextFile(file,
                "default_material: a\nobjects: {}\nmaterials:\n  a: {friction: 0.5, "
                "density_kg_m3: 300, plausible_density_kg_m3: [50, 200]}\n");
  GRASP_EXPECT_THROW_MESSAGE(MaterialTable::Load(file), InputError, "need min <= density_kg_m3");
  WriteTextFile(file, good + "  b: {friction: 0.5}\n");
  GRASP_EXPECT_THROW_MESSAGE(MaterialTable::Load(file), InputError, "materials.b.density_kg_m3");
  WriteTextFile(file,
                "default_material: a\nobjects: {x: zz}\nmaterials:\n  a: {friction: 0.5, "
                "density_kg_m3: 100, plausible_density_kg_m3: [50, 200]}\n");
  GRASP_EXPECT_THROW_MESSAGE(MaterialTable::Load(file), InputError, "unknown material 'zz'");
}

}  // namespace
}  // namespace grasp::sim
