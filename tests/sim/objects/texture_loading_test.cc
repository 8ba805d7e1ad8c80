// Textures are checked when an object is loaded (issue 31): a JPEG texture loads, a damaged or
// unsupported one is an InputError naming the mesh and the texture then, not at the first
// snapshot. Every file here is written by the test.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/objects/mesh_loading.h"
#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/render/texture_io.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace texture_loading_test {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;
using grasp::testing::SourceDir;
using grasp::testing::WriteTextFile;

// A 4 cm cube as OBJ with per-vertex uv, its material's diffuse map `texture`.
void WriteTexturedCube(const fs::path& dir, const std::string& texture) {
  std::string obj = "mtllib cube.mtl\nusemtl skin\n";
  // Appended piecewise: chained std::string + trips GCC 12's -Wrestrict false positive.
  for (int i = 0; i < 8; ++i) {
    obj += "v ";
    obj += (i & 1) ? "0.02 " : "-0.02 ";
    obj += (i & 2) ? "0.02 " : "-0.02 ";
    obj += (i & 4) ? "0.02\n" : "-0.02\n";
  }
  for (int i = 0; i < 8; ++i) {
    obj += "vt ";
    obj += (i & 1) ? "1 " : "0 ";
    obj += (i & 2) ? "1\n" : "0\n";
  }
  // Two outward triangles per face (1-based, vertex/uv).
  const int faces[12][3] = {{1, 3, 4}, {1, 4, 2}, {5, 6, 8}, {5, 8, 7}, {1, 2, 6}, {1, 6, 5},
                            {3, 8, 4}, {3, 7, 8}, {1, 5, 7}, {1, 7, 3}, {2, 4, 8}, {2, 8, 6}};
  for (const auto& f : faces) {
    obj += "f";
    for (int k = 0; k < 3; ++k) {
      obj += ' ';
      obj += std::to_string(f[k]);
      obj += '/';
      obj += std::to_string(f[k]);
    }
    obj += "\n";
  }
  WriteTextFile(dir / "cube.obj", obj);
  WriteTextFile(dir / "cube.mtl", "newmtl skin\nKd 1 1 1\nmap_Kd " + texture + "\n");
}

// A one-object mirror in `dir` whose object is the textured cube (visual and collision mesh).
void WriteCubeMirror(const fs::path& dir, const std::string& texture) {
  WriteTexturedCube(dir / "904_cube", texture);
  WriteTextFile(dir / "manifest.tsv",
                "id\tmass_kg\tbbox_x_m\tbbox_y_m\tbbox_z_m\ttriangles\tvisual_file\t"
                "collision_file\tsource_repo\tsource_commit\n"
                "904_cube\t0.02\t0.04\t0.04\t0.04\t12\t904_cube/cube.obj\t904_cube/cube.obj\t"
                "repo\tabc\n");
}

TEST(TextureAtLoad, AJpegTextureLoads) {
  ScopedTempDir tmp;
  WriteCubeMirror(tmp.path(), "skin.jpg");
  WriteJpeg(tmp.path() / "904_cube" / "skin.jpg", RgbImage(8, 8, {0.9, 0.45, 0.1}));
  const TriangleMesh mesh = LoadVisualMesh(tmp.path() / "904_cube" / "cube.obj");
  EXPECT_EQ(fs::path(mesh.texture_file), fs::absolute(tmp.path() / "904_cube" / "skin.jpg"));
  EXPECT_EQ(mesh.uv.cols(), mesh.vertices_O.cols());
  const ObjectLibrary library(tmp.path(), SourceDir() / "assets" / "objects");
  EXPECT_EQ(library.Load("904_cube").visual.texture_file, mesh.texture_file);
}

TEST(TextureAtLoad, ACorruptJpegFailsTheLoadNamingTheMeshAndTexture) {
  ScopedTempDir tmp;
  fs::create_directories(tmp.path() / "904_cube");
  std::ofstream(tmp.path() / "904_cube" / "skin.jpg", std::ios::binary)
      << "\xff\xd8\xff\xe0 damaged in transit";
  WriteCubeMirror(tmp.path(), "skin.jpg");
  const std::string obj = (tmp.path() / "904_cube" / "cube.obj").string();
  GRASP_EXPECT_THROW_MESSAGE(
      LoadVisualMesh(obj), InputError,
      obj + ": texture 'skin.jpg': " + (tmp.path() / "904_cube" / "skin.jpg").string() +
          ": not a readable JPEG");
  const ObjectLibrary library(tmp.path(), SourceDir() / "assets" / "objects");
  GRASP_EXPECT_THROW_MESSAGE(library.Load("904_cube"), InputError, "skin.jpg: not a readable JPEG");
}

TEST(TextureAtLoad, AnUnsupportedFormatFailsTheLoad) {
  ScopedTempDir tmp;
  fs::create_directories(tmp.path() / "904_cube");
  std::ofstream(tmp.path() / "904_cube" / "skin.tga", std::ios::binary)
      << std::string("\0\0\2\0\0\0 targa", 12);
  WriteCubeMirror(tmp.path(), "skin.tga");
  GRASP_EXPECT_THROW_MESSAGE(LoadVisualMesh(tmp.path() / "904_cube" / "cube.obj"), InputError,
                             "texture 'skin.tga': ");
  GRASP_EXPECT_THROW_MESSAGE(LoadVisualMesh(tmp.path() / "904_cube" / "cube.obj"), InputError,
                             "skin.tga: texture format not supported (8-byte signature");
}

}  // namespace texture_loading_test
}  // namespace grasp::sim
