// What exporters and ROS packages write into a hand URDF (issue 31), on small synthetic hands:
// full and rotated inertias, fixed joints, prismatic joints, a <mimic> follower with multiplier -1
// outside its own <limit>, COLLADA units, a mesh in millimetres without its scale, a missing file
// in a found package, and the linkage's bound. The public grippers of tests/data/grippers load
// and grasp a box.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/hand/hand.h"
#include "grasp_sim/hand/urdf_hand_loader.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "grasp_sim/scene/grasp_executor.h"
#include "grasp_sim/scene/sim_config.h"
#include "test_utilities/hand_scene.h"
#include "test_utilities/test_utilities.h"
#include "world/bullet_conversions.h"

namespace grasp::sim {
namespace urdf_features_test {

namespace fs = std::filesystem;

// A URDF <inertial> with the given origin and tensor entries.
std::string Inertial(double mass, const std::string& xyz, const std::string& rpy,
                     const std::string& tensor) {
  return "<inertial><mass value='" + std::to_string(mass) + "'/><origin xyz='" + xyz + "' rpy='" +
         rpy + "'/><inertia " + tensor + "/></inertial>";
}

// A parallel-jaw hand: a palm box and two finger boxes on prismatic joints along x_H. Finger 1
// follows finger 0 with multiplier -1 and, as ROS packages write it, a <limit> of its own that
// excludes where its leader puts it. The fingers' inertias are full tensors, one with a rotated
// origin. `effort` is both joints' <limit> effort.
std::string ParallelJawUrdf(double effort = 100.0) {
  const std::string e = std::to_string(effort);
  const std::string full = "ixx='2e-5' ixy='3e-6' ixz='-1e-6' iyy='1.5e-5' iyz='2e-6' izz='6e-6'";
  return "<robot name='jaw'>"
         "<link name='palm'>" +
         Inertial(0.5, "0 0 0.015", "0 0 0",
                  "ixx='1e-3' ixy='0' ixz='0' iyy='1e-3' iyz='0' izz='1e-3'") +
         "<collision><origin xyz='0 0 0.015'/><geometry><box size='0.12 0.04 0.03'/></geometry>"
         "</collision></link>"
         "<link name='finger_0'>" +
         Inertial(0.05, "0 0 0.03", "0 0 0", full) +
         "<collision><origin xyz='0 0 0.03'/><geometry><box size='0.01 0.02 0.06'/></geometry>"
         "</collision></link>"
         "<link name='finger_1'>" +
         Inertial(0.05, "0 0 0.03", "0.3 -0.2 0.5", full) +
         "<collision><origin xyz='0 0 0.03'/><geometry><box size='0.01 0.02 0.06'/></geometry>"
         "</collision></link>"
         "<joint name='j0' type='prismatic'><parent link='palm'/><child link='finger_0'/>"
         "<origin xyz='0.05 0 0.03'/><axis xyz='-1 0 0'/>"
         "<limit lower='0' upper='0.04' effort='" +
         e +
         "' velocity='0.1'/></joint>"
         "<joint name='j1' type='prismatic'><parent link='palm'/><child link='finger_1'/>"
         "<origin xyz='-0.05 0 0.03'/><axis xyz='-1 0 0'/>"
         "<limit lower='0' upper='0.04' effort='" +
         e +
         "' velocity='0.1'/><mimic joint='j0' multiplier='-1'/></joint>"
         "</robot>";
}

// Its hand YAML: the actuator on j0 in metres, soft fingers and a pad on each finger's inner face.
std::string ParallelJawYaml() {
  return R"(urdf: jaw.urdf
actuator:
  joint: j0
  closing_speed_m_s: 0.05
  opening_speed_m_s: 0.1
  force_limit_n: 20.0
  stall_speed_m_s: 0.002
  stall_time_s: 0.08
  position_gain: 0.3
  open_position_m: 0.0
  closed_position_m: 0.04
skin:
  contact_stiffness_n_m: 10000.0
  contact_damping_n_s_m: 40.0
  patch_semi_axes_m: [0.005, 0.005]
pads:
  - name: pad_0
    link: finger_0
    rows: 3
    cols: 5
    layer_thickness_m: 0.0
    skin_depth_m: 0.006
    origin_xyz: [-0.005, 0.0, 0.04]
    origin_rpy: [0.0, -1.5707963267948966, 0.0]
  - name: pad_1
    link: finger_1
    rows: 3
    cols: 5
    layer_thickness_m: 0.0
    skin_depth_m: 0.006
    origin_xyz: [0.005, 0.0, 0.04]
    origin_rpy: [0.0, -1.5707963267948966, 3.141592653589793]
)";
}

// A fresh folder under the test temp dir.
fs::path TempFolder(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("urdf_features_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Writes the parallel-jaw hand into `dir` and returns its YAML.
fs::path WriteParallelJaw(const fs::path& dir, double effort = 100.0) {
  std::ofstream(dir / "jaw.urdf") << ParallelJawUrdf(effort);
  std::ofstream(dir / "hand.yaml") << ParallelJawYaml();
  return dir / "hand.yaml";
}

Eigen::Matrix3d Tensor(const HandLink& link) {
  return link.R_LI * link.inertia_diag.asDiagonal() * link.R_LI.transpose();
}

TEST(UrdfFeatures, FullAndRotatedInertiasAreDiagonalisedIntoPrincipalAxes) {
  const HandDescription hand = ParseHandUrdf(ParallelJawUrdf(), "jaw.urdf");
  Eigen::Matrix3d I;
  I << 2e-5, 3e-6, -1e-6, 3e-6, 1.5e-5, 2e-6, -1e-6, 2e-6, 6e-6;
  // finger_0: the tensor as written, in principal axes (a rotation, right-handed).
  const HandLink& f0 = hand.links[1];
  GRASP_EXPECT_MATRIX_NEAR(Tensor(f0), I, 1e-15);
  EXPECT_NEAR(f0.R_LI.determinant(), 1.0, 1e-12);
  EXPECT_TRUE((f0.R_LI.transpose() * f0.R_LI).isIdentity(1e-12));
  // finger_1: the same tensor in an inertial frame turned by rpy (0.3, -0.2, 0.5).
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  GRASP_EXPECT_MATRIX_NEAR(Tensor(hand.links[2]), Eigen::Matrix3d(R * I * R.transpose()), 1e-15);
  // A diagonal tensor stays exactly as written, in the link's axes.
  EXPECT_EQ(hand.links[0].R_LI, Eigen::Matrix3d::Identity());
  EXPECT_EQ(hand.links[0].inertia_diag, Eigen::Vector3d(1e-3, 1e-3, 1e-3));
  // A tensor that is not positive definite is refused naming the link.
  const std::string bad =
      std::regex_replace(ParallelJawUrdf(), std::regex("izz='6e-6'"), "izz='-6e-6'");
  GRASP_EXPECT_THROW_MESSAGE(ParseHandUrdf(bad, "bad.urdf"), InputError,
                             "bad.urdf: link 'finger_0': the inertia tensor must be positive "
                             "definite");
}

TEST(UrdfFeatures, BulletLinkFramesAreThePrincipalFramesOfTheUrdfLinks) {
  const fs::path dir = TempFolder("frames");
  const HandDescription description = LoadHandDescription(WriteParallelJaw(dir));
  World world(LoadSimConfig(grasp::testing::SimYaml()).physics);
  const Eigen::Isometry3d X_WH = grasp::testing::TopDownPose({0.1, -0.2, 0.3});
  const Hand hand(world, description, X_WH, 0.015);
  const Eigen::VectorXd q = hand.joint_positions();
  EXPECT_NEAR(q[0], 0.015, 1e-12);
  EXPECT_NEAR(q[1], -0.015, 1e-12);  // the follower, outside its own <limit> [0, 0.04]
  const std::vector<Eigen::Isometry3d> X_HL = description.LinkPosesInHand(q);
  for (std::size_t l = 0; l < description.links.size(); ++l) {
    const Eigen::Isometry3d X_WL =
        ToEigen(hand.collider(static_cast<int>(l))->getWorldTransform()) *
        description.links[l].X_LCm().inverse();
    GRASP_EXPECT_MATRIX_NEAR(X_WL.matrix(), (X_WH * X_HL[l]).matrix(), 1e-9);
  }
  GRASP_EXPECT_MATRIX_NEAR(hand.X_WH().matrix(), X_WH.matrix(), 1e-12);
}

TEST(UrdfFeatures, FixedJointsMergeTheirLinksIntoTheParent) {
  const std::string unit = "ixx='1e-5' ixy='0' ixz='0' iyy='1e-5' iyz='0' izz='1e-5'";
  const std::string urdf =
      "<robot name='merge'><link name='world'/>"
      "<joint name='mount' type='fixed'><parent link='world'/><child link='palm'/></joint>"
      "<link name='palm'>" +
      Inertial(0.5, "0 0 0", "0 0 0", "ixx='1e-3' ixy='0' ixz='0' iyy='1e-3' iyz='0' izz='1e-3'") +
      "<collision><geometry><box size='0.1 0.04 0.02'/></geometry></collision></link>"
      "<link name='finger'>" +
      Inertial(0.1, "0 0 0", "0 0 0", unit) +
      "<collision><geometry><box size='0.01 0.02 0.04'/></geometry></collision></link>"
      "<joint name='j' type='revolute'><parent link='palm'/><child link='finger'/>"
      "<origin xyz='0.04 0 0.01'/><axis xyz='0 1 0'/>"
      "<limit lower='0' upper='1' effort='5' velocity='1'/></joint>"
      "<link name='tip'>" +
      Inertial(0.1, "0 0 0", "0 0 0", unit) +
      "<collision><geometry><box size='0.01 0.02 0.02'/></geometry></collision></link>"
      "<joint name='tip_weld' type='fixed'><parent link='finger'/><child link='tip'/>"
      "<origin xyz='0 0 0.04' rpy='0 0 1.5707963267948966'/><mimic joint='j'/></joint>"
      "<link name='tip_centre'/>"
      "<joint name='tip_frame' type='fixed'><parent link='tip'/><child link='tip_centre'/>"
      "<origin xyz='0 0 0.01'/></joint>"
      "</robot>";
  const HandDescription hand = ParseHandUrdf(urdf, "merge.urdf");
  ASSERT_EQ(hand.links.size(), 2u);  // world+palm, finger+tip+tip_centre
  ASSERT_EQ(hand.joints.size(), 1u);
  EXPECT_EQ(hand.links[0].name, "world");
  EXPECT_DOUBLE_EQ(hand.links[0].mass_kg, 0.5);
  const HandLink& finger = hand.links[1];
  EXPECT_DOUBLE_EQ(finger.mass_kg, 0.2);
  GRASP_EXPECT_MATRIX_NEAR(finger.p_LLcm, Eigen::Vector3d(0, 0, 0.02), 1e-15);
  // Parallel axes: each 0.1 kg body 0.02 m from the common centre along z adds 0.1 x 0.02^2 about
  // x and y.
  Eigen::Matrix3d I = Eigen::Vector3d(2e-5 + 8e-5, 2e-5 + 8e-5, 2e-5).asDiagonal();
  GRASP_EXPECT_MATRIX_NEAR(Tensor(finger), I, 1e-15);
  ASSERT_EQ(finger.boxes.size(), 2u);
  GRASP_EXPECT_MATRIX_NEAR(finger.boxes[1].X_LG.translation(), Eigen::Vector3d(0, 0, 0.04), 1e-15);
  // The merged links' frames stay reachable, for pads: tip_centre is 1 cm above tip, turned.
  const LinkFrame tip = hand.FindLinkFrame("tip_centre");
  EXPECT_EQ(tip.link, 1);
  GRASP_EXPECT_MATRIX_NEAR(tip.X_LF.translation(), Eigen::Vector3d(0, 0, 0.05), 1e-15);
  GRASP_EXPECT_MATRIX_NEAR(tip.X_LF.linear().col(0), Eigen::Vector3d(0, 1, 0), 1e-15);
  EXPECT_EQ(hand.FindLinkFrame("palm").link, 0);
  EXPECT_EQ(hand.FindLinkFrame("nope").link, -1);
  EXPECT_EQ(hand.notes.size(), 3u);  // one per merged link
  // A moving link needs a mass, from itself or a link fixed to it.
  const std::string massless = std::regex_replace(
      urdf, std::regex("<link name='finger'><inertial>.*?</inertial>"), "<link name='finger'>");
  const std::string no_mass = std::regex_replace(
      massless, std::regex("<link name='tip'><inertial>.*?</inertial>"), "<link name='tip'>");
  EXPECT_NO_THROW(ParseHandUrdf(massless, "massless.urdf"));
  GRASP_EXPECT_THROW_MESSAGE(ParseHandUrdf(no_mass, "no_mass.urdf"), InputError,
                             "no_mass.urdf: link 'finger': no <inertial>");
}

TEST(UrdfFeatures, ANegativeMimicFollowsItsLeaderOutsideItsOwnLimit) {
  const HandDescription hand = ParseHandUrdf(ParallelJawUrdf(), "jaw.urdf");
  ASSERT_EQ(hand.joints.size(), 2u);
  EXPECT_TRUE(hand.joints[0].prismatic());
  EXPECT_TRUE(hand.joints[0].limit_enforced);
  EXPECT_FALSE(hand.joints[1].limit_enforced);
  ASSERT_EQ(hand.notes.size(), 1u);
  EXPECT_NE(hand.notes[0].find("joint 'j1' follows 'j0' (<mimic>, multiplier -1"),
            std::string::npos)
      << hand.notes[0];
  // A follower whose limit holds its leader's range keeps the limit.
  const std::string inside = std::regex_replace(
      ParallelJawUrdf(), std::regex("<mimic joint='j0' multiplier='-1'/>"), "<mimic joint='j0'/>");
  const std::string inside_axis =
      std::regex_replace(inside, std::regex("<origin xyz='-0.05 0 0.03'/><axis xyz='-1 0 0'/>"),
                         "<origin xyz='-0.05 0 0.03'/><axis xyz='1 0 0'/>");
  const HandDescription kept = ParseHandUrdf(inside_axis, "kept.urdf");
  EXPECT_TRUE(kept.joints[1].limit_enforced);
  EXPECT_TRUE(kept.notes.empty());
}

TEST(UrdfFeatures, AParallelJawWithPrismaticFingersGraspsAndLiftsABox) {
  const fs::path dir = TempFolder("jaw");
  const HandDescription description = LoadHandDescription(WriteParallelJaw(dir));
  EXPECT_DOUBLE_EQ(description.actuator.max_torque_n_m(), 40.0);  // 2 x 20 N, no lever arm
  Eigen::VectorXd q;
  double opening_m = 0.0;
  const GraspTrialResult out = grasp::testing::GraspAndLiftABox(description, [&](const Hand& hand) {
    q = hand.joint_positions();
    opening_m = hand.opening_m();
  });
  EXPECT_EQ(ToString(out.status()), "stable");
  // The fingers stopped on the 50 mm box: each 20 mm in from 45 mm (and its skin's sinking).
  EXPECT_NEAR(q[0], 0.02, 0.005);
  EXPECT_NEAR(q[1], -q[0], 0.001);  // the follower, outside its own <limit>
  EXPECT_NEAR(opening_m, 0.05, 0.01);
}

TEST(UrdfFeatures, TheLinkageIsBoundedByTheForceModelNotTheUrdfEffort) {
  // The follower starts 30 mm off its leader; its gear row pulls it back. With the URDF's effort
  // as the row's bound (40 N, the least the force model allows, against 1e6 N) the two would
  // differ; bounded by the force model, they move alike, step for step.
  const SimConfig config = LoadSimConfig(grasp::testing::SimYaml());
  std::vector<Eigen::VectorXd> v;
  for (const double effort : {40.0, 1e6}) {
    const fs::path dir = TempFolder("effort_" + std::to_string(v.size()));
    const HandDescription description = LoadHandDescription(WriteParallelJaw(dir, effort));
    World world(config.physics);
    Hand hand(world, description, grasp::testing::TopDownPose({0, 0, 0.3}), 0.01);
    hand.multibody()->setJointPos(1, -0.04);  // the leader's image is -0.01
    ASSERT_EQ(world.StepN(3), SimStatus::kOk);
    v.push_back(hand.joint_velocities());
  }
  EXPECT_EQ(v[0], v[1]);
  EXPECT_GT(v[0][1], 0.01);  // the follower is pulled back toward -0.01
}

// A 20 x 30 x 40 mm box in a COLLADA file whose <unit> is the millimetre, Z_UP.
void WriteMillimetreDae(const fs::path& file) {
  std::ofstream out(file);
  out << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="box" name="box"><mesh>
      <source id="box-pos">
        <float_array id="box-pos-array" count="24">-10 -15 -20 10 -15 -20 10 15 -20 -10 15 -20 -10 -15 20 10 -15 20 10 15 20 -10 15 20</float_array>
        <technique_common><accessor source="#box-pos-array" count="8" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="box-vtx"><input semantic="POSITION" source="#box-pos"/></vertices>
      <triangles count="12"><input semantic="VERTEX" source="#box-vtx" offset="0"/>
        <p>0 2 1 0 3 2 4 5 6 4 6 7 0 1 5 0 5 4 3 7 6 3 6 2 0 4 7 0 7 3 1 2 6 1 6 5</p>
      </triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="n" name="n"><instance_geometry url="#box"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

// The parallel jaw with finger_0's collision box replaced by `mesh` (a <mesh> element).
fs::path WriteJawWithMeshFinger(const fs::path& dir, const std::string& mesh) {
  std::string urdf = ParallelJawUrdf();
  urdf = std::regex_replace(urdf, std::regex("<box size='0.01 0.02 0.06'/>"), mesh,
                            std::regex_constants::format_first_only);
  std::ofstream(dir / "jaw.urdf") << urdf;
  std::ofstream(dir / "hand.yaml") << ParallelJawYaml();
  return dir / "hand.yaml";
}

TEST(UrdfFeatures, ColladaUnitsAreHonouredAndItsAxesKept) {
  const fs::path dir = TempFolder("dae");
  fs::create_directories(dir / "pkg" / "meshes");
  WriteMillimetreDae(dir / "pkg" / "meshes" / "finger.dae");
  const HandDescription hand = LoadHandDescription(
      WriteJawWithMeshFinger(dir, "<mesh filename='package://pkg/meshes/finger.dae'/>"), {dir});
  const Eigen::Matrix3Xd p = hand.links[1].CollisionPoints_L();
  const Eigen::Vector3d size = p.rowwise().maxCoeff() - p.rowwise().minCoeff();
  // assimp applies the <unit> in float: 40 mm to within a few 1e-9 m.
  GRASP_EXPECT_MATRIX_NEAR(size, Eigen::Vector3d(0.02, 0.03, 0.04), 1e-8);
}

TEST(UrdfFeatures, AMillimetreMeshWithoutItsScaleOrAMissingFileNamesTheLinkAndTheFile) {
  const fs::path dir = TempFolder("mm");
  fs::create_directories(dir / "pkg" / "meshes");
  {
    // The finger's box in millimetres (10 x 20 x 60), as an ASCII STL of its 12 triangles.
    std::ofstream out(dir / "pkg" / "meshes" / "finger.stl");
    out << "solid f\n";
    const double x[2] = {-5, 5}, y[2] = {-10, 10}, z[2] = {0, 60};
    const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                              {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
    const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    for (const auto& f : faces) {
      out << "facet normal 0 0 0\nouter loop\n";
      for (const int v : f)
        out << "vertex " << x[corner[v][0]] << " " << y[corner[v][1]] << " " << z[corner[v][2]]
            << "\n";
      out << "endloop\nendfacet\n";
    }
    out << "endsolid f\n";
  }
  GRASP_EXPECT_THROW_MESSAGE(
      LoadHandDescription(
          WriteJawWithMeshFinger(dir, "<mesh filename='package://pkg/meshes/finger.stl'/>"), {dir}),
      InputError, "finger.stl is 60 m across (10 x 20 x 60 m after scale 1 1 1)");
  GRASP_EXPECT_THROW_MESSAGE(
      LoadHandDescription(
          WriteJawWithMeshFinger(dir, "<mesh filename='package://pkg/meshes/finger.stl'/>"), {dir}),
      InputError, "jaw.urdf: link 'finger_0': mesh 'package://pkg/meshes/finger.stl'");
  // With its scale it loads, 10 x 20 x 60 mm.
  const HandDescription scaled = LoadHandDescription(
      WriteJawWithMeshFinger(
          dir, "<mesh filename='package://pkg/meshes/finger.stl' scale='0.001 0.001 0.001'/>"),
      {dir});
  const Eigen::Matrix3Xd p = scaled.links[1].CollisionPoints_L();
  GRASP_EXPECT_MATRIX_NEAR(Eigen::Vector3d(p.rowwise().maxCoeff() - p.rowwise().minCoeff()),
                           Eigen::Vector3d(0.01, 0.02, 0.06), 1e-12);
  // A file the found package lacks.
  GRASP_EXPECT_THROW_MESSAGE(
      LoadHandDescription(
          WriteJawWithMeshFinger(dir, "<mesh filename='package://pkg/meshes/thumb.stl'/>"), {dir}),
      InputError,
      "link 'finger_0': mesh 'package://pkg/meshes/thumb.stl': package 'pkg' is found (" +
          (dir / "pkg").string() + ") but has no file 'meshes/thumb.stl'");
}

// The grippers of tests/data/grippers, exactly as published with a hand YAML beside each.
fs::path GripperData() { return grasp::testing::SourceDir() / "tests/data/grippers"; }

TEST(PublicGrippers, TheRobotiq2F85DescriptionLoadsAsPublishedAndLiftsABox) {
  const fs::path root = GripperData() / "robotiq_2f85";
  const HandDescription description = LoadHandDescription(root / "robotiq_2f85.yaml", {root});
  EXPECT_EQ(description.links.size(), 7u);  // 9 URDF links, 2 outer fingers merged
  EXPECT_EQ(description.joints.size(), 6u);
  int unclamped = 0;
  for (const HandJoint& j : description.joints) unclamped += j.limit_enforced ? 0 : 1;
  EXPECT_EQ(unclamped, 3);  // the three followers with multiplier -1
  double mimic_error_rad = 1.0;
  const GraspTrialResult out = grasp::testing::GraspAndLiftABox(
      description, [&](const Hand& hand) { mimic_error_rad = hand.MaxMimicErrorRad(); });
  EXPECT_EQ(ToString(out.status()), "stable");
  EXPECT_LT(mimic_error_rad, 0.02);  // the linkage holds together
}

TEST(PublicGrippers, TheFrankaHandLoadsWithPrismaticFingersAlongX) {
  const HandDescription hand =
      LoadHandDescription(GripperData() / "franka_hand" / "franka_hand.yaml");
  ASSERT_EQ(hand.joints.size(), 2u);
  EXPECT_TRUE(hand.joints[0].prismatic());
  EXPECT_EQ(hand.joints[1].mimic_leader, 0);  // the hand YAML's coupling
  // palm_frame turns H so that the fingers close along x_H, pad 0 at +x_H: 89 mm apart open (the
  // contact faces 0.5 mm inside the fingers' centre planes).
  const std::vector<Eigen::Isometry3d> open =
      hand.PadPosesInHand(hand.JointPositionsForActuator(hand.actuator.open_position_rad));
  EXPECT_NEAR(open[0].translation().x(), 0.0445, 1e-9);
  EXPECT_NEAR(open[1].translation().x(), -0.0445, 1e-9);
  EXPECT_NEAR(open[0].translation().y(), 0.0, 1e-9);
  GRASP_EXPECT_MATRIX_NEAR(open[0].linear().col(2), Eigen::Vector3d(-1, 0, 0), 1e-12);
  const std::vector<Eigen::Isometry3d> closed =
      hand.PadPosesInHand(hand.JointPositionsForActuator(hand.actuator.closed_position_rad));
  EXPECT_NEAR(closed[0].translation().x() - closed[1].translation().x(), -0.001, 1e-9);
}

}  // namespace urdf_features_test
}  // namespace grasp::sim
