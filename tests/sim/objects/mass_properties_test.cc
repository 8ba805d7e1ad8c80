#include "grasp_sim/objects/mass_properties.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "grasp_sim/render/primitive_meshes.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

// Polyhedral integrals of small meshes are exact up to rounding of a few dozen flops.
constexpr double kExactTol = 1e-12;

TEST(MeshMassProperties, UnitBoxMatchesClosedForm) {
  const TriangleMesh box = MakeBoxMesh(Eigen::Vector3d::Constant(0.5));
  const Eigen::Vector3d offset(0.3, -2.0, 1.5);  // the integrals must not depend on the origin
  const MassProperties props = MeshMassProperties(box.vertices_O.colwise() + offset, box.triangles);
  EXPECT_NEAR(props.volume_m3, 1.0, kExactTol);
  GRASP_EXPECT_MATRIX_NEAR(props.p_Mcm, offset, kExactTol);
  // Unit cube, unit density: I = m (a^2 + b^2) / 12 = 1/6 on the diagonal, 0 off it.
  GRASP_EXPECT_MATRIX_NEAR(props.I_cm_unit, (Eigen::Matrix3d::Identity() / 6.0).eval(), kExactTol);
}

TEST(HullMassProperties, TetrahedronMatchesClosedForm) {
  Eigen::Matrix3Xd points(3, 5);
  // The corner tetrahedron plus one interior point that the hull must drop.
  points << 0, 1, 0, 0, 0.1, 0, 0, 1, 0, 0.1, 0, 0, 0, 1, 0.1;
  const MassProperties props = HullMassProperties(points);
  EXPECT_NEAR(props.volume_m3, 1.0 / 6.0, kExactTol);
  GRASP_EXPECT_MATRIX_NEAR(props.p_Mcm, Eigen::Vector3d::Constant(0.25), kExactTol);
  // About the centroid: int x^2 = 1/160, int xy = -1/480, so I_xx = 2/160, I_xy = +1/480.
  Eigen::Matrix3d expected = Eigen::Matrix3d::Constant(1.0 / 480.0);
  expected.diagonal().setConstant(1.0 / 80.0);
  GRASP_EXPECT_MATRIX_NEAR(props.I_cm_unit, expected, kExactTol);
}

TEST(HullMassProperties, RejectsFlatPointSets) {
  Eigen::Matrix3Xd square(3, 4);
  square << 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0;
  EXPECT_THROW(HullMassProperties(square), std::invalid_argument);
}

TEST(MeshMassProperties, InsideOutMeshHasNegativeVolume) {
  TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(0.1, 0.2, 0.3));
  box.triangles.row(1).swap(box.triangles.row(2));
  EXPECT_NEAR(MeshMassProperties(box.vertices_O, box.triangles).volume_m3, -0.048, kExactTol);
}

TEST(MeshMassProperties, RejectsBadIndices) {
  TriangleMesh box = MakeBoxMesh(Eigen::Vector3d::Constant(1.0));
  box.triangles(0, 0) = static_cast<int>(box.vertices_O.cols());  // one past the last vertex
  EXPECT_THROW(MeshMassProperties(box.vertices_O, box.triangles), std::invalid_argument);
}

TEST(CombineMassProperties, TwoHalvesMakeTheWholeBox) {
  // Two 1 x 1 x 0.5 slabs stacked along z equal one unit cube.
  const MassProperties lower = Translated(BoxMassProperties({0.5, 0.5, 0.25}), {0, 0, -0.25});
  const MassProperties upper = Translated(BoxMassProperties({0.5, 0.5, 0.25}), {0, 0, 0.25});
  const MassProperties whole = CombineMassProperties(lower, upper);
  const MassProperties cube = BoxMassProperties(Eigen::Vector3d::Constant(0.5));
  EXPECT_NEAR(whole.volume_m3, cube.volume_m3, kExactTol);
  GRASP_EXPECT_MATRIX_NEAR(whole.p_Mcm, Eigen::Vector3d::Zero(), kExactTol);
  GRASP_EXPECT_MATRIX_NEAR(whole.I_cm_unit, cube.I_cm_unit, kExactTol);
}

TEST(PrimitiveMeshes, TessellationsApproachTheClosedForms) {
  // A 64-gon cylinder has area (64/2pi) sin(2pi/64) of the circle's: 0.16% low. A 48 x 96
  // lat-long ellipsoid is about 0.2% low in volume; 0.5% covers both with margin.
  constexpr double kTessellationTol = 0.005;
  const TriangleMesh cyl = MakeCylinderMesh(0.04, 0.06, 64);
  const MassProperties cyl_mesh = MeshMassProperties(cyl.vertices_O, cyl.triangles);
  const MassProperties cyl_exact = CylinderMassProperties(0.04, 0.06);
  EXPECT_NEAR(cyl_mesh.volume_m3 / cyl_exact.volume_m3, 1.0, kTessellationTol);
  const Eigen::Vector3d semi(0.03, 0.05, 0.08);
  const TriangleMesh ell = MakeEllipsoidMesh(semi, 48, 96);
  const MassProperties ell_mesh = MeshMassProperties(ell.vertices_O, ell.triangles);
  const MassProperties ell_exact = EllipsoidMassProperties(semi);
  EXPECT_NEAR(ell_mesh.volume_m3 / ell_exact.volume_m3, 1.0, kTessellationTol);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ell_mesh.I_cm_unit(i, i) / ell_exact.I_cm_unit(i, i), 1.0, 2 * kTessellationTol);
  }
  // The hull of the mesh's vertices is the mesh itself (it is convex). Its quads are planar only
  // up to rounding, so the hull may split them along the other diagonal: 1e-7 relative is
  // plenty for that, and 1000x tighter than Bullet's unsnapped (quantised) hull vertices give.
  constexpr double kHullSplitTol = 1e-7;
  EXPECT_NEAR(HullMassProperties(ell.vertices_O).volume_m3, ell_mesh.volume_m3,
              kHullSplitTol * ell_mesh.volume_m3);
}

TEST(MassProperties, InertiaScalesWithMass) {
  const MassProperties box = BoxMassProperties({0.05, 0.1, 0.2});
  const double mass = 2.0;
  // Solid 0.1 x 0.2 x 0.4 box of 2 kg: I_zz = m (a^2 + b^2) / 12.
  EXPECT_NEAR(box.InertiaForMass(mass)(2, 2), mass * (0.01 + 0.04) / 12.0, kExactTol);
}

TEST(Transformed, TurnsACylinderOntoX) {
  // A quarter turn about y puts the cylinder's axis z_P onto x_M: its axial inertia moves to I_xx.
  const MassProperties cyl = CylinderMassProperties(0.04, 0.1);
  const Eigen::Isometry3d X_MP = Eigen::Translation3d(0.3, 0.0, -0.1) *
                                 Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY());
  const MassProperties turned = Transformed(cyl, X_MP);
  EXPECT_NEAR(turned.volume_m3, cyl.volume_m3, kExactTol);
  GRASP_EXPECT_MATRIX_NEAR(turned.p_Mcm, Eigen::Vector3d(0.3, 0.0, -0.1), kExactTol);
  const Eigen::Vector3d expected(cyl.I_cm_unit(2, 2), cyl.I_cm_unit(1, 1), cyl.I_cm_unit(0, 0));
  GRASP_EXPECT_MATRIX_NEAR(turned.I_cm_unit, Eigen::Matrix3d(expected.asDiagonal()), kExactTol);
}

TEST(CombineBodyMasses, WeighsThePartsByMassNotVolume) {
  // Two unit cubes side by side along x, centres at x = 0 and x = 1, of 1 and 3 kg/m^3: the centre
  // of mass at 3/4 (CombineMassProperties, by volume, would say 1/2).
  const MassProperties cube = BoxMassProperties(Eigen::Vector3d::Constant(0.5));
  const BodyMass light = WithDensity(cube, 1.0);
  const BodyMass dense = WithDensity(Translated(cube, {1, 0, 0}), 3.0);
  EXPECT_NEAR(dense.mass_kg, 3.0, kExactTol);
  const BodyMass both = CombineBodyMasses(light, dense);
  EXPECT_NEAR(both.mass_kg, 4.0, kExactTol);
  GRASP_EXPECT_MATRIX_NEAR(both.p_Mcm, Eigen::Vector3d(0.75, 0, 0), kExactTol);
  // By hand: each cube m/6 about its own centre; about y and z the parallel-axis terms
  // 1 (3/4)^2 + 3 (1/4)^2 = 3/4; about x none.
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected.diagonal() << 4.0 / 6.0, 4.0 / 6.0 + 0.75, 4.0 / 6.0 + 0.75;
  GRASP_EXPECT_MATRIX_NEAR(both.I_cm, expected, kExactTol);
  // At one density the two combinations agree.
  const MassProperties by_volume = CombineMassProperties(cube, Translated(cube, {1, 0, 0}));
  const BodyMass by_mass =
      CombineBodyMasses(WithDensity(cube, 2.0), WithDensity(Translated(cube, {1, 0, 0}), 2.0));
  GRASP_EXPECT_MATRIX_NEAR(by_mass.I_cm, by_volume.InertiaForMass(by_mass.mass_kg), kExactTol);
}

TEST(WithDensity, RejectsBadDensitiesAndVolumes) {
  const MassProperties cube = BoxMassProperties(Eigen::Vector3d::Constant(0.5));
  GRASP_EXPECT_THROW_MESSAGE(WithDensity(cube, 0.0), std::invalid_argument, "density");
  GRASP_EXPECT_THROW_MESSAGE(WithDensity(cube, std::nan("")), std::invalid_argument, "density");
  GRASP_EXPECT_THROW_MESSAGE(WithDensity(MassProperties{}, 1.0), std::invalid_argument, "volume");
}

}  // namespace
}  // namespace grasp::sim
