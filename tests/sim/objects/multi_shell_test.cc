// Collision files of several closed shells (issue 31): one convex part per shell, never the hull
// of the whole file. Every mesh here is written by the test.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/objects/mesh_loading.h"
#include "grasp_sim/objects/object_library.h"
#include "test_utilities/decomposition_meshes.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace multi_shell_test {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;
using grasp::testing::SourceDir;
using grasp::testing::WriteTextFile;

// Polyhedral integrals over exact box meshes: only rounding error.
constexpr double kRelTol = 1e-9;

// A closed mesh (vertices, outward triangles) as plain data, to write as STL or OBJ.
struct Shell {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
};

// The closed outward boundary of the axis-aligned box of half sizes `half` centred at `centre`.
Shell BoxShell(const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  Shell box;
  box.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    box.vertices.col(i) = centre + sign.cwiseProduct(half);
  }
  box.triangles.resize(3, 12);
  // Two counter-clockwise (seen from outside) triangles per face.
  box.triangles << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 7, 6, 4, 6, 3, 7,               //
      3, 1, 7, 6, 5, 4, 3, 7, 6, 2, 7, 5;
  return box;
}

// An L of three unit voxels (closed, not convex), `cell_m` wide.
Shell LShell(double cell_m) {
  Shell l;
  grasp::testing::VoxelMesh(
      Eigen::Vector3i(2, 2, 1), [](int x, int y, int) { return x == 0 || y == 0; }, cell_m,
      &l.vertices, &l.triangles);
  return l;
}

// `shell` with every triangle turned inside out.
Shell Flipped(Shell shell) {
  shell.triangles.row(1).swap(shell.triangles.row(2));
  return shell;
}

// `shell` without its last triangle (an open mesh).
Shell Holed(Shell shell) {
  shell.triangles.conservativeResize(3, shell.triangles.cols() - 1);
  return shell;
}

// A binary STL of all `shells` in one file: every triangle repeats its three vertices, as STL
// does.
void WriteBinaryStl(const fs::path& file, const std::vector<Shell>& shells) {
  std::uint32_t count = 0;
  for (const Shell& s : shells) count += static_cast<std::uint32_t>(s.triangles.cols());
  std::ofstream out(file, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const Shell& s : shells) {
    for (Eigen::Index t = 0; t < s.triangles.cols(); ++t) {
      const Eigen::Vector3d a = s.vertices.col(s.triangles(0, t)),
                            b = s.vertices.col(s.triangles(1, t)),
                            c = s.vertices.col(s.triangles(2, t));
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
      float record[12];
      for (int k = 0; k < 3; ++k) {
        record[k] = static_cast<float>(n[k]);
        record[3 + k] = static_cast<float>(a[k]);
        record[6 + k] = static_cast<float>(b[k]);
        record[9 + k] = static_cast<float>(c[k]);
      }
      out.write(reinterpret_cast<const char*>(record), sizeof(record));
      const std::uint16_t attribute = 0;
      out.write(reinterpret_cast<const char*>(&attribute), 2);
    }
  }
}

// OBJ text of all `shells` (one vertex list).
std::string ObjOfShells(const std::vector<Shell>& shells) {
  Eigen::Index nv = 0, nt = 0;
  for (const Shell& s : shells) {
    nv += s.vertices.cols();
    nt += s.triangles.cols();
  }
  Eigen::Matrix3Xd v(3, nv);
  Eigen::Matrix3Xi t(3, nt);
  Eigen::Index ov = 0, ot = 0;
  for (const Shell& s : shells) {
    v.middleCols(ov, s.vertices.cols()) = s.vertices;
    t.middleCols(ot, s.triangles.cols()) = s.triangles.array() + static_cast<int>(ov);
    ov += s.vertices.cols();
    ot += s.triangles.cols();
  }
  return grasp::testing::ObjText(v, t);
}

// A one-object mirror in `dir`: object `id` with the visual mesh of `shells`, the collision file
// `collision.stl` holding them all, and the manifest mass `mass` ("-" for none).
void WriteMirror(const fs::path& dir, const std::string& id, const std::vector<Shell>& shells,
                 const std::string& mass) {
  WriteTextFile(dir / id / "visual.obj", ObjOfShells(shells));
  WriteBinaryStl(dir / id / "collision.stl", shells);
  WriteTextFile(dir / "manifest.tsv",
                "id\tmass_kg\tbbox_x_m\tbbox_y_m\tbbox_z_m\ttriangles\tvisual_file\t"
                "collision_file\tsource_repo\tsource_commit\n" +
                    id + "\t" + mass + "\t0.1\t0.1\t0.1\t24\t" + id + "/visual.obj\t" + id +
                    "/collision.stl\trepo\tabc\n");
}

fs::path AssetsDir() { return SourceDir() / "assets" / "objects"; }

// Coordinates that are exact in float, so the STL holds them unrounded.
const Eigen::Vector3d kBigCentre(0.0, 0.0, 0.0), kBigHalf(0.015625, 0.015625, 0.015625);
const Eigen::Vector3d kSmallCentre(0.125, 0.0, 0.0), kSmallHalf(0.0078125, 0.00390625, 0.005859375);

TEST(MultiShellCollision, TwoSeparateCubesAreTwoPartsWithTheShellsMassProperties) {
  ScopedTempDir tmp;
  const std::string id = "900_two_cubes";
  const Shell big = BoxShell(kBigCentre, kBigHalf), small = BoxShell(kSmallCentre, kSmallHalf);
  // 250 kg/m^3 of the cubes' volume (plausible plastic: not corrected).
  const MassProperties expected =
      CombineMassProperties(Translated(BoxMassProperties(kBigHalf), kBigCentre),
                            Translated(BoxMassProperties(kSmallHalf), kSmallCentre));
  const std::string mass_text = std::to_string(250.0 * expected.volume_m3);
  WriteMirror(tmp.path(), id, {big, small}, mass_text);
  const double mass_kg = std::stod(mass_text);
  const ObjectLibrary library(tmp.path(), AssetsDir());
  const ObjectLoadReport report = library.LoadWithReport(id);
  const ObjectModel& model = report.model;
  ASSERT_EQ(model.parts.size(), 2u);
  for (const ConvexPart& part : model.parts) {
    EXPECT_EQ(part.kind, ConvexPart::Kind::kHull);
    EXPECT_EQ(part.points_P.cols(), 8);  // each part is its own cube's hull
  }
  ASSERT_TRUE(report.mass_check.has_value());
  EXPECT_FALSE(report.mass_check->corrected);
  // The solid is the two boxes, 30.5 + 1.4 cm^3, not the hull of both (2.7 times as much).
  EXPECT_NEAR(report.mass_check->volume_m3, expected.volume_m3, kRelTol * expected.volume_m3);
  EXPECT_NEAR(report.mesh_volume_m3, expected.volume_m3, kRelTol * expected.volume_m3);
  const double whole_hull = HullMassProperties(model.visual.vertices_O).volume_m3;
  EXPECT_GT(whole_hull, 2.5 * expected.volume_m3);
  // The centre of mass is the volume-weighted mean of the boxes' centres: 5.6 mm toward the
  // small one.
  EXPECT_LT((model.p_MOcm - expected.p_Mcm).norm(), 1e-12);
  const double big_volume = BoxMassProperties(kBigHalf).volume_m3,
               small_volume = BoxMassProperties(kSmallHalf).volume_m3;
  EXPECT_NEAR(model.p_MOcm.x(), 0.125 * small_volume / (big_volume + small_volume), 1e-12);
  EXPECT_NEAR(model.p_MOcm.x(), 0.0056, 0.0001);
  EXPECT_DOUBLE_EQ(model.mass_kg, mass_kg);
  const Eigen::Matrix3d I = expected.InertiaForMass(mass_kg);
  EXPECT_LT((model.I_O - I).norm(), kRelTol * I.norm());
  // The parts' points in O are the cubes' corners moved by -p_MOcm.
  EXPECT_LT((model.parts[0].points_P.rowwise().mean() - (kBigCentre - expected.p_Mcm)).norm(),
            1e-12);
  EXPECT_LT((model.parts[1].points_P.rowwise().mean() - (kSmallCentre - expected.p_Mcm)).norm(),
            1e-12);
}

TEST(MultiShellCollision, ThreeShellsWithoutAMassTakeTheirVolumeTimesTheDensity) {
  ScopedTempDir tmp;
  const std::string id = "901_three_cubes";
  const Eigen::Vector3d far(0.0, 0.0625, 0.0);
  WriteMirror(tmp.path(), id,
              {BoxShell(kBigCentre, kBigHalf), BoxShell(kSmallCentre, kSmallHalf),
               BoxShell(far, kSmallHalf)},
              "-");
  const ObjectLibrary library(tmp.path(), AssetsDir());
  const ObjectLoadReport report = library.LoadWithReport(id);
  EXPECT_EQ(report.model.parts.size(), 3u);
  const double volume =
      BoxMassProperties(kBigHalf).volume_m3 + 2.0 * BoxMassProperties(kSmallHalf).volume_m3;
  EXPECT_NEAR(report.mesh_volume_m3, volume, kRelTol * volume);
  EXPECT_EQ(report.mass_source, "volume x density");
}

TEST(MultiShellCollision, OneClosedShellIsStillHulledWhole) {
  // An L (not convex) in one file: one part, the hull of all its vertices, as before shells were
  // split; its mass properties are the hull's.
  ScopedTempDir tmp;
  const std::string id = "902_l_block";
  const Shell l = LShell(0.03125);
  WriteMirror(tmp.path(), id, {l}, "-");
  const ObjectLibrary library(tmp.path(), AssetsDir());
  const ObjectLoadReport report = library.LoadWithReport(id);
  ASSERT_EQ(report.model.parts.size(), 1u);
  const double cell3 = 0.03125 * 0.03125 * 0.03125;
  EXPECT_NEAR(report.mesh_volume_m3, 3.0 * cell3, kRelTol * cell3);  // the L's own volume
  const MassProperties hull = HullMassProperties(l.vertices);
  EXPECT_NEAR(hull.volume_m3, 3.5 * cell3, kRelTol * cell3);
  EXPECT_LT((report.model.p_MOcm - hull.p_Mcm).norm(), 1e-12);
  // The same as the part read straight from the file (LoadClosedMesh, then the hull).
  const fs::path file = tmp.path() / id / "collision.stl";
  const HullMesh mesh = LoadClosedMesh(file);
  const std::vector<HullMesh> shells = LoadClosedShells(file);
  ASSERT_EQ(shells.size(), 1u);
  EXPECT_TRUE(shells[0].vertices == mesh.vertices);  // unchanged, vertex for vertex
  EXPECT_TRUE(shells[0].triangles == mesh.triangles);
  ASSERT_EQ(SplitShells(mesh).size(), 1u);
  EXPECT_TRUE(SplitShells(mesh)[0].vertices == mesh.vertices);
}

TEST(MultiShellCollision, ShellsAreWeldedAndInFileOrder) {
  ScopedTempDir tmp;
  WriteBinaryStl(tmp.path() / "two.stl",
                 {BoxShell(kSmallCentre, kSmallHalf), BoxShell(kBigCentre, kBigHalf)});
  const std::vector<HullMesh> shells = LoadClosedShells(tmp.path() / "two.stl");
  ASSERT_EQ(shells.size(), 2u);
  for (const HullMesh& s : shells) {
    EXPECT_EQ(s.vertices.cols(), 8);  // welded: 36 repeated corners -> 8
    EXPECT_EQ(s.triangles.cols(), 12);
    EXPECT_EQ(CountUnpairedEdges(s), 0);
  }
  EXPECT_LT((shells[0].vertices.rowwise().mean() - kSmallCentre).norm(), 1e-12);
  EXPECT_LT((shells[1].vertices.rowwise().mean() - kBigCentre).norm(), 1e-12);
}

TEST(MultiShellCollision, ShellsThatTouchAtAVertexOrAnEdgeStayApart) {
  // Convex parts of one merged file may share a vertex (the current mirror's 002_master_chef_can
  // parts 2 and 3 do) or an edge: only manifold edges join triangles into a shell.
  ScopedTempDir tmp;
  const Eigen::Vector3d at_corner = kBigCentre + 2.0 * kBigHalf;
  const Eigen::Vector3d at_edge = kBigCentre + Eigen::Vector3d(2.0 * kBigHalf.x(), 0.0, 0.0) +
                                  Eigen::Vector3d(0.0, 2.0 * kBigHalf.y(), 0.0);
  for (const Eigen::Vector3d& centre : {at_corner, at_edge}) {
    WriteBinaryStl(tmp.path() / "touching.stl",
                   {BoxShell(kBigCentre, kBigHalf), BoxShell(centre, kBigHalf)});
    const std::vector<HullMesh> shells = LoadClosedShells(tmp.path() / "touching.stl");
    ASSERT_EQ(shells.size(), 2u);
    for (const HullMesh& s : shells) {
      EXPECT_EQ(s.vertices.cols(), 8);
      EXPECT_EQ(CountUnpairedEdges(s), 0);
    }
  }
  // Loaded as an object: two cubes' volume, not the hull of both.
  const std::string id = "905_touching_cubes";
  WriteMirror(tmp.path() / "mirror", id,
              {BoxShell(kBigCentre, kBigHalf), BoxShell(at_corner, kBigHalf)}, "-");
  const ObjectLoadReport report =
      ObjectLibrary(tmp.path() / "mirror", AssetsDir()).LoadWithReport(id);
  EXPECT_EQ(report.model.parts.size(), 2u);
  const double volume = 2.0 * BoxMassProperties(kBigHalf).volume_m3;
  EXPECT_NEAR(report.mesh_volume_m3, volume, kRelTol * volume);
}

TEST(MultiShellCollision, AnOpenOrInsideOutShellIsAnErrorNamingTheFileAndShell) {
  ScopedTempDir tmp;
  const std::string id = "903_bad_shells";
  const Shell big = BoxShell(kBigCentre, kBigHalf), small = BoxShell(kSmallCentre, kSmallHalf);
  WriteMirror(tmp.path(), id, {big, Holed(small)}, "-");
  const ObjectLibrary library(tmp.path(), AssetsDir());
  const std::string file = (tmp.path() / id / "collision.stl").string();
  GRASP_EXPECT_THROW_MESSAGE(library.Load(id), InputError,
                             file + ": shell 2 of 2 (11 triangles): not a closed");
  WriteMirror(tmp.path(), id, {Flipped(big), small}, "-");
  GRASP_EXPECT_THROW_MESSAGE(library.Load(id), InputError,
                             file +
                                 ": shell 1 of 2 (12 triangles): collision part is not a "
                                 "closed outward-oriented mesh");
}

}  // namespace multi_shell_test
}  // namespace grasp::sim
