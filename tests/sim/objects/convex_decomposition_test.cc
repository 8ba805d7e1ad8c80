#include "grasp_sim/objects/convex_decomposition.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/objects/mass_properties.h"
#include "test_utilities/decomposition_meshes.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

// Box union bounds: the parts are hulls of the mesh's own vertices, so their union's bounding box
// is the mesh's exactly (up to the hull computer's snapping back onto input points: exact).
constexpr double kExactBoundsTol = 1e-12;  // [m]

Eigen::Matrix3Xd AllPoints(const std::vector<Eigen::Matrix3Xd>& parts) {
  Eigen::Index total = 0;
  for (const auto& p : parts) total += p.cols();
  Eigen::Matrix3Xd all(3, total);
  Eigen::Index at = 0;
  for (const auto& p : parts) {
    all.middleCols(at, p.cols()) = p;
    at += p.cols();
  }
  return all;
}

TEST(DecomposeConvex, ConcaveUShapeGetsSeveralPartsCoveringEveryVertex) {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
  grasp::testing::UMesh(0.02, &vertices, &triangles);
  ASSERT_GT(MeshMassProperties(vertices, triangles).volume_m3, 0.0);  // the helper is outward
  const DecompositionParams params;
  const auto parts = DecomposeConvex(vertices, triangles, params, "u");
  EXPECT_GE(parts.size(), 2u);  // one hull would fill the notch
  const Eigen::Matrix3Xd all = AllPoints(parts);
  EXPECT_LT((all.rowwise().minCoeff() - vertices.rowwise().minCoeff()).norm(), kExactBoundsTol);
  EXPECT_LT((all.rowwise().maxCoeff() - vertices.rowwise().maxCoeff()).norm(), kExactBoundsTol);
  // The block is 0.12 x 0.04 x 0.08 m (one hull: 3.84e-4 m^3); the notch (x, z in [0.04, 0.08],
  // 0.04 x 0.04 x 0.04 = 6.4e-5 m^3) must be mostly left out. Parts may overlap by up to one grid
  // cell (0.12 / 16 = 7.5 mm), so the bound is the one-hull volume less half the notch.
  double volume = 0.0;
  for (const auto& part : parts) volume += HullMassProperties(part).volume_m3;
  EXPECT_LT(volume, 3.84e-4 - 0.5 * 6.4e-5);
  EXPECT_GE(volume, 3.2e-4 * (1.0 - 1e-9));  // at least the solid (3.2e-4 m^3): nothing is cut off
  // Deterministic: the same input gives the same parts, bit for bit.
  const auto again = DecomposeConvex(vertices, triangles, params, "u");
  ASSERT_EQ(again.size(), parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) EXPECT_TRUE(again[i] == parts[i]);
}

TEST(DecomposeConvex, BadMeshesAreNamed) {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
  grasp::testing::BoxVoxelMesh({2, 2, 2}, 0.05, &vertices, &triangles);
  const DecompositionParams params;
  Eigen::Matrix3Xd nan_vertices = vertices;
  nan_vertices(1, 3) = std::numeric_limits<double>::quiet_NaN();
  GRASP_EXPECT_THROW_MESSAGE(DecomposeConvex(nan_vertices, triangles, params, "m.obj"), InputError,
                             "m.obj: vertex 3 is not finite");
  GRASP_EXPECT_THROW_MESSAGE(DecomposeConvex(vertices, Eigen::Matrix3Xi(3, 0), params, "m.obj"),
                             InputError, "m.obj: mesh has no triangles");
  Eigen::Matrix3Xd flat = vertices;
  flat.row(2).setZero();
  GRASP_EXPECT_THROW_MESSAGE(DecomposeConvex(flat, triangles, params, "m.obj"), InputError,
                             "m.obj: mesh spans no volume");
  GRASP_EXPECT_THROW_MESSAGE(CheckObjectExtent(1000.0 * vertices, params, "m.obj"), InputError,
                             "m.obj: the object is 100 m across");
}

}  // namespace
}  // namespace grasp::sim
