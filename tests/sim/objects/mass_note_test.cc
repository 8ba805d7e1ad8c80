// The note of a corrected manifest mass (issue 31): sent by the library itself, once per object,
// so that every command that loads objects prints it. The mirror here is written by the test.

#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "grasp_sim/objects/object_library.h"
#include "test_utilities/decomposition_meshes.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace mass_note_test {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;
using grasp::testing::SourceDir;
using grasp::testing::WriteTextFile;

// A mirror of two 5 cm cubes (125 cm^3, default material plastic: 40-2000 kg/m^3, 400 kg/m^3):
// 905_light_cube's published 1 g (8 kg/m^3) is corrected to 50 g, 906_fair_cube's 60 g is kept.
void WriteCubeMirror(const fs::path& dir) {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
  grasp::testing::VoxelMesh(
      Eigen::Vector3i(1, 1, 1), [](int, int, int) { return true; }, 0.05, &vertices, &triangles);
  std::string manifest =
      "id\tmass_kg\tbbox_x_m\tbbox_y_m\tbbox_z_m\ttriangles\tvisual_file\tcollision_file\t"
      "source_repo\tsource_commit\n";
  for (const auto& [id, mass] : {std::pair<std::string, std::string>{"905_light_cube", "0.001"},
                                 {"906_fair_cube", "0.06"}}) {
    WriteTextFile(dir / id / "cube.obj", grasp::testing::ObjText(vertices, triangles));
    manifest += id;
    manifest += '\t';
    manifest += mass;
    manifest += "\t0.05\t0.05\t0.05\t12\t";
    manifest += id;
    manifest += "/cube.obj\t";
    manifest += id;
    manifest += "/cube.obj\trepo\tabc\n";
  }
  WriteTextFile(dir / "manifest.tsv", manifest);
}

fs::path AssetsDir() { return SourceDir() / "assets" / "objects"; }

TEST(MassCorrectionNote, IsSentOncePerObjectHoweverOftenAndFromWhereverItIsLoaded) {
  ScopedTempDir tmp;
  WriteCubeMirror(tmp.path());
  ObjectLibrary library(tmp.path(), AssetsDir());
  std::mutex mutex;
  std::vector<std::string> lines;
  library.SetNoteSink([&](const std::string& line) {
    const std::lock_guard<std::mutex> lock(mutex);
    lines.push_back(line);
  });
  const ObjectLoadReport report = library.LoadWithReport("905_light_cube");
  EXPECT_EQ(report.mass_source, "manifest corrected");
  EXPECT_NEAR(report.model.mass_kg, 0.05, 1e-6);  // the OBJ's float vertices
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0],
            "object '905_light_cube': manifest mass 1 g over the collision parts' 125 cm^3 is "
            "8 kg/m^3, outside the plausible 40-2000 kg/m^3 of material 'plastic': its mass is "
            "50 g (volume x 400 kg/m^3) instead (docs/objects.md, the mass rule)");
  EXPECT_EQ(lines[0], MassCorrectionNote("905_light_cube", *report.mass_check));
  // Again, from several threads (as a batch's workers do), and through a copy of the library.
  std::vector<std::thread> workers;
  for (int i = 0; i < 4; ++i) workers.emplace_back([&] { library.Load("905_light_cube"); });
  for (std::thread& w : workers) w.join();
  const ObjectLibrary copy = library;
  copy.Load("905_light_cube");
  EXPECT_EQ(lines.size(), 1u);
  // A kept mass says nothing.
  EXPECT_EQ(library.LoadWithReport("906_fair_cube").mass_source, "manifest");
  EXPECT_EQ(lines.size(), 1u);
}

TEST(MassCorrectionNote, GoesToStderrByDefault) {
  ScopedTempDir tmp;
  WriteCubeMirror(tmp.path());
  const ObjectLibrary library(tmp.path(), AssetsDir());
  ::testing::internal::CaptureStderr();
  library.Load("905_light_cube");
  library.Load("905_light_cube");
  library.Load("906_fair_cube");
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err,
            "grasp: note: object '905_light_cube': manifest mass 1 g over the collision "
            "parts' 125 cm^3 is 8 kg/m^3, outside the plausible 40-2000 kg/m^3 of material "
            "'plastic': its mass is 50 g (volume x 400 kg/m^3) instead (docs/objects.md, "
            "the mass rule)\n");
  // A new library (a new command) notes it again.
  ::testing::internal::CaptureStderr();
  ObjectLibrary(tmp.path(), AssetsDir()).Load("905_light_cube");
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("'905_light_cube'"), std::string::npos);
}

}  // namespace mass_note_test
}  // namespace grasp::sim
