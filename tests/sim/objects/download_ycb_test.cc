// Runs assets/download_ycb.sh against a local mirror of tarballs built here (file:// URL), then
// loads what it laid out. Needs bash, curl and tar (Debian base tools).
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "grasp/common/atomic_file.h"
#include "grasp_sim/objects/object_library.h"
#include "test_utilities/decomposition_meshes.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;
using grasp::testing::SourceDir;
using grasp::testing::WriteTextFile;

// Exit status of a shell command (stderr appended to `log`).
int RunShell(const std::string& command, const fs::path& log) {
  const int status = std::system((command + " 2>>'" + log.string() + "'").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// <mirror>/<id>_google_16k.tgz holding <id>/google_16k/textured.{obj,mtl}: a box of n voxels.
void MakeTarball(const fs::path& tmp, const std::string& id, const Eigen::Vector3i& n) {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
  grasp::testing::BoxVoxelMesh(n, 0.07, &vertices, &triangles);
  const fs::path dir = tmp / "src" / id / "google_16k";
  WriteTextFile(dir / "textured.obj",
                "mtllib textured.mtl\nusemtl m\n" + grasp::testing::ObjText(vertices, triangles));
  WriteTextFile(dir / "textured.mtl", "newmtl m\nKd 0.8 0.2 0.1\n");
  WriteTextFile(dir / "nontextured.ply", "not used\n");  // the real archives hold more files
  fs::create_directories(tmp / "mirror");
  ASSERT_EQ(RunShell("tar -czf '" + (tmp / "mirror" / (id + "_google_16k.tgz")).string() +
                         "' -C '" + (tmp / "src").string() + "' " + id,
                     tmp / "log"),
            0);
}

TEST(DownloadYcb, LaysOutAMirrorTheLibraryLoads) {
  ScopedTempDir tmp;
  MakeTarball(tmp.path(), "003_cracker_box", {1, 2, 3});  // 70 x 140 x 210 mm
  MakeTarball(tmp.path(), "999_thing", {1, 1, 1});
  const fs::path script = SourceDir() / "assets" / "download_ycb.sh";
  const std::string url = "file://" + (tmp.path() / "mirror").string();
  const fs::path out = tmp.path() / "ycb";
  const fs::path log = tmp.path() / "log";
  ASSERT_EQ(RunShell("bash '" + script.string() + "' -u '" + url + "' -o '" + out.string() +
                         "' 003_cracker_box 999_thing",
                     log),
            0)
      << ReadWholeFile(log);
  EXPECT_TRUE(fs::is_regular_file(out / "003_cracker_box" / "textured.obj"));
  EXPECT_FALSE(fs::exists(out / "003_cracker_box" / "nontextured.ply"));
  DecompositionParams params =
      DecompositionParams::Load(SourceDir() / "assets" / "configs" / "decomposition.yaml");
  params.cache_dir = tmp.path() / "cache";
  const ObjectLibrary library(out, SourceDir() / "assets" / "objects", {}, params);
  const YcbManifestEntry& box = library.manifest()->Find("003_cracker_box");
  EXPECT_EQ(box.mass_kg, 0.411);  // from stand_ins.tsv
  EXPECT_TRUE(box.collision_files.empty());
  EXPECT_EQ(box.bbox_m[2], 0.21);  // written with 4 decimals by the script (exact here)
  EXPECT_EQ(box.triangles, 2 * (2 * 2 + 2 * 3 + 2 * 6));  // 2 per exposed voxel face
  EXPECT_EQ(library.Load("003_cracker_box").mass_kg, 0.411);
  const ObjectLoadReport thing = library.LoadWithReport("999_thing");
  EXPECT_EQ(thing.mass_source, "volume x density");  // "-" in the manifest: not in the table
  // A second run finds both objects present and downloads nothing (the mirror is gone).
  fs::remove_all(tmp.path() / "mirror");
  EXPECT_EQ(RunShell("bash '" + script.string() + "' -u '" + url + "' -o '" + out.string() +
                         "' 003_cracker_box 999_thing",
                     log),
            0)
      << ReadWholeFile(log);
  // An id the mirror does not have: exit 1, naming the URL.
  EXPECT_EQ(
      RunShell("bash '" + script.string() + "' -u '" + url + "' -o '" + out.string() + "' 025_mug",
               log),
      1);
  EXPECT_NE(ReadWholeFile(log).find("cannot download " + url + "/025_mug_google_16k.tgz"),
            std::string::npos)
      << ReadWholeFile(log);
  EXPECT_EQ(RunShell("bash '" + script.string() + "' -o '" + out.string() + "' 'bad id'", log), 2);
}

}  // namespace
}  // namespace grasp::sim
