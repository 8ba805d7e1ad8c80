#include <cmath>
#include <limits>
#include <memory>

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include "grasp_sim/tactile/tactile_sensor.h"
#include "test_utilities/tactile_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The analytic casts are closed-form: they agree to rounding of millimetre-sized coordinates.
constexpr double kAnalyticTol = 1e-12;

// A 5 x 5 grid of rays 4 mm apart, centred on the frame origin.
void Grid(Eigen::ArrayXd* x, Eigen::ArrayXd* y) {
  x->resize(25);
  y->resize(25);
  for (int i = 0; i < 25; ++i) {
    (*x)[i] = (i % 5 - 2) * 0.004;
    (*y)[i] = (i / 5 - 2) * 0.004;
  }
}

btCollisionObject MakeObject(btCollisionShape* shape, const Eigen::Isometry3d& X_WO) {
  btCollisionObject object;
  object.setCollisionShape(shape);
  object.setWorldTransform(testing::ToBtTransform(X_WO));
  return object;
}

Eigen::Isometry3d TiltedPose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.001, -0.002, 0.011);
  return X;
}

TEST(TactileRayTarget, BoxSeenFromBelowGivesItsLowerFace) {
  btBoxShape box(btVector3(0.006, 0.006, 0.01));
  const btCollisionObject object =
      MakeObject(&box, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.012)));
  const TactileRayTarget target(&object);
  Eigen::ArrayXd x, y;
  Grid(&x, &y);
  const Eigen::ArrayXd entry = target.FirstEntry(Eigen::Isometry3d::Identity(), x, y, -0.01, 0.01);
  for (int i = 0; i < 25; ++i) {
    const bool under = std::abs(x[i]) < 0.006 && std::abs(y[i]) < 0.006;
    if (under) {
      EXPECT_NEAR(entry[i], 0.002, kAnalyticTol);
    } else {
      EXPECT_EQ(entry[i], kInf);
    }
  }
}

TEST(TactileRayTarget, HullOfBoxCornersMatchesTheBox) {
  btBoxShape box(btVector3(0.007, 0.005, 0.009));
  btConvexHullShape hull;
  for (int i = 0; i < 8; ++i) {
    hull.addPoint(btVector3(i & 1 ? 0.007 : -0.007, i & 2 ? 0.005 : -0.005, i & 4 ? 0.009 : -0.009),
                  false);
  }
  hull.recalcLocalAabb();
  hull.setMargin(0.0);  // the box's extents already include its margin
  const btCollisionObject a = MakeObject(&box, TiltedPose());
  const btCollisionObject b = MakeObject(&hull, TiltedPose());
  const TactileRayTarget ta(&a), tb(&b);
  EXPECT_EQ(tb.num_analytic_pieces(), 1);
  Eigen::ArrayXd x, y;
  Grid(&x, &y);
  const Eigen::ArrayXd ea = ta.FirstEntry(Eigen::Isometry3d::Identity(), x, y, -0.01, 0.01);
  const Eigen::ArrayXd eb = tb.FirstEntry(Eigen::Isometry3d::Identity(), x, y, -0.01, 0.01);
  int hits = 0;
  for (int i = 0; i < 25; ++i) {
    EXPECT_EQ(std::isinf(ea[i]), std::isinf(eb[i])) << "ray " << i;
    if (std::isinf(ea[i])) continue;
    ++hits;
    EXPECT_NEAR(ea[i], eb[i], kAnalyticTol) << "ray " << i;
  }
  EXPECT_GT(hits, 5);
}

TEST(TactileRayTarget, CompoundTakesTheNearestChild) {
  btSphereShape low(0.004), high(0.004);
  btCompoundShape compound;
  compound.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0.004, 0, 0.005)),
                         &low);
  compound.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0.004, 0, 0.007)),
                         &high);
  const btCollisionObject object = MakeObject(&compound, Eigen::Isometry3d::Identity());
  const TactileRayTarget target(&object);
  const Eigen::ArrayXd entry =
      target.FirstEntry(Eigen::Isometry3d::Identity(), Eigen::Array2d(0.004, 0.02),
                        Eigen::Array2d(0, 0), -0.01, 0.01);
  EXPECT_NEAR(entry[0], 0.001, kAnalyticTol);  // the lower sphere's bottom
  EXPECT_EQ(entry[1], kInf);
}

TEST(TactileRayTarget, OtherShapesFallBackToBulletsRayTest) {
  // A concave triangle mesh: a 12 mm square at z = 4 mm, facing the rays.
  btTriangleMesh mesh;
  const btVector3 a(-0.006, -0.006, 0), b(0.006, -0.006, 0), c(0.006, 0.006, 0),
      d(-0.006, 0.006, 0);
  mesh.addTriangle(a, b, c);
  mesh.addTriangle(a, c, d);
  btBvhTriangleMeshShape square(&mesh, true);
  const btCollisionObject object =
      MakeObject(&square, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.004)));
  const TactileRayTarget target(&object);
  EXPECT_EQ(target.num_ray_test_pieces(), 1);
  Eigen::ArrayXd x, y;
  Grid(&x, &y);
  const Eigen::ArrayXd entry = target.FirstEntry(Eigen::Isometry3d::Identity(), x, y, -0.01, 0.01);
  // Ray-triangle intersection is closed-form up to single-digit ulps of the hit fraction.
  constexpr double kTriangleTol = 1e-9;
  for (int i = 0; i < 25; ++i) {
    if (std::abs(x[i]) < 0.006 && std::abs(y[i]) < 0.006) {
      EXPECT_NEAR(entry[i], 0.004, kTriangleTol) << "ray " << i;
    } else {
      EXPECT_EQ(entry[i], kInf) << "ray " << i;
    }
  }
}

// Brute force: the first z on a fine grid where (x, y, z) is inside the cylinder.
double MarchIntoCylinder(const Eigen::Isometry3d& X_FS, int axis, double radius, double half,
                         double x, double y, double z_begin, double z_end, double step) {
  for (double z = z_begin; z <= z_end; z += step) {
    const Eigen::Vector3d p_S = X_FS.inverse() * Eigen::Vector3d(x, y, z);
    Eigen::Vector3d radial = p_S;
    radial[axis] = 0.0;
    if (radial.norm() <= radius && std::abs(p_S[axis]) <= half) return z;
  }
  return kInf;
}

TEST(TactileRayTarget, CylinderMatchesABruteForceMarch) {
  constexpr double kStep = 1e-6;  // march step [m]; the analytic entry is exact
  for (int axis = 0; axis < 3; ++axis) {
    btVector3 half(0.007, 0.007, 0.007);
    half[axis] = 0.012;
    std::unique_ptr<btCylinderShape> cylinder;
    if (axis == 0) cylinder = std::make_unique<btCylinderShapeX>(half);
    if (axis == 1) cylinder = std::make_unique<btCylinderShape>(half);
    if (axis == 2) cylinder = std::make_unique<btCylinderShapeZ>(half);
    const btCollisionObject object = MakeObject(cylinder.get(), TiltedPose());
    const TactileRayTarget target(&object);
    EXPECT_EQ(target.num_analytic_pieces(), 1);
    Eigen::ArrayXd x, y;
    Grid(&x, &y);
    const Eigen::ArrayXd entry =
        target.FirstEntry(Eigen::Isometry3d::Identity(), x, y, -0.01, 0.02);
    int hits = 0;
    for (int i = 0; i < 25; ++i) {
      const double expected =
          MarchIntoCylinder(TiltedPose(), axis, 0.007, 0.012, x[i], y[i], -0.01, 0.02, kStep);
      if (std::isinf(expected)) {
        // A ray the march misses may still graze the surface (in this grid some are tangent to
        // it): then the entry point must lie on the mantle.
        if (!std::isinf(entry[i])) {
          Eigen::Vector3d p_S = TiltedPose().inverse() * Eigen::Vector3d(x[i], y[i], entry[i]);
          p_S[axis] = 0.0;
          constexpr double kTangentTol = 1e-9;  // [m] rounding of the quadratic's double root
          EXPECT_NEAR(p_S.norm(), 0.007, kTangentTol) << "axis " << axis << " ray " << i;
        }
        continue;
      }
      ++hits;
      EXPECT_NEAR(entry[i], expected, kStep) << "axis " << axis << " ray " << i;
    }
    EXPECT_GT(hits, 5);
  }
}

TEST(TactileRayTarget, CapsuleIsACylinderWithSphericalEnds) {
  btCapsuleShapeZ capsule(0.008, 0.02);  // radius, length of the cylindrical part
  const double centre_z = 0.021;         // lowest point at z = 3 mm
  const btCollisionObject object =
      MakeObject(&capsule, Eigen::Isometry3d(Eigen::Translation3d(0, 0, centre_z)));
  const TactileRayTarget target(&object);
  EXPECT_EQ(target.num_ray_test_pieces(), 0);
  Eigen::ArrayXd x, y;
  Grid(&x, &y);
  const Eigen::ArrayXd entry = target.FirstEntry(Eigen::Isometry3d::Identity(), x, y, -0.01, 0.01);
  for (int i = 0; i < 25; ++i) {
    const double rho = std::hypot(x[i], y[i]);
    if (rho < 0.008) {
      const double expected = centre_z - 0.01 - std::sqrt(0.008 * 0.008 - rho * rho);
      EXPECT_NEAR(entry[i], expected, kAnalyticTol) << "ray " << i;
    } else {
      EXPECT_EQ(entry[i], kInf) << "ray " << i;
    }
  }
}

TEST(TactileRayTarget, RejectsNullObject) {
  EXPECT_THROW(TactileRayTarget{nullptr}, std::invalid_argument);
  btCollisionObject no_shape;
  EXPECT_THROW(TactileRayTarget{&no_shape}, std::invalid_argument);
}

}  // namespace
}  // namespace grasp::sim
