#include "grasp_sim/objects/ycb_manifest.h"

#include <cstdlib>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

using grasp::testing::ScopedTempDir;
using grasp::testing::WriteTextFile;

const char* kHeader =
    "id\tmass_kg\tbbox_x_m\tbbox_y_m\tbbox_z_m\ttriangles\tvisual_file\tcollision_file\t"
    "source_repo\tsource_commit\n";

// A one-object mirror whose mesh files exist (their content is not read by the manifest).
std::string Line(const std::string& id, const std::string& mass = "0.5") {
  return id + "\t" + mass + "\t0.1\t0.1\t0.1\t12\t" + id + "/textured.obj\t" + id + "/a.stl;" + id +
         "/b.stl\trepo\tabc\n";
}

void MakeMeshFiles(const std::filesystem::path& dir, const std::string& id) {
  for (const char* f : {"textured.obj", "a.stl", "b.stl"}) WriteTextFile(dir / id / f, "x");
}

TEST(YcbManifest, ReadsEntries) {
  ScopedTempDir tmp;
  MakeMeshFiles(tmp.path(), "001_thing");
  WriteTextFile(tmp.path() / "manifest.tsv", std::string(kHeader) + Line("001_thing"));
  const YcbManifest manifest = YcbManifest::Load(tmp.path());
  ASSERT_EQ(manifest.entries().size(), 1u);
  const YcbManifestEntry& e = manifest.Find("001_thing");
  EXPECT_EQ(e.mass_kg, 0.5);
  EXPECT_EQ(e.triangles, 12);
  EXPECT_EQ(e.collision_files.size(), 2u);
  EXPECT_EQ(e.collision_files[1], tmp.path() / "001_thing" / "b.stl");
  EXPECT_EQ(e.line, 2);
}

TEST(YcbManifest, MissingManifestNamesTheFile) {
  ScopedTempDir tmp;
  GRASP_EXPECT_THROW_MESSAGE(YcbManifest::Load(tmp.path()), InputError, "manifest.tsv");
  GRASP_EXPECT_THROW_MESSAGE(YcbManifest::Load(tmp.path() / "nowhere"), InputError,
                             "does not exist");
}

TEST(YcbManifest, MissingColumnIsNamed) {
  ScopedTempDir tmp;
  WriteTextFile(tmp.path() / "manifest.tsv", "id\tmass_kg\n001_thing\t0.5\n");
  GRASP_EXPECT_THROW_MESSAGE(YcbManifest::Load(tmp.path()), InputError, "no column 'bbox_x_m'");
}

TEST(YcbManifest, BadNumberNamesLineColumnAndId) {
  ScopedTempDir tmp;
  MakeMeshFiles(tmp.path(), "001_thing");
  MakeMeshFiles(tmp.path(), "002_other");
  WriteTextFile(tmp.path() / "manifest.tsv",
                std::string(kHeader) + Line("001_thing") + Line("002_other", "0.4kg"));
  GRASP_EXPECT_THROW_MESSAGE(YcbManifest::Load(tmp.path()), InputError,
                             "manifest.tsv:3 (id '002_other'): column 'mass_kg' value '0.4kg'");
  WriteTextFile(tmp.path() / "manifest.tsv", std::string(kHeader) + Line("001_thing", "-1"));
  GRASP_EXPECT_THROW_MESSAGE(YcbManifest::Load(tmp.path()), InputError, "must be > 0");
}

TEST(YcbManifest, MalformedLineIsNamed) {
  ScopedTempDir tmp;
  MakeMeshFiles(tmp.path(), "001_thing");
  WriteTextFile(tmp.path() / "manifest.tsv",
                std::string(kHeader) + Line("001_thing") + "002_other 0.5 0.1 0.1\n");
  GRASP_EXPECT_THROW_MESSAGE(YcbManifest::Load(tmp.path()), InputError,
                             "manifest.tsv:3: 1 tab-separated cells, the header has 10");
}

TEST(YcbManifest, MissingMeshIsNamed) {
  ScopedTempDir tmp;
  MakeMeshFiles(tmp.path(), "001_thing");
  std::filesystem::remove(tmp.path() / "001_thing" / "b.stl");
  WriteTextFile(tmp.path() / "manifest.tsv", std::string(kHeader) + Line("001_thing"));
  GRASP_EXPECT_THROW_MESSAGE(YcbManifest::Load(tmp.path()), InputError,
                             "(id '001_thing'): column 'collision_file' value '001_thing/b.stl': "
                             "mesh file not found");
}

// Found by reading the loader for the fuzzer (docs/reliability.md): a triangle count beyond int
// was cast (undefined behaviour), and a mesh name too long for the file system escaped as a
// std::filesystem_error.
TEST(YcbManifest, HugeTriangleCountIsNamed) {
  ScopedTempDir tmp;
  MakeMeshFiles(tmp.path(), "001_thing");
  std::string line = Line("001_thing");
  line.replace(line.find("\t12\t"), 4, "\t1e20\t");
  WriteTextFile(tmp.path() / "manifest.tsv", std::string(kHeader) + line);
  GRASP_EXPECT_THROW_MESSAGE(YcbManifest::Load(tmp.path()), InputError,
                             "column 'triangles' value '1e20': too large");
}

TEST(YcbManifest, TooLongMeshNameIsNamed) {
  ScopedTempDir tmp;
  MakeMeshFiles(tmp.path(), "001_thing");
  const std::string long_name(300, 'x');  // longer than a file name may be (255 on Linux)
  std::string line = Line("001_thing");
  line.replace(line.find("001_thing/textured.obj"), 22, long_name + ".obj");
  WriteTextFile(tmp.path() / "manifest.tsv", std::string(kHeader) + line);
  GRASP_EXPECT_THROW_MESSAGE(YcbManifest::Load(tmp.path()), InputError, "column 'visual_file'");
}

TEST(YcbManifest, UnknownAndRepeatedIds) {
  ScopedTempDir tmp;
  MakeMeshFiles(tmp.path(), "001_thing");
  WriteTextFile(tmp.path() / "manifest.tsv", std::string(kHeader) + Line("001_thing"));
  const YcbManifest manifest = YcbManifest::Load(tmp.path());
  GRASP_EXPECT_THROW_MESSAGE(manifest.Find("999_nothing"), InputError,
                             "unknown object id '999_nothing'");
  EXPECT_EQ(manifest.FindOrNull("999_nothing"), nullptr);
  WriteTextFile(tmp.path() / "manifest.tsv",
                std::string(kHeader) + Line("001_thing") + Line("001_thing"));
  GRASP_EXPECT_THROW_MESSAGE(YcbManifest::Load(tmp.path()), InputError, "listed twice");
}

TEST(ResolveYcbDir, FlagThenEnvironmentThenNone) {
  const char* old = std::getenv(kYcbDirEnvVar);
  const std::string saved = old != nullptr ? old : "";
  ::setenv(kYcbDirEnvVar, "from_env", 1);
  EXPECT_EQ(ResolveYcbDir(std::string("from_flag")), std::filesystem::path("from_flag"));
  EXPECT_EQ(ResolveYcbDir(std::nullopt), std::filesystem::path("from_env"));
  EXPECT_EQ(ResolveYcbDir(std::string()), std::filesystem::path("from_env"));
  ::unsetenv(kYcbDirEnvVar);
  EXPECT_EQ(ResolveYcbDir(std::nullopt), std::nullopt);
  if (old != nullptr) ::setenv(kYcbDirEnvVar, saved.c_str(), 1);
}

}  // namespace
}  // namespace grasp::sim
