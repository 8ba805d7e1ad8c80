// Hand URDFs as users have them (issue 20): mesh collision geometry behind package:// URIs,
// spheres and cylinders. The project's hand is rewritten for the test with every collision box
// replaced by an STL mesh of the same box inside a package `testhand`, found on a package path.
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/hand/hand.h"
#include "grasp_sim/hand/palm_face_frame.h"
#include "grasp_sim/hand/urdf_hand_loader.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "grasp_sim/scene/grasp_executor.h"
#include "grasp_sim/scene/sim_config.h"
#include "test_utilities/hand_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;
using grasp::testing::HandYaml;

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// An ASCII STL of the box with these full sizes, centred at the origin (12 outward triangles).
void WriteBoxStl(const fs::path& file, double sx, double sy, double sz) {
  const Eigen::Vector3d h(sx / 2, sy / 2, sz / 2);
  std::ofstream out(file);
  out.precision(17);
  out << "solid box\n";
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Eigen::Vector3d c[4];
      const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        c[k][axis] = sign * h[axis];
        c[k][u] = su[k] * h[u];
        c[k][v] = sign * sv[k] * h[v];
      }
      for (const auto& tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        out << "facet normal 0 0 0\nouter loop\n";
        for (const int k : tri)
          out << "vertex " << c[k].x() << " " << c[k].y() << " " << c[k].z() << "\n";
        out << "endloop\nendfacet\n";
      }
    }
  }
  out << "endsolid box\n";
}

// <root>/hand.yaml and <root>/mesh_hand.urdf: the project's hand with each collision box an STL
// mesh <packages>/testhand/meshes/box_<i>.stl named by a package:// URI. Returns the YAML.
fs::path WriteMeshHand(const fs::path& root, const fs::path& packages) {
  fs::create_directories(packages / "testhand" / "meshes");
  const std::string urdf = ReadText(HandYaml().parent_path() / "two_finger_adaptive.urdf");
  const std::regex box(R"re(<box size="([^ ]+) ([^ ]+) ([^"]+)"\s*/>)re");
  std::string out;
  int i = 0;
  auto begin = std::sregex_iterator(urdf.begin(), urdf.end(), box);
  std::size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it, ++i) {
    const std::smatch& m = *it;
    const std::string name = "box_" + std::to_string(i) + ".stl";
    WriteBoxStl(packages / "testhand" / "meshes" / name, std::stod(m[1]), std::stod(m[2]),
                std::stod(m[3]));
    out += urdf.substr(last, static_cast<std::size_t>(m.position(0)) - last);
    out += "<mesh filename=\"package://testhand/meshes/" + name + "\"/>";
    last = static_cast<std::size_t>(m.position(0) + m.length(0));
  }
  out += urdf.substr(last);
  EXPECT_GE(i, 5) << "the project's hand has a box per link";
  std::ofstream(root / "mesh_hand.urdf") << out;
  std::string yaml = ReadText(HandYaml());
  yaml = std::regex_replace(yaml, std::regex("urdf: two_finger_adaptive.urdf"),
                            "urdf: mesh_hand.urdf");
  std::ofstream(root / "hand.yaml") << yaml;
  return root / "hand.yaml";
}

struct MeshHandFiles {
  MeshHandFiles() : root(fs::path(::testing::TempDir()) / "mesh_hand_test") {
    fs::remove_all(root);
    fs::create_directories(root);
    yaml = WriteMeshHand(root, root / "packages");
  }
  fs::path root, yaml;
};

TEST(MeshHand, PackageMeshesLoadAsTheBoxesTheyCopy) {
  const MeshHandFiles files;
  const HandDescription boxes = LoadHandDescription(HandYaml());
  const HandDescription meshes = LoadHandDescription(files.yaml, {files.root / "packages"});
  ASSERT_EQ(meshes.links.size(), boxes.links.size());
  constexpr double kStlDecimals = 1e-8;  // assimp reads the STL vertices as floats
  for (std::size_t l = 0; l < meshes.links.size(); ++l) {
    const HandLink& link = meshes.links[l];
    EXPECT_TRUE(link.boxes.empty()) << link.name;
    ASSERT_FALSE(link.parts.empty()) << link.name;
    EXPECT_EQ(link.parts[0].kind, ConvexPart::Kind::kHull);
    // The decomposition of a box is the box: the same bounds in the link frame.
    const Eigen::Matrix3Xd a = link.CollisionPoints_L(), b = boxes.links[l].CollisionPoints_L();
    GRASP_EXPECT_MATRIX_NEAR(a.rowwise().maxCoeff(), b.rowwise().maxCoeff(), kStlDecimals);
    GRASP_EXPECT_MATRIX_NEAR(a.rowwise().minCoeff(), b.rowwise().minCoeff(), kStlDecimals);
  }
  // The planner's model of the hand is measured from either description alike.
  const HandGeometry g_mesh = PalmFaceFrame(meshes).planner_geometry();
  const HandGeometry g_box = PalmFaceFrame(boxes).planner_geometry();
  EXPECT_NEAR(g_mesh.finger_reach_m, g_box.finger_reach_m, kStlDecimals);
  EXPECT_NEAR(g_mesh.finger_width_m, g_box.finger_width_m, kStlDecimals);
  EXPECT_NEAR(g_mesh.finger_thickness_m, g_box.finger_thickness_m, kStlDecimals);
  EXPECT_NEAR(g_mesh.palm_width_m, g_box.palm_width_m, kStlDecimals);
  EXPECT_NEAR(g_mesh.palm_depth_m, g_box.palm_depth_m, kStlDecimals);
  EXPECT_NEAR(g_mesh.palm_half_length_m, g_box.palm_half_length_m, kStlDecimals);
}

TEST(MeshHand, PackagePathFromTheEnvironmentAndUnresolvableUris) {
  const MeshHandFiles files;
  ::setenv("GRASP_PACKAGE_PATH", (":" + (files.root / "packages").string()).c_str(), 1);
  EXPECT_NO_THROW(LoadHandDescription(files.yaml));
  ::setenv("GRASP_PACKAGE_PATH", files.root.string().c_str(), 1);  // no testhand under it
  GRASP_EXPECT_THROW_MESSAGE(LoadHandDescription(files.yaml), InputError,
                             "mesh 'package://testhand/meshes/box_0.stl': package 'testhand' not "
                             "found on the package path (" +
                                 files.root.string());
  ::unsetenv("GRASP_PACKAGE_PATH");
  GRASP_EXPECT_THROW_MESSAGE(LoadHandDescription(files.yaml), InputError,
                             "package path (empty; give --package-path or GRASP_PACKAGE_PATH)");
  // The root may also be the package folder itself.
  EXPECT_NO_THROW(LoadHandDescription(files.yaml, {files.root / "packages" / "testhand"}));
  GRASP_EXPECT_THROW_MESSAGE(ResolveMeshFilename("package://testhand", files.root, {}), InputError,
                             "expected package://NAME/PATH");
  GRASP_EXPECT_THROW_MESSAGE(ResolveMeshFilename("meshes/none.stl", files.root, {}), InputError,
                             "no such file");
}

TEST(MeshHand, SpheresAndCylindersAreKeptAsPrimitives) {
  const std::string urdf = R"(<robot name="prims">
  <link name="palm"><inertial><mass value="0.5"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <collision><origin xyz="0 0 0.01"/><geometry><cylinder radius="0.03" length="0.02"/></geometry></collision></link>
  <link name="tip"><inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="j" type="revolute"><parent link="palm"/><child link="tip"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
  const HandDescription hand = ParseHandUrdf(urdf, "prims.urdf");
  ASSERT_EQ(hand.links.size(), 2u);
  ASSERT_EQ(hand.links[0].parts.size(), 1u);
  EXPECT_EQ(hand.links[0].parts[0].kind, ConvexPart::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(hand.links[0].parts[0].half_height_m, 0.01);
  EXPECT_DOUBLE_EQ(hand.links[0].CollisionPoints_L().row(2).maxCoeff(), 0.02);
  ASSERT_EQ(hand.links[1].parts.size(), 1u);
  EXPECT_EQ(hand.links[1].parts[0].kind, ConvexPart::Kind::kSphere);
  // A mesh without a loader (ParseHandUrdf alone) is a clear error, not a crash.
  const std::string with_mesh = std::regex_replace(urdf, std::regex(R"(<sphere radius="0.01"/>)"),
                                                   R"(<mesh filename="package://p/tip.stl"/>)");
  GRASP_EXPECT_THROW_MESSAGE(ParseHandUrdf(with_mesh, "mesh.urdf"), InputError,
                             "mesh.urdf: link 'tip': mesh 'package://p/tip.stl'");
}

TEST(MeshHand, GraspsAndLiftsABox) {
  const MeshHandFiles files;
  const GraspTrialResult out =
      grasp::testing::GraspAndLiftABox(LoadHandDescription(files.yaml, {files.root / "packages"}));
  EXPECT_EQ(ToString(out.status()), "stable");
  // Both fingers hold it. Bullet keeps a box's collision margin inside the box but puts a hull's
  // outside its points, so these phalanges are 1 mm thicker all round and the proximal ones touch
  // the box too (4 links; the box hand: the 2 distal ones).
  EXPECT_GE(out.closing.contact_links_at_reading.size(), 2u);
}

}  // namespace
}  // namespace grasp::sim
