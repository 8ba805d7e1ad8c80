#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/objects/object_set.h"

#include <set>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "grasp/common/error.h"
#include "grasp_sim/objects/mass_properties.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;
using grasp::testing::SourceDir;
using grasp::testing::YcbDir;

fs::path ObjectAssetsDir() { return SourceDir() / "assets" / "objects"; }

// The 42 test objects of BRIEF.md.
const std::vector<std::string>& TestIds() {
  static const std::vector<std::string> ids =
      LoadObjectSet(ObjectAssetsDir() / "test_set.yaml").ids();
  return ids;
}

// Objects whose manifest mass is trusted (not one of the doubtful families).
constexpr const char* kTrusted[] = {
    "002_master_chef_can", "006_mustard_bottle", "011_banana", "035_power_drill", "025_mug",
    "077_rubiks_cube"};

// "Match the manifest" means within 1% (issue 2). The visual mesh is the one the manifest's
// bounding box was measured on, so the 1% is a margin over rounding to 0.1 mm (<= 0.7% for the
// smallest, 14.7 mm, size).
constexpr double kManifestRelTol = 0.01;

TEST(ObjectLibrary, YcbMassAndBoundingBoxMatchManifest) {
  const auto dir = YcbDir();
  if (!dir) GTEST_SKIP() << "GRASP_YCB_DIR is unset";
  const ObjectLibrary library(*dir, ObjectAssetsDir());
  EXPECT_FALSE(library.using_stand_ins());
  for (const char* id : kTrusted) {
    SCOPED_TRACE(id);
    const ObjectModel model = library.Load(id);
    const YcbManifestEntry& entry = library.manifest()->Find(id);
    EXPECT_FALSE(model.is_stand_in);
    EXPECT_NEAR(model.mass_kg / entry.mass_kg, 1.0, kManifestRelTol);
    const Eigen::Vector3d size =
        model.visual.vertices_O.rowwise().maxCoeff() - model.visual.vertices_O.rowwise().minCoeff();
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(size[i] / entry.bbox_m[i], 1.0, kManifestRelTol);
    EXPECT_EQ(model.visual.triangles.cols(), entry.triangles);
    EXPECT_EQ(model.parts.size(), entry.collision_files.size());
    EXPECT_EQ(model.visual.uv.cols(), model.visual.vertices_O.cols());
    EXPECT_TRUE(fs::is_regular_file(model.visual.texture_file)) << model.visual.texture_file;
    EXPECT_GT(model.friction, 0.0);
  }
}

TEST(ObjectLibrary, YcbComIsOffTheScanOriginAndPartsAreRecentred) {
  const auto dir = YcbDir();
  if (!dir) GTEST_SKIP() << "GRASP_YCB_DIR is unset";
  const ObjectLibrary library(*dir, ObjectAssetsDir());
  // The drill's scan origin is near its base, not its centre of mass: expect at least 1 cm.
  constexpr double kMinComOffset_m = 0.01;
  const ObjectModel drill = library.Load("035_power_drill");
  EXPECT_GT(drill.p_MOcm.norm(), kMinComOffset_m) << drill.p_MOcm.transpose();
  // In O the solid's centroid is the origin: recompute it from the stored (shifted) hulls.
  MassProperties solid;
  for (const ConvexPart& part : drill.parts) {
    ASSERT_EQ(part.kind, ConvexPart::Kind::kHull);
    solid = CombineMassProperties(solid, HullMassProperties(part.X_OP * part.points_P));
  }
  constexpr double kRecentreTol_m = 1e-9;  // rounding of a ~0.1 m object's integrals
  GRASP_EXPECT_MATRIX_NEAR(solid.p_Mcm, Eigen::Vector3d::Zero(), kRecentreTol_m);
  // The inertia is the unit-density one scaled by mass / volume, and is symmetric positive.
  GRASP_EXPECT_MATRIX_NEAR(drill.I_O, solid.InertiaForMass(drill.mass_kg).eval(), 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(drill.I_O).eigenvalues().minCoeff(), 0);
  // The visual mesh moved with the parts: both boxes overlap around the origin.
  const auto bounds = drill.CollisionBounds_O();
  EXPECT_TRUE((bounds[0].array() < 0).all() && (bounds[1].array() > 0).all());
}

TEST(ObjectLibrary, DoubtfulMassesAreCorrectedAndTrustedOnesKept) {
  const auto dir = YcbDir();
  if (!dir) GTEST_SKIP() << "GRASP_YCB_DIR is unset";
  const ObjectLibrary library(*dir, ObjectAssetsDir());
  // The corrections that docs/objects.md lists: all in the doubtful families, none a test object.
  const std::set<std::string> expected = {
      "063-a_marbles",      "063-b_marbles",      "070-a_colored_wood_blocks", "072-c_toy_airplane",
      "072-d_toy_airplane", "072-e_toy_airplane", "073-a_lego_duplo",          "073-b_lego_duplo",
      "073-c_lego_duplo",   "073-f_lego_duplo"};
  std::set<std::string> corrected;
  for (const std::string& id : library.ids()) {
    const ObjectLoadReport report = library.LoadWithReport(id);
    ASSERT_TRUE(report.mass_check.has_value());
    const MassCheck& check = *report.mass_check;
    if (check.corrected) {
      corrected.insert(id);
      EXPECT_GE(check.mass_kg / check.volume_m3, check.min_density_kg_m3) << id;
      EXPECT_LE(check.mass_kg / check.volume_m3, check.max_density_kg_m3) << id;
    } else {
      EXPECT_EQ(report.model.mass_kg, check.manifest_mass_kg) << id;
    }
  }
  EXPECT_EQ(corrected, expected);
}

TEST(ObjectLibrary, StandInsForAllTestObjects) {
  const ObjectLibrary library(std::nullopt, ObjectAssetsDir());
  EXPECT_TRUE(library.using_stand_ins());
  EXPECT_NE(library.SourceDescription().find("STAND-INS"), std::string::npos);
  ASSERT_EQ(library.ids(), TestIds());
  for (const std::string& id : TestIds()) {
    SCOPED_TRACE(id);
    const ObjectModel model = library.Load(id);
    const StandInSpec& spec = *library.stand_ins().FindOrNull(id);
    EXPECT_TRUE(model.is_stand_in);
    EXPECT_EQ(model.id, id);
    EXPECT_EQ(model.mass_kg, spec.mass_kg);
    ASSERT_EQ(model.parts.size(), 1u);
    EXPECT_NE(model.parts[0].kind, ConvexPart::Kind::kHull);
    // Boxes and the cylinder axis keep the YCB size exactly; the other sizes are means.
    const auto bounds = model.CollisionBounds_O();
    const Eigen::Vector3d size = bounds[1] - bounds[0];
    constexpr double kRoundingTol_m = 1e-12;
    if (spec.kind == ConvexPart::Kind::kBox) {
      GRASP_EXPECT_MATRIX_NEAR(size, spec.size_m, kRoundingTol_m);
    }
    if (spec.kind == ConvexPart::Kind::kCylinder) {
      EXPECT_NEAR(size[spec.axis], spec.size_m[spec.axis], kRoundingTol_m);
    }
    EXPECT_GT(model.I_O.diagonal().minCoeff(), 0.0);
    EXPECT_GT(model.visual.triangles.cols(), 0);
  }
}

TEST(ObjectLibrary, NonTestIdWithoutMirrorIsAClearError) {
  const ObjectLibrary library(std::nullopt, ObjectAssetsDir());
  GRASP_EXPECT_THROW_MESSAGE(library.Load("026_sponge"), InputError,
                             "stand-ins exist only for the 42 test objects");
  GRASP_EXPECT_THROW_MESSAGE(library.Load("026_sponge"), InputError, "'026_sponge'");
}

TEST(ObjectLibrary, UnknownIdNamesIdAndManifest) {
  const auto dir = YcbDir();
  if (!dir) GTEST_SKIP() << "GRASP_YCB_DIR is unset";
  const ObjectLibrary library(*dir, ObjectAssetsDir());
  GRASP_EXPECT_THROW_MESSAGE(library.Load("999_unicorn"), InputError,
                             "unknown object id '999_unicorn'");
  GRASP_EXPECT_THROW_MESSAGE(library.Load("999_unicorn"), InputError, "manifest.tsv");
}

TEST(ObjectLibrary, DirectoryWithoutManifestIsAClearError) {
  ScopedTempDir tmp;
  GRASP_EXPECT_THROW_MESSAGE(ObjectLibrary(tmp.path(), ObjectAssetsDir()), InputError,
                             "no manifest.tsv in the YCB directory");
}

TEST(ObjectLibrary, BrokenMeshIsAClearError) {
  const auto dir = YcbDir();
  if (!dir) GTEST_SKIP() << "GRASP_YCB_DIR is unset";
  // A one-object mirror whose collision part is not a mesh.
  ScopedTempDir tmp;
  const std::string id = "005_tomato_soup_can";
  fs::create_directories(tmp.path() / id);
  for (const char* f : {"textured.obj", "textured.mtl", "texture_map.png"}) {
    fs::copy_file(*dir / id / f, tmp.path() / id / f);
  }
  grasp::testing::WriteTextFile(tmp.path() / id / "textured_coacd_0.stl", "solid broken\n");
  grasp::testing::WriteTextFile(
      tmp.path() / "manifest.tsv",
      "id\tmass_kg\tbbox_x_m\tbbox_y_m\tbbox_z_m\ttriangles\tvisual_file\tcollision_file\t"
      "source_repo\tsource_commit\n" +
          id + "\t0.349\t0.0679\t0.0677\t0.1019\t16384\t" + id + "/textured.obj\t" + id +
          "/textured_coacd_0.stl\trepo\tabc\n");
  const ObjectLibrary library(tmp.path(), ObjectAssetsDir());
  GRASP_EXPECT_THROW_MESSAGE(library.Load(id), InputError, "textured_coacd_0.stl");
  // And a texture that went missing.
  fs::remove(tmp.path() / id / "texture_map.png");
  fs::copy_file(*dir / id / "textured_coacd_0.stl", tmp.path() / id / "textured_coacd_0.stl",
                fs::copy_options::overwrite_existing);
  GRASP_EXPECT_THROW_MESSAGE(library.Load(id), InputError, "texture file 'texture_map.png'");
}

TEST(CheckMass, ReplacesOnlyImplausibleDensities) {
  Material glass{"glass", 0.35, 2500, 1500, 2700};
  const double volume = 1e-4;                               // 100 cm^3
  EXPECT_FALSE(CheckMass(0.2, volume, glass).corrected);    // 2000 kg/m^3
  const MassCheck light = CheckMass(0.001, volume, glass);  // 10 kg/m^3
  EXPECT_TRUE(light.corrected);
  EXPECT_DOUBLE_EQ(light.mass_kg, 0.25);
  EXPECT_TRUE(CheckMass(0.3, volume, glass).corrected);  // 3000 kg/m^3
}

}  // namespace
}  // namespace grasp::sim
